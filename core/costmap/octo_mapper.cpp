#include "costmap/octo_mapper.hpp"

#include <cmath>

#include "config/violations.hpp"

namespace gpmppi::costmap {

std::vector<std::string> MapperParams::validate() const {
  config::Violations check("costmap");
  config::check_ranges(*this, check);
  check.require(std::isfinite(band_max) && band_max > band_min &&
                    (band_max - band_min) / resolution <= 8 + 1e-9,
                "band_max", band_max, kBandMaxRule);
  check.require(keep_radius > max_range, "keep_radius", keep_radius, "> max_range");
  check.require(clamp_min > 0 && clamp_min < occupancy_threshold, "clamp_min", clamp_min,
                "in (0, occupancy_threshold)");
  check.require(clamp_max > occupancy_threshold && clamp_max < 1, "clamp_max", clamp_max,
                "in (occupancy_threshold, 1)");
  return check.take();
}

OctoMapper::OctoMapper(const MapperParams& params)
    : params_(params),
      tree_(params.resolution),
      columns_(static_cast<std::size_t>(kSlots) * kSlots),
      leaves_(static_cast<std::size_t>(kLeafSlots) * kLeafSlots) {
  tree_.setProbHit(params_.prob_hit);
  tree_.setProbMiss(params_.prob_miss);
  tree_.setClampingThresMin(params_.clamp_min);
  tree_.setClampingThresMax(params_.clamp_max);
  tree_.setOccupancyThres(params_.occupancy_threshold);
  // Voxels whose centre lies in the band.
  band_lo_ = tree_.coordToKey(params_.band_min + params_.resolution / 2);
  band_hi_ = tree_.coordToKey(params_.band_max - params_.resolution / 2);
}

OctoMapper::Column& OctoMapper::slot(std::uint16_t kx, std::uint16_t ky) {
  Column& c = columns_[static_cast<std::size_t>(ky % kSlots) * kSlots + kx % kSlots];
  if (!c.used || c.kx != kx || c.ky != ky) c = {0, kx, ky, 0, 0, 0, 0, 0, true};
  return c;
}

octomap::OcTreeNode*& OctoMapper::leaf(std::uint16_t kx, std::uint16_t ky, int layer) {
  Leaves& l = leaves_[static_cast<std::size_t>(ky % kLeafSlots) * kLeafSlots + kx % kLeafSlots];
  if (!l.used || l.kx != kx || l.ky != ky) l = {kx, ky, true, {}};
  return l.node[static_cast<std::size_t>(layer)];
}

const OctoMapper::Column* OctoMapper::find(std::uint16_t kx, std::uint16_t ky) const {
  const Column& c = columns_[static_cast<std::size_t>(ky % kSlots) * kSlots + kx % kSlots];
  return c.used && c.kx == kx && c.ky == ky ? &c : nullptr;
}

bool OctoMapper::update(const octomap::OcTreeKey& key, bool occupied) {
  if (key[2] < band_lo_ || key[2] > band_hi_) return false;  // only the band is mapped
  const auto bit = static_cast<std::uint8_t>(1u << (key[2] - band_lo_));
  Column& c = slot(key[0], key[1]);
  if (c.scan != scan_) {
    if (c.scan + 1 != scan_ || c.hit == 0) c.streak = 0;  // the last scan did not hit it
    c.scan = scan_;
    c.seen = 0;
    c.hit = 0;
  }
  if (c.seen & bit) return false;  // a hit this scan wins over the rays through it
  c.seen |= bit;
  if (occupied) {
    if (c.hit == 0) {
      if (c.streak < 255) ++c.streak;
      if (c.streak < params_.persist_scans) {
        fresh_.push_back({tree_.keyToCoord(key[0]), tree_.keyToCoord(key[1])});
      }
    }
    c.hit |= bit;
    if (c.streak < params_.persist_scans) return true;
  }
  // What OcTree::updateNode(key, occupied, lazy) does to an existing leaf, without its descents:
  // nothing at the clamping bound the update points to, else the log-odds update.
  octomap::OcTreeNode*& node = leaf(key[0], key[1], key[2] - band_lo_);
  if (node == nullptr) {
    node = tree_.updateNode(key, occupied, true);  // makes the leaf (and its path) if need be
  } else if (occupied ? node->getLogOdds() < tree_.getClampingThresMaxLog()
                      : node->getLogOdds() > tree_.getClampingThresMinLog()) {
    tree_.updateNodeLogOdds(node, occupied ? tree_.getProbHitLog() : tree_.getProbMissLog());
  }
  c.known |= bit;
  if (tree_.isNodeOccupied(node)) {
    c.occupied |= bit;
  } else {
    c.occupied &= static_cast<std::uint8_t>(~bit);
  }
  return true;
}

void OctoMapper::clear_ray(const octomap::point3d& origin, const octomap::point3d& end) {
  // One ray per end voxel: neighbouring columns hit the same 5 cm voxels, and the rays of one
  // beam leave the band on a ring.
  octomap::OcTreeKey end_key;
  if (!tree_.coordToKeyChecked(end, end_key) || !ends_.insert(end_key).second) return;
  if (!tree_.computeRayKeys(origin, end, ray_)) return;
  for (const auto& key : ray_) update(key, false);
}

InsertStats OctoMapper::insert(const std::vector<Point3>& points, const Point3& origin) {
  InsertStats stats;
  ++scan_;
  ends_.clear();
  fresh_.clear();
  const double lo = params_.band_min - params_.band_margin,
               hi = params_.band_max + params_.band_margin;
  const double range = params_.max_range, r2 = range * range;
  const octomap::point3d o(origin.x, origin.y, origin.z);
  const bool origin_in_band = origin.z >= lo && origin.z <= hi;
  // A hit lies on a surface, and a surface on a voxel boundary (a box's face at a multiple of
  // the resolution) marked the free voxel in front of it about half the time, by rounding and
  // range noise: a 0.6 m door mapped 0.5 m wide. So a hit counts a quarter voxel on, inside.
  const double past = params_.resolution / 4;
  auto beyond = [&](const Point3& p, double d) {
    const double s = d > 0 ? 1 + past / d : 1;
    return octomap::point3d(origin.x + s * (p.x - origin.x), origin.y + s * (p.y - origin.y),
                            origin.z + s * (p.z - origin.z));
  };
  // Hits first, so that no ray of this scan clears a voxel this scan saw occupied.
  for (const Point3& p : points) {
    if (!std::isfinite(p.x) || !std::isfinite(p.y) || !std::isfinite(p.z)) continue;
    const double dx = p.x - origin.x, dy = p.y - origin.y, dz = p.z - origin.z;
    const double d2 = dx * dx + dy * dy + dz * dz;
    if (p.z >= lo && p.z <= hi && d2 <= r2) {
      octomap::OcTreeKey key;
      if (tree_.coordToKeyChecked(beyond(p, std::sqrt(d2)), key)) update(key, true);
    }
  }
  for (const Point3& p : points) {
    if (!std::isfinite(p.x) || !std::isfinite(p.y) || !std::isfinite(p.z)) {
      ++stats.non_finite;
      continue;
    }
    const double dx = p.x - origin.x, dy = p.y - origin.y, dz = p.z - origin.z;
    const double d = std::sqrt(dx * dx + dy * dy + dz * dz);
    double t = 1;  // how far along origin -> p free space is cleared
    if (p.z >= lo && p.z <= hi) {
      ++stats.used;
      if (d > range) {
        ++stats.beyond_range;
        t = range / d;
      }
    } else {
      // Off the band: the ray still crosses it near the sensor; clear it up to the band's edge.
      ++stats.off_band;
      if (!origin_in_band || dz == 0) continue;
      t = std::min(((p.z > hi ? hi : lo) - origin.z) / dz, range / d);
    }
    if (t <= 0) continue;
    // Up to the voxel the hit went to (the ray's last voxel is not cleared).
    if (t == 1) {
      clear_ray(o, beyond(p, d));
    } else {
      clear_ray(o, octomap::point3d(origin.x + t * dx, origin.y + t * dy, origin.z + t * dz));
    }
  }
  // The updates are lazy: they touch leaves only. Searches and leaf iteration do not need the
  // inner nodes, so they are brought up to date only for a snapshot (write()).
  return stats;
}

ColumnState OctoMapper::column(double x, double y) const {
  const Column* c = find(tree_.coordToKey(x), tree_.coordToKey(y));
  if (c == nullptr) return ColumnState::kUnknown;
  if (c->scan == scan_ && params_.persist_scans > 1) {
    if (c->hit != 0) return ColumnState::kOccupied;
    if (c->known != 0 && (c->occupied & ~c->seen) == 0) return ColumnState::kFree;
  }
  if (c->known == 0) return ColumnState::kUnknown;
  return c->occupied != 0 ? ColumnState::kOccupied : ColumnState::kFree;
}

std::size_t OctoMapper::trim(double x, double y) {
  if (std::hypot(x - trimmed_x_, y - trimmed_y_) < params_.trim_every) return 0;
  trimmed_x_ = x;
  trimmed_y_ = y;
  // Rebuild with the leaves worth keeping: deleting leaves one by one from a lazily updated tree
  // trips OctoMap's own assertions.
  octomap::OcTree kept(params_.resolution);
  kept.setProbHit(params_.prob_hit);
  kept.setProbMiss(params_.prob_miss);
  kept.setClampingThresMin(params_.clamp_min);
  kept.setClampingThresMax(params_.clamp_max);
  kept.setOccupancyThres(params_.occupancy_threshold);
  const double keep2 = params_.keep_radius * params_.keep_radius;
  std::size_t dropped = 0;
  for (auto it = tree_.begin_leafs(), end = tree_.end_leafs(); it != end; ++it) {
    const double dx = it.getX() - x, dy = it.getY() - y;
    if (dx * dx + dy * dy > keep2) {
      ++dropped;
    } else {
      kept.setNodeValue(it.getKey(), it->getLogOdds(), true);
    }
  }
  tree_.swapContent(kept);
  for (Leaves& l : leaves_) l.used = false;  // the rebuilt tree's leaves are new nodes
  // Forget the columns out there too (by the same test, so counts stay true to the tree).
  for (Column& c : columns_) {
    if (!c.used) continue;
    const double dx = tree_.keyToCoord(c.kx) - x, dy = tree_.keyToCoord(c.ky) - y;
    if (dx * dx + dy * dy > keep2) c.used = false;
  }
  return dropped;
}

bool OctoMapper::write(const std::string& path) {
  tree_.updateInnerOccupancy();
  return tree_.writeBinaryConst(path);
}

std::size_t OctoMapper::memory_bytes() const {
  return tree_.memoryUsage() + columns_.size() * sizeof(Column) + leaves_.size() * sizeof(Leaves);
}

}  // namespace gpmppi::costmap
