#include "costmap/octo_mapper.hpp"

#include <cmath>
#include <sstream>

namespace gpmppi::costmap {

std::vector<std::string> MapperParams::validate() const {
  std::vector<std::string> out;
  auto require = [&](bool ok, const char* field, double v, const char* must) {
    if (!ok) {
      std::ostringstream s;
      s << "costmap." << field << " (" << v << ") must be " << must;
      out.push_back(s.str());
    }
  };
  require(resolution > 0.005 && resolution <= 1, "resolution", resolution, "in (0.005, 1]");
  require(std::isfinite(band_min), "band_min", band_min, "finite");
  require(std::isfinite(band_max) && band_max > band_min, "band_max", band_max, "> band_min");
  require(band_margin >= 0, "band_margin", band_margin, ">= 0");
  require(max_range > 0, "max_range", max_range, "> 0");
  require(keep_radius > max_range, "keep_radius", keep_radius, "> max_range");
  require(trim_every > 0, "trim_every", trim_every, "> 0");
  require(prob_hit > 0.5 && prob_hit < 1, "prob_hit", prob_hit, "in (0.5, 1)");
  require(prob_miss > 0 && prob_miss < 0.5, "prob_miss", prob_miss, "in (0, 0.5)");
  require(clamp_min > 0 && clamp_min < occupancy_threshold, "clamp_min", clamp_min,
          "in (0, occupancy_threshold)");
  require(clamp_max > occupancy_threshold && clamp_max < 1, "clamp_max", clamp_max,
          "in (occupancy_threshold, 1)");
  require(occupancy_threshold > 0 && occupancy_threshold < 1, "occupancy_threshold",
          occupancy_threshold, "in (0, 1)");
  return out;
}

OctoMapper::OctoMapper(const MapperParams& params)
    : params_(params),
      tree_(params.resolution),
      columns_(static_cast<std::size_t>(kSlots) * kSlots) {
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
  if (!c.used || c.kx != kx || c.ky != ky) c = {kx, ky, 0, 0, true};
  return c;
}

const OctoMapper::Column* OctoMapper::find(std::uint16_t kx, std::uint16_t ky) const {
  const Column& c = columns_[static_cast<std::size_t>(ky % kSlots) * kSlots + kx % kSlots];
  return c.used && c.kx == kx && c.ky == ky ? &c : nullptr;
}

void OctoMapper::update(const octomap::OcTreeKey& key, bool occupied) {
  const bool in_band = key[2] >= band_lo_ && key[2] <= band_hi_;
  if (!in_band) {
    tree_.updateNode(key, occupied, true);
    return;
  }
  const octomap::OcTreeNode* before = tree_.search(key);
  const bool was_known = before != nullptr;
  const bool was_occupied = was_known && tree_.isNodeOccupied(before);
  const octomap::OcTreeNode* after = tree_.updateNode(key, occupied, true);
  const bool is_occupied = tree_.isNodeOccupied(after);
  Column& c = slot(key[0], key[1]);
  if (!was_known && c.known < 255) ++c.known;
  if (was_occupied != is_occupied) {
    if (is_occupied) {
      ++c.occupied;
    } else if (c.occupied > 0) {
      --c.occupied;
    }
  }
}

InsertStats OctoMapper::insert(const std::vector<Point3>& points, const Point3& origin) {
  InsertStats stats;
  cloud_.clear();
  cloud_.reserve(points.size());
  const double lo = params_.band_min - params_.band_margin,
               hi = params_.band_max + params_.band_margin;
  const double r2 = params_.max_range * params_.max_range;
  for (const Point3& p : points) {
    if (!std::isfinite(p.x) || !std::isfinite(p.y) || !std::isfinite(p.z)) {
      ++stats.non_finite;
      continue;
    }
    if (p.z < lo || p.z > hi) {
      ++stats.off_band;
      continue;
    }
    const double dx = p.x - origin.x, dy = p.y - origin.y, dz = p.z - origin.z;
    if (dx * dx + dy * dy + dz * dz > r2) ++stats.beyond_range;
    cloud_.push_back(static_cast<float>(p.x), static_cast<float>(p.y), static_cast<float>(p.z));
    ++stats.used;
  }
  free_.clear();
  occupied_.clear();
  // Discretised: one ray per endpoint voxel (neighbouring columns hit the same 5 cm voxels).
  tree_.computeDiscreteUpdate(cloud_, octomap::point3d(origin.x, origin.y, origin.z), free_,
                              occupied_, params_.max_range);
  for (const auto& key : free_) {
    if (!occupied_.count(key)) update(key, false);
  }
  for (const auto& key : occupied_) update(key, true);
  // Lazy updates above touch leaves only; bring the inner nodes up to date once per scan.
  tree_.updateInnerOccupancy();
  return stats;
}

ColumnState OctoMapper::column(double x, double y) const {
  const Column* c = find(tree_.coordToKey(x), tree_.coordToKey(y));
  if (c == nullptr || c->known == 0) return ColumnState::kUnknown;
  return c->occupied > 0 ? ColumnState::kOccupied : ColumnState::kFree;
}

std::size_t OctoMapper::trim(double x, double y) {
  if (std::hypot(x - trimmed_x_, y - trimmed_y_) < params_.trim_every) return 0;
  trimmed_x_ = x;
  trimmed_y_ = y;
  std::vector<std::pair<octomap::OcTreeKey, unsigned>> doomed;
  const double keep2 = params_.keep_radius * params_.keep_radius;
  for (auto it = tree_.begin_leafs(), end = tree_.end_leafs(); it != end; ++it) {
    const double dx = it.getX() - x, dy = it.getY() - y;
    if (dx * dx + dy * dy > keep2) doomed.push_back({it.getKey(), it.getDepth()});
  }
  for (const auto& [key, depth] : doomed) tree_.deleteNode(key, depth);
  // Forget the columns out there too (by the same test, so counts stay true to the tree).
  for (Column& c : columns_) {
    if (!c.used) continue;
    const double dx = tree_.keyToCoord(c.kx) - x, dy = tree_.keyToCoord(c.ky) - y;
    if (dx * dx + dy * dy > keep2) c.used = false;
  }
  return doomed.size();
}

bool OctoMapper::write(const std::string& path) const { return tree_.writeBinaryConst(path); }

std::size_t OctoMapper::memory_bytes() const {
  return tree_.memoryUsage() + columns_.size() * sizeof(Column);
}

}  // namespace gpmppi::costmap
