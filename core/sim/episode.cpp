#include "sim/episode.hpp"

#include <cmath>

#include "config/enum_names.hpp"
#include "config/violations.hpp"

namespace gpmppi::sim {

const char* to_string(Outcome outcome) {
  static const config::EnumNames<Outcome> names{
      "outcome",
      {"running", "reached", "collided", "stuck", "timed out", "stalled", "stopped", "struck"}};
  return names(outcome).c_str();
}

std::vector<std::string> EpisodeParams::validate() const {
  return config::range_violations(*this, "episode");
}

Episode::Episode(const EpisodeParams& params, const Goal& goal) : params_(params), goal_(goal) {}

bool Episode::collides(const BaseState& s, const Scene& scene) const {
  return scene.overlaps_rect(s.x, s.y, s.yaw, params_.footprint_half, params_.footprint_half, 0.05,
                             params_.body_height);
}

Outcome Episode::update(double t, const BaseState& s, const Scene& scene) {
  if (outcome_ != Outcome::kRunning) return outcome_;
  const double d = std::hypot(goal_.x - s.x, goal_.y - s.y);
  const double yaw_error = std::abs(std::remainder(goal_.yaw - s.yaw, 2 * M_PI));
  const double h = params_.footprint_half;
  if (collides(s, scene)) {
    outcome_ = Outcome::kCollided;
  } else if (const int m = scene.mover_meeting(s.x, s.y, s.yaw, h, h); m >= 0) {
    const MoverPose& p = scene.movers().poses()[static_cast<std::size_t>(m)];
    const double d_m = std::max(std::hypot(p.x - s.x, p.y - s.y), 1e-9);
    const double toward =
        s.v * (std::cos(s.yaw) * (p.x - s.x) + std::sin(s.yaw) * (p.y - s.y)) / d_m;
    outcome_ = toward > kFleeing ? Outcome::kCollided : Outcome::kStruck;
  } else if (d <= params_.reach_distance && yaw_error <= params_.reach_yaw) {
    outcome_ = Outcome::kReached;
  } else {
    if (d < best_distance_ - params_.stuck_progress || best_distance_ > 1e299) {
      best_distance_ = d;
      best_time_ = t;
    }
    if (t - best_time_ > params_.stuck_time) {
      outcome_ = Outcome::kStuck;
    } else if (t >= params_.time_limit) {
      outcome_ = Outcome::kTimedOut;
    }
  }
  return outcome_;
}

}  // namespace gpmppi::sim
