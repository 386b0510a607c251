#include "mppi/way.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

namespace gpmppi::mppi {

namespace {
constexpr int kDi[8] = {1, -1, 0, 0, 1, 1, -1, -1}, kDj[8] = {0, 0, 1, -1, 1, -1, 1, -1};
constexpr double kReach = 0.3;  // [m]: how far a centre in the band looks for the way

bool usable(const CrashMap& map) {
  return map.width > 0 && map.height > 0 &&
         map.cells.size() == static_cast<std::size_t>(map.width) * map.height;
}
}  // namespace

void WayFinder::wavefront(const CrashMap& map, const Target& target) {
  const int w = map.width, h = map.height;
  const double res = map.resolution;
  auto open = [&](int k) { return map.cells[static_cast<std::size_t>(k)] < CrashMap::kInscribed; };
  const std::size_t cells = static_cast<std::size_t>(w) * h;
  dist_.assign(cells, std::numeric_limits<double>::infinity());
  // Once per cell rather than per step into it.
  factor_.resize(cells);
  for (std::size_t k = 0; k < cells; ++k) {
    factor_[k] = 1 + clearance_weight_ * map.cells[k] / CrashMap::kInscribed;
  }
  for (auto& b : buckets_) b.clear();
  std::size_t lowest = std::numeric_limits<std::size_t>::max();
  auto lower = [&](int k, double d) {
    dist_[static_cast<std::size_t>(k)] = d;
    const auto b = static_cast<std::size_t>(d / res);
    if (b >= buckets_.size()) buckets_.resize(b + 1);
    buckets_[b].push_back({d, k});
    lowest = std::min(lowest, b);
  };
  auto seed = [&](int k, double d) {
    if (open(k) && d < dist_[k]) lower(k, d);
  };
  const int ti = static_cast<int>(std::floor((target.x - map.origin_x) / res));
  const int tj = static_cast<int>(std::floor((target.y - map.origin_y) / res));
  if (ti >= 0 && tj >= 0 && ti < w && tj < h) {
    seed(tj * w + ti, 0);
  } else {
    for (int j = 0; j < h; ++j) {
      for (int i = 0; i < w; ++i) {
        if (i != 0 && j != 0 && i != w - 1 && j != h - 1) continue;
        const double cx = map.origin_x + (i + 0.5) * res, cy = map.origin_y + (j + 0.5) * res;
        seed(j * w + i, std::hypot(target.x - cx, target.y - cy));
      }
    }
  }
  const double diagonal = std::sqrt(2.0) * res;
  // A bucket is worked until it is empty: a rounding that lands a step in the bucket it left is
  // worked there too, so every distance ends at the least over the ways, as Dijkstra's would.
  for (std::size_t b = lowest; b < buckets_.size(); ++b) {
    while (!buckets_[b].empty()) {
      const auto [d, k] = buckets_[b].back();
      buckets_[b].pop_back();
      if (d != dist_[static_cast<std::size_t>(k)]) continue;  // a shorter way came since
      const int i = k % w, j = k / w;
      for (int n = 0; n < 8; ++n) {
        const int a = i + kDi[n], c = j + kDj[n];
        if (a < 0 || c < 0 || a >= w || c >= h) continue;
        const int q = c * w + a;
        if (!open(q)) continue;
        const double step = (n < 4 ? 1.0 * res : diagonal) * factor_[static_cast<std::size_t>(q)];
        if (d + step < dist_[q]) lower(q, d + step);
      }
    }
  }
}

const Way& WayFinder::find(const CrashMap& map, std::uint64_t map_version, double x, double y,
                           const Target& target) {
  way_.clear();
  if (!usable(map)) return way_;
  const int w = map.width, h = map.height;
  const double res = map.resolution;
  const long ti = static_cast<long>(std::floor((target.x - map.origin_x) / res));
  const long tj = static_cast<long>(std::floor((target.y - map.origin_y) / res));
  const long target_cell = ti * 1000003L + tj;
  if (!valid_ || map_version != version_ || target_cell != target_cell_) {
    wavefront(map, target);
    valid_ = true;
    version_ = map_version;
    target_cell_ = target_cell;
  }
  const int ri = static_cast<int>(std::floor((x - map.origin_x) / res));
  const int rj = static_cast<int>(std::floor((y - map.origin_y) / res));
  if (ri < 0 || rj < 0 || ri >= w || rj >= h) return way_;
  int start = -1;
  double nearest = kReach + res;
  const int reach = static_cast<int>(std::ceil(kReach / res));
  for (int b = std::max(0, rj - reach); b <= std::min(h - 1, rj + reach); ++b) {
    for (int a = std::max(0, ri - reach); a <= std::min(w - 1, ri + reach); ++a) {
      const int q = b * w + a;
      const double ring = std::hypot(a - ri, b - rj) * res;
      if (std::isfinite(dist_[q]) && ring < nearest) {
        nearest = ring;
        start = q;
      }
    }
  }
  if (start < 0) return way_;
  auto centre = [&](int k) {
    return std::array<double, 2>{map.origin_x + (k % w + 0.5) * res,
                                 map.origin_y + (k / w + 0.5) * res};
  };
  way_.push_back(centre(start));
  for (int k = start; dist_[k] > 0;) {
    int next = -1;
    for (int n = 0; n < 8; ++n) {
      const int a = k % w + kDi[n], b = k / w + kDj[n];
      if (a < 0 || b < 0 || a >= w || b >= h) continue;
      const int q = b * w + a;
      if (dist_[q] < (next < 0 ? dist_[k] : dist_[next])) next = q;
    }
    if (next < 0) break;  // an edge cell seeded from beyond the map
    way_.push_back(centre(next));
    k = next;
  }
  return way_;
}

void follow_way(const Way& way, double x, double y, double yaw, double speed, double lookahead,
                const MppiParams& p, float* v, float* w) {
  constexpr double kTurnFirst = 0.5;  // [rad]: farther off, turn in place
  constexpr double kGain = 3.0;       // [1/s]: turn rate per rad of heading error
  std::size_t at = 0;                 // the way's point nearest the robot so far
  auto gap = [&](std::size_t i) { return std::hypot(way[i][0] - x, way[i][1] - y); };
  for (int k = 0; k < p.horizon; ++k) {
    double cv = 0, cw = 0;
    if (!way.empty()) {
      // Nearest point ahead, within a lookahead of where the robot was.
      for (std::size_t i = at + 1; i < way.size() && gap(i) < gap(at) + lookahead; ++i) {
        if (gap(i) <= gap(at)) at = i;
      }
      std::size_t aim = at;
      while (aim + 1 < way.size() && gap(aim) < lookahead) ++aim;
      const double to_end = std::hypot(way.back()[0] - x, way.back()[1] - y);
      if (aim + 1 < way.size() || gap(aim) > 0.5 * p.align_radius) {
        const double bearing = std::atan2(way[aim][1] - y, way[aim][0] - x);
        const double off = std::remainder(bearing - yaw, 2 * M_PI);
        cw = std::clamp(kGain * off, -p.max_angular, p.max_angular);
        if (std::abs(off) < kTurnFirst) {
          // Slower the farther off the heading, and no faster than stops at the way's end.
          cv = std::min({speed * (1 - std::abs(off) / kTurnFirst), to_end, p.max_linear});
        }
      }
    }
    v[k] = static_cast<float>(cv);
    w[k] = static_cast<float>(cw);
    x += cv * std::cos(yaw) * p.dt;
    y += cv * std::sin(yaw) * p.dt;
    yaw += cw * p.dt;
  }
}

}  // namespace gpmppi::mppi
