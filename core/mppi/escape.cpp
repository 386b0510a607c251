#include "mppi/escape.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <queue>

#include "config/violations.hpp"

namespace gpmppi::mppi {

std::vector<std::string> EscapeParams::validate() const {
  return config::range_violations(*this, "escape");
}

std::vector<int> way_on_map(const CrashMap& map, double x, double y, const Target& target,
                            float passable, double clearance_weight) {
  const int w = map.width, h = map.height;
  if (w <= 0 || h <= 0 || map.cells.size() != static_cast<std::size_t>(w) * h) return {};
  const double res = map.resolution;
  auto cell_of = [&](double px, double py, int& i, int& j) {
    i = static_cast<int>(std::floor((px - map.origin_x) / res));
    j = static_cast<int>(std::floor((py - map.origin_y) / res));
    return i >= 0 && j >= 0 && i < w && j < h;
  };
  auto open = [&](int k) { return map.cells[static_cast<std::size_t>(k)] < passable; };
  // Distance to the target over the map, from the target's cell or, when it lies outside, from
  // every open edge cell with its straight distance to the target.
  std::vector<double> dist(static_cast<std::size_t>(w) * h,
                           std::numeric_limits<double>::infinity());
  using Entry = std::pair<double, int>;
  std::priority_queue<Entry, std::vector<Entry>, std::greater<>> queue;
  auto seed = [&](int k, double d) {
    if (open(k) && d < dist[k]) {
      dist[k] = d;
      queue.push({d, k});
    }
  };
  int ti, tj;
  if (cell_of(target.x, target.y, ti, tj)) {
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
  constexpr int kDi[8] = {1, -1, 0, 0, 1, 1, -1, -1}, kDj[8] = {0, 0, 1, -1, 1, -1, 1, -1};
  while (!queue.empty()) {
    const auto [d, k] = queue.top();
    queue.pop();
    if (d > dist[k]) continue;
    const int i = k % w, j = k / w;
    for (int n = 0; n < 8; ++n) {
      const int a = i + kDi[n], b = j + kDj[n];
      if (a < 0 || b < 0 || a >= w || b >= h) continue;
      const int q = b * w + a;
      if (!open(q)) continue;
      const double length = (n < 4 ? 1.0 : std::sqrt(2.0)) * res;
      const double step =
          length * (1 + clearance_weight * map.cells[static_cast<std::size_t>(q)] / passable);
      if (d + step < dist[q]) {
        dist[q] = d + step;
        queue.push({d + step, q});
      }
    }
  }
  // From the robot's cell or, when its centre stands in the band, the nearest cell with a way.
  int ri, rj;
  if (!cell_of(x, y, ri, rj)) return {};
  int start = -1;
  double nearest = 0.3 + res;  // [m]: no farther than a footprint's reach
  const int reach = static_cast<int>(std::ceil(0.3 / res));
  for (int b = std::max(0, rj - reach); b <= std::min(h - 1, rj + reach); ++b) {
    for (int a = std::max(0, ri - reach); a <= std::min(w - 1, ri + reach); ++a) {
      const int q = b * w + a;
      const double ring = std::hypot(a - ri, b - rj) * res;
      if (std::isfinite(dist[q]) && ring < nearest) {
        nearest = ring;
        start = q;
      }
    }
  }
  if (start < 0) return {};
  std::vector<int> way{start};
  for (int k = start; dist[k] > 0;) {
    int next = -1;
    for (int n = 0; n < 8; ++n) {
      const int a = k % w + kDi[n], b = k / w + kDj[n];
      if (a < 0 || b < 0 || a >= w || b >= h) continue;
      const int q = b * w + a;
      if (dist[q] < (next < 0 ? dist[k] : dist[next])) next = q;
    }
    if (next < 0) break;  // an edge cell seeded from beyond the map
    way.push_back(next);
    k = next;
  }
  return way;
}

Escape::Escape(const EscapeParams& params) : params_(params) {}

void Escape::reset() {
  history_.clear();
  active_ = false;
}

std::optional<Target> Escape::update(double t, double x, double y, double yaw, const Target& target,
                                     const CrashMap& map) {
  if (params_.stall_time <= 0) return std::nullopt;
  history_.push_back({t, x, y, yaw});
  std::size_t old = 0;
  while (old + 1 < history_.size() && history_[old + 1].t <= t - params_.stall_time) ++old;
  history_.erase(history_.begin(), history_.begin() + static_cast<std::ptrdiff_t>(old));
  if (active_ && (std::hypot(x - from_x_, y - from_y_) >= params_.release_distance ||
                  t - since_ >= params_.release_time)) {
    active_ = false;
    history_.assign(1, {t, x, y, yaw});  // a new stall is counted from here
  }
  if (!active_) {
    const Stamped& first = history_.front();
    if (t - first.t < params_.stall_time) return std::nullopt;
    bool still = true;
    for (const Stamped& s : history_) {
      still = still && std::hypot(s.x - x, s.y - y) < params_.stall_distance &&
              std::abs(std::remainder(s.yaw - yaw, 2 * M_PI)) < params_.stall_turn;
    }
    if (!still) return std::nullopt;
    active_ = true;
    since_ = t;
    from_x_ = x;
    from_y_ = y;
  }
  const std::vector<int> way =
      way_on_map(map, x, y, target, CrashMap::kInscribed, params_.clearance_weight);
  if (way.size() < 2) return std::nullopt;  // no way on the map, or already at its end
  // The point lookahead along the way, or its last.
  const double res = map.resolution;
  auto centre = [&](int k, double& cx, double& cy) {
    cx = map.origin_x + (k % map.width + 0.5) * res;
    cy = map.origin_y + (k / map.width + 0.5) * res;
  };
  double px, py, length = 0;
  centre(way[0], px, py);
  Target point{px, py, yaw};
  for (std::size_t n = 1; n < way.size() && length < params_.lookahead; ++n) {
    double cx, cy;
    centre(way[n], cx, cy);
    length += std::hypot(cx - px, cy - py);
    point = {cx, cy, std::atan2(cy - py, cx - px)};
    px = cx;
    py = cy;
  }
  // Facing along the way there; the last point of a way to the target is the target.
  if (way.size() - 1 < static_cast<std::size_t>(params_.lookahead / res)) point.yaw = target.yaw;
  return point;
}

}  // namespace gpmppi::mppi
