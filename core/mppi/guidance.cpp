#include "mppi/guidance.hpp"

#include <cmath>
#include <limits>
#include <stdexcept>

#include "config/enum_names.hpp"
#include "config/violations.hpp"

namespace gpmppi::mppi {

namespace {
const config::EnumNames<Controller>& names() {
  static const config::EnumNames<Controller> n{"controller",
                                               {"mppi", "log_mppi", "gp_mppi_sm", "gp_mppi_rm"}};
  return n;
}
}  // namespace

const std::vector<std::string>& controller_names() { return names().all(); }

Controller parse_controller(const std::string& name) { return names().parse(name); }

Sampler sampler_of(Controller controller) {
  return controller == Controller::kLogMppi ? Sampler::kNormalLogNormal : Sampler::kGaussian;
}

std::vector<std::string> GuidanceParams::validate() const {
  return config::range_violations(*this, "guidance");
}

Guidance::Guidance(Controller controller, const GuidanceParams& params)
    : controller_(controller), params_(params) {}

Target Guidance::choose(double x, double y, const Target& goal,
                        const std::vector<Candidate>& subgoals, double mean_speed,
                        bool plan_blocked) {
  for (Ban& b : bans_) --b.cycles_left;
  std::erase_if(bans_, [](const Ban& b) { return b.cycles_left <= 0; });
  const bool subgoal = !subgoals.empty();
  if (params_.visited_cost > 0 &&
      (trail_.empty() ||
       std::hypot(trail_.back().x - x, trail_.back().y - y) >= params_.visited_radius / 2)) {
    trail_.push_back({x, y});
    if (trail_.size() > kTrailPoints) trail_.pop_front();
  }
  switch (controller_) {
    case Controller::kMppi:
    case Controller::kLogMppi:
      mode_ = Mode::kDirect;
      return goal;
    case Controller::kGpMppiSm: {
      const bool near = std::hypot(goal.x - x, goal.y - y) < params_.sm_goal_radius;
      mode_ = subgoal && !near ? Mode::kSimple : Mode::kDirect;
      if (mode_ == Mode::kSimple) return commit(x, y, subgoals);
      held_.reset();
      return goal;
    }
    case Controller::kGpMppiRm: {
      const bool far = std::hypot(goal.x - x, goal.y - y) > params_.goal_radius;
      // mu_u says whether the way to the goal stalls only after a cycle toward the goal: a plan
      // toward a subgoal r_oc away is slow by nature (it ends there), so with a subgoal held it
      // would keep RM engaged for ever; the first cycle has none before it, and the robot at rest
      // is no stall. Once engaged, RM stays for the hysteresis, then gives the goal a cycle.
      const bool measured = toward_goal_ || !params_.stall_on_goal_only;
      const bool slow = measured && (mean_speed < params_.u_th ||
                                     (params_.engage_on_blocked_plan && plan_blocked));
      const bool held = mode_ == Mode::kRecovery && engaged_for_ < params_.hysteresis;
      if (subgoal && far && (slow || held)) {
        engaged_for_ = mode_ == Mode::kRecovery ? engaged_for_ + 1 : 1;
        mode_ = Mode::kRecovery;
        toward_goal_ = false;
        return commit(x, y, subgoals);
      }
      mode_ = Mode::kDirect;
      toward_goal_ = true;
      engaged_for_ = 0;
      held_.reset();
      return goal;
    }
  }
  return goal;
}

Target Guidance::commit(double x, double y, const std::vector<Candidate>& subgoals) {
  // The best candidate, unless the held subgoal is still worth keeping (kept). Progress is measured
  // to the subgoal across RM's engagements, which a stall near the goal toggles; cycles toward the
  // goal do not count.
  if (tracked_ && params_.subgoal_stall > 0) {
    const double d = std::hypot(tracked_->x - x, tracked_->y - y);
    if (d < closest_ - params_.subgoal_progress) {
      closest_ = d;
      no_progress_for_ = 0;
    } else if (++no_progress_for_ >= params_.subgoal_stall) {
      bans_.push_back({tracked_->x, tracked_->y, params_.subgoal_ban});
      tracked_.reset();
      held_.reset();
    }
  }
  const Candidate* fresh = nullptr;
  double best = std::numeric_limits<double>::infinity();
  for (const Candidate& t : subgoals) {
    if (banned(t)) continue;
    if (const double s = score(t); !fresh || s < best) {
      best = s;
      fresh = &t;
    }
  }
  if (!fresh) {  // every candidate given up: the recommended one all the same
    fresh = &subgoals.front();
    best = score(*fresh);
  }
  if (const Candidate* k = kept(x, y, subgoals, best)) fresh = k;
  held_ = *fresh;
  // The same frontier recommended again keeps its progress count.
  if (!tracked_ ||
      std::hypot(fresh->x - tracked_->x, fresh->y - tracked_->y) >= params_.subgoal_ban_radius) {
    tracked_ = *fresh;
    closest_ = std::hypot(fresh->x - x, fresh->y - y);
    no_progress_for_ = 0;
  }
  // A subgoal is a direction: face it.
  return {held_->x, held_->y, std::atan2(held_->y - y, held_->x - x)};
}

const Candidate* Guidance::kept(double x, double y, const std::vector<Candidate>& subgoals,
                                double best_score) const {
  if (!held_ || params_.subgoal_margin <= 0 || banned(*held_) ||
      std::hypot(held_->x - x, held_->y - y) <= params_.subgoal_reached) {
    return nullptr;
  }
  // A frontier moves with the robot (it lies r_oc away): the held one is the candidate nearest
  // where it was, if any is within subgoal_reached of it.
  const Candidate* same = nullptr;
  double nearest = params_.subgoal_reached;
  for (const Candidate& c : subgoals) {
    const double d = std::hypot(c.x - held_->x, c.y - held_->y);
    if (d < nearest && !banned(c)) {
      nearest = d;
      same = &c;
    }
  }
  return same && score(*same) <= best_score + params_.subgoal_margin ? same : nullptr;
}

double Guidance::score(const Candidate& c) const {
  if (params_.visited_cost > 0) {
    for (const Point& p : trail_) {
      if (std::hypot(c.x - p.x, c.y - p.y) < params_.visited_radius) {
        return c.cost + params_.visited_cost;
      }
    }
  }
  return c.cost;
}

bool Guidance::banned(const Candidate& t) const {
  for (const Ban& b : bans_) {
    if (std::hypot(t.x - b.x, t.y - b.y) < params_.subgoal_ban_radius) return true;
  }
  return false;
}

}  // namespace gpmppi::mppi
