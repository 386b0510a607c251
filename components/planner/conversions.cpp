#include "planner/conversions.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

#include "costmap/inflation.hpp"
#include "runtime/dds/message_types.hpp"
#include "runtime/dds/stamp.hpp"

namespace gpmppi::planner {

namespace {
bool finite(float v) { return std::isfinite(v); }
bool within(float v, double bound) { return std::abs(v) <= bound; }  // false for NaN
}  // namespace

std::optional<std::string> check(const gpmppi_msgs::msg::Odometry& m) {
  if (!finite(m.x()) || !finite(m.y()) || !finite(m.yaw()) || !finite(m.linear_velocity()) ||
      !finite(m.angular_velocity())) {
    return "odometry with a non-finite value";
  }
  if (!within(m.x(), kWorldExtent) || !within(m.y(), kWorldExtent) || !within(m.yaw(), kMaxYaw) ||
      !within(m.linear_velocity(), kMaxSpeed) || !within(m.angular_velocity(), kMaxSpeed)) {
    return "odometry beyond physical bounds";
  }
  return std::nullopt;
}

std::optional<std::string> check(const gpmppi_msgs::msg::Costmap& m) {
  if (m.width() == 0 || m.height() == 0) return "costmap of zero size";
  if (std::uint64_t{m.width()} * m.height() > m.cells().size())
    return "costmap larger than its capacity";
  if (!finite(m.origin_x()) || !finite(m.origin_y()) || !finite(m.resolution()) ||
      !(m.resolution() > 0)) {
    return "costmap with a non-finite origin or resolution";
  }
  if (!within(m.origin_x(), kWorldExtent) || !within(m.origin_y(), kWorldExtent) ||
      !within(m.resolution(), kMaxResolution)) {
    return "costmap beyond physical bounds";
  }
  return std::nullopt;
}

std::optional<std::string> check(const gpmppi_msgs::msg::Subgoal& m) {
  namespace k = gpmppi_msgs::msg::Subgoal_Constants;
  if (m.status() > k::FIT_FAILED) return "subgoal with an unknown status";
  if (!from_message(m).empty() && (!within(m.x(), kWorldExtent) || !within(m.y(), kWorldExtent)))
    return "subgoal not finite or beyond the world extent";
  return std::nullopt;
}

std::optional<std::string> check(const gpmppi_msgs::msg::Goal& m) {
  if (!within(m.x(), kWorldExtent) || !within(m.y(), kWorldExtent) || !within(m.yaw(), kMaxYaw)) {
    return "goal not finite or beyond the world extent";
  }
  return std::nullopt;
}

Pose from_message(const gpmppi_msgs::msg::Odometry& m) { return {m.x(), m.y(), m.yaw()}; }

mppi::Target from_message(const gpmppi_msgs::msg::Goal& m) { return {m.x(), m.y(), m.yaw()}; }

std::vector<mppi::Candidate> from_message(const gpmppi_msgs::msg::Subgoal& m) {
  namespace k = gpmppi_msgs::msg::Subgoal_Constants;
  if (m.status() != k::FRONTIER && m.status() != k::GOAL_VISIBLE) return {};
  // The goal in sight is recommended over every frontier (no frontier's cost is kept against
  // it), and they stay the alternatives.
  const std::uint32_t n = std::min<std::uint32_t>(m.candidate_count(), m.candidates().size());
  const double first = m.status() == k::FRONTIER && m.selected() < n
                           ? m.candidates()[m.selected()].cost()
                           : -std::numeric_limits<double>::infinity();
  std::vector<mppi::Candidate> out{{m.x(), m.y(), first}};
  std::vector<std::pair<float, std::uint32_t>> others;
  for (std::uint32_t i = 0; i < n; ++i) {
    const auto& c = m.candidates()[i];
    const bool recommended = m.status() == k::FRONTIER && i == m.selected();
    if (!recommended && finite(c.x()) && finite(c.y()) && finite(c.cost()))
      others.push_back({c.cost(), i});
  }
  std::sort(others.begin(), others.end());
  for (const auto& [cost, i] : others) {
    out.push_back({m.candidates()[i].x(), m.candidates()[i].y(), cost});
  }
  return out;
}

static_assert(mppi::CrashMap::kInscribed == costmap::kInscribed);

void to_crash_map(const gpmppi_msgs::msg::Costmap& m, mppi::CrashMap& out) {
  out.width = static_cast<int>(m.width());
  out.height = static_cast<int>(m.height());
  out.origin_x = m.origin_x();
  out.origin_y = m.origin_y();
  out.resolution = m.resolution();
  const std::size_t n = static_cast<std::size_t>(out.width) * out.height;
  out.cells.resize(n);
  for (std::size_t i = 0; i < n; ++i) {
    const std::uint8_t c = m.cells()[i];
    out.cells[i] = c == costmap::kUnknown ? 0.f : static_cast<float>(c);
  }
  out.movers.clear();
  const std::uint32_t movers = std::min<std::uint32_t>(m.mover_count(), m.movers().size());
  for (std::uint32_t i = 0; i < movers; ++i) {
    const auto& t = m.movers()[i];
    const std::array<float, 5> mover{t.x(), t.y(), t.vx(), t.vy(), t.radius()};
    // A mover beyond physical bounds would be one the rollouts never meet, or NaN in every sum.
    if (std::all_of(mover.begin(), mover.end(), [](float v) { return std::abs(v) < 1e4f; })) {
      out.movers.push_back(mover);
    }
  }
}

namespace plan_terms = gpmppi_msgs::msg::Plan_Constants;
static_assert(plan_terms::TERMS == mppi::kernels::kTerms &&
              plan_terms::GOAL == mppi::kernels::kGoal &&
              plan_terms::DISTANCE == mppi::kernels::kDistance &&
              plan_terms::COLLISION == mppi::kernels::kCollision &&
              plan_terms::INSCRIBED == mppi::kernels::kInscribed &&
              plan_terms::PROXIMITY == mppi::kernels::kProximity &&
              plan_terms::CONTROL == mppi::kernels::kControl &&
              plan_terms::MOVERS == mppi::kernels::kMovers);

void to_message(const PlanOf& plan, gpmppi_msgs::msg::Plan& p) {
  runtime::to_stamp(plan.stamp_ns, p.stamp());
  runtime::to_stamp(plan.stamp_ns, p.source_stamp());
  p.mode(static_cast<std::uint32_t>(plan.mode));
  p.count(static_cast<std::uint32_t>(plan.poses.size()));
  p.mean_speed(static_cast<float>(plan.result.mean_speed));
  p.target_x(static_cast<float>(plan.target.x));
  p.target_y(static_cast<float>(plan.target.y));
  for (std::size_t i = 0; i < plan.poses.size(); ++i) {
    p.poses()[i].x(plan.poses[i][0]);
    p.poses()[i].y(plan.poses[i][1]);
    p.poses()[i].yaw(plan.poses[i][2]);
  }
  const auto stride = static_cast<std::size_t>(plan.rollout_stride);
  const std::size_t steps = (plan.poses.size() + stride - 1) / stride;
  const std::size_t shown = std::min(plan.rollouts.size(), p.rollouts().size());
  p.rollout_count(static_cast<std::uint32_t>(steps > 0 ? shown / steps : 0));
  p.rollout_steps(static_cast<std::uint32_t>(steps));
  for (std::size_t i = 0; i < shown; ++i) {
    p.rollouts()[i].x(plan.rollouts[i][0]);
    p.rollouts()[i].y(plan.rollouts[i][1]);
    p.rollouts()[i].yaw(plan.rollouts[i][2]);
  }
  std::copy(plan.result.terms.begin(), plan.result.terms.end(), p.term_costs().begin());
  std::copy(plan.result.lethal_share.begin(), plan.result.lethal_share.end(),
            p.lethal_share().begin());
}

}  // namespace gpmppi::planner
