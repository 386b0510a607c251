#include "mppi/escape.hpp"

#include <algorithm>
#include <cmath>

#include "config/violations.hpp"

namespace gpmppi::mppi {

std::vector<std::string> EscapeParams::validate() const {
  return config::range_violations(*this, "escape");
}

Escape::Escape(const EscapeParams& params) : params_(params) {}

void Escape::reset() {
  history_.clear();
  active_ = false;
}

bool Escape::update(double t, double x, double y, double yaw) {
  if (params_.stall_time <= 0) return false;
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
    if (t - first.t < params_.stall_time) return false;
    bool still = true;
    for (const Stamped& s : history_) {
      still = still && std::hypot(s.x - x, s.y - y) < params_.stall_distance &&
              std::abs(std::remainder(s.yaw - yaw, 2 * M_PI)) < params_.stall_turn;
    }
    if (!still) return false;
    active_ = true;
    since_ = t;
    from_x_ = x;
    from_y_ = y;
  }
  return true;
}

std::optional<Target> Escape::point(const Target& target, Way& way) const {
  if (!active_ || way.size() < 2) return std::nullopt;  // no way on the map, or already at its end
  // The point lookahead along the way, or its last (the target, when the way ends there).
  std::size_t n = 1;
  double length = std::hypot(way[1][0] - way[0][0], way[1][1] - way[0][1]);
  for (; n + 1 < way.size() && length < params_.lookahead; ++n) {
    length += std::hypot(way[n + 1][0] - way[n][0], way[n + 1][1] - way[n][1]);
  }
  const double along = std::atan2(way[n][1] - way[n - 1][1], way[n][0] - way[n - 1][0]);
  const bool end = n + 1 == way.size() && length < params_.lookahead;
  const Target point{way[n][0], way[n][1], end ? target.yaw : along};
  way.resize(n + 1);
  return point;
}

}  // namespace gpmppi::mppi
