#include "perception/perception_component.hpp"

#include <cmath>
#include <cstdio>
#include <cstring>
#include <optional>

#include "perception/recommender.hpp"
#include "runtime/component/log.hpp"
#include "runtime/component/worker_component.hpp"
#include "runtime/dds/reader.hpp"
#include "runtime/dds/stamp.hpp"
#include "runtime/dds/writer.hpp"

namespace gpmppi::perception {

namespace rt = gpmppi::runtime;

namespace {

namespace k = gpmppi_msgs::msg::Subgoal_Constants;
static_assert(static_cast<std::uint32_t>(Status::kFrontier) == k::FRONTIER &&
              static_cast<std::uint32_t>(Status::kGoalVisible) == k::GOAL_VISIBLE &&
              static_cast<std::uint32_t>(Status::kBadInput) == k::BAD_INPUT &&
              static_cast<std::uint32_t>(Status::kTooFewPoints) == k::TOO_FEW_POINTS &&
              static_cast<std::uint32_t>(Status::kFitFailed) == k::FIT_FAILED);

}  // namespace

std::vector<std::string> PerceptionComponent::Params::validate() const {
  rt::Violations v("perception");
  config::check_ranges(*this, v);
  v.flat(recommender.validate());
  return v.take();
}

namespace {

struct Perception final : rt::WorkerComponent {
  Perception(rt::Context& c, const PerceptionComponent::Params& p)
      : WorkerComponent(c),
        recommender(p.recommender),
        points(c.runtime, rt::topics::kPoints, worker_.waker()),
        goal(c.runtime, rt::topics::kGoal, worker_.waker()),
        surface(c.runtime, rt::topics::kSurface),
        subgoal(c.runtime, rt::topics::kSubgoal) {}
  void run() override;

  void process(const gpmppi_msgs::msg::PointCloud& cloud) {
    const std::int64_t ns = rt::to_ns(cloud.stamp());
    const auto& pose = cloud.sensor_pose();
    const bool pose_ok = std::isfinite(pose.x()) && std::isfinite(pose.y()) &&
                         std::isfinite(pose.qz()) && std::isfinite(pose.qw()) &&
                         cloud.count() <= cloud.points().size();
    const Recommendation* r = nullptr;
    if (pose_ok && goal_xy) {
      const double yaw = 2 * std::atan2(pose.qz(), pose.qw());
      sensor.clear();
      for (std::uint32_t i = 0; i < cloud.count(); ++i) {
        const auto& p = cloud.points()[i];
        sensor.push_back({p.x(), p.y(), p.z()});
      }
      r = &recommender.update(sensor, pose.x(), pose.y(), yaw, goal_xy->first, goal_xy->second);
    } else if (!pose_ok) {
      log("cloud", "refused a cloud with a bad pose or count");
    }
    // Always one Subgoal per cloud, so that a lockstep planner never waits in vain; without a
    // recommendation it says why.
    const std::uint32_t status =
        r ? static_cast<std::uint32_t>(r->status) : (pose_ok ? k::NO_GOAL : k::BAD_INPUT);
    subgoal->publish([&](gpmppi_msgs::msg::Subgoal& s) {
      rt::to_stamp(ns, s.stamp());
      rt::to_stamp(ns, s.source_stamp());
      s.status(status);
      s.selected(r && r->selected >= 0 ? static_cast<std::uint32_t>(r->selected) : 0u);
      s.x(r ? static_cast<float>(r->x) : 0.f);
      s.y(r ? static_cast<float>(r->y) : 0.f);
      const std::size_t n =
          r ? std::min<std::size_t>(r->candidates.size(), s.candidates().size()) : 0;
      s.candidate_count(static_cast<std::uint32_t>(n));
      for (std::size_t i = 0; i < n; ++i) {
        const Candidate& c = r->candidates[i];
        s.candidates()[i].x(static_cast<float>(c.x));
        s.candidates()[i].y(static_cast<float>(c.y));
        s.candidates()[i].azimuth(static_cast<float>(c.azimuth));
        s.candidates()[i].cost(static_cast<float>(c.cost));
      }
    });
    if (!r) return;
    const Grid& g = recommender.params().grid;
    surface.publish([&](gpmppi_msgs::msg::Surface& s) {
      rt::to_stamp(ns, s.stamp());
      rt::to_stamp(ns, s.source_stamp());
      s.azimuth_count(static_cast<std::uint32_t>(g.azimuths));
      s.elevation_count(static_cast<std::uint32_t>(g.elevations));
      s.azimuth_min(static_cast<float>(g.azimuth_min));
      s.azimuth_step(static_cast<float>(g.azimuth_step));
      s.elevation_min(static_cast<float>(g.elevation_min));
      s.elevation_step(static_cast<float>(g.elevation_step));
      s.variance_threshold(static_cast<float>(r->threshold));
      const std::size_t cells = std::min<std::size_t>(r->mean.size(), s.mean().size());
      for (std::size_t i = 0; i < cells; ++i) {
        s.mean()[i] = static_cast<float>(r->mean[i]);
        s.variance()[i] = static_cast<float>(r->variance[i]);
      }
      const std::size_t nf = std::min<std::size_t>(r->frontiers.size(), s.frontiers().size());
      s.frontier_count(static_cast<std::uint32_t>(nf));
      for (std::size_t i = 0; i < nf; ++i) {
        s.frontiers()[i].azimuth(static_cast<float>(r->frontiers[i].azimuth));
        s.frontiers()[i].elevation(static_cast<float>(r->frontiers[i].elevation));
        s.frontiers()[i].variance(static_cast<float>(r->frontiers[i].variance));
        s.frontiers()[i].cells(static_cast<std::uint32_t>(r->frontiers[i].cells));
      }
    });
  }

  Recommender recommender;
  rt::Reader<gpmppi_msgs::msg::PointCloud> points;
  rt::Reader<gpmppi_msgs::msg::Goal> goal;
  rt::Writer<gpmppi_msgs::msg::Surface> surface;
  /// Made when the worker starts; in lockstep once the sim's writers are matched (the
  /// planner's waits for this one: docs/design.md, Lockstep).
  rt::LaterWriter<gpmppi_msgs::msg::Subgoal> subgoal;
  std::optional<std::pair<double, double>> goal_xy;
  std::vector<SensorPoint> sensor;
  rt::Log log{"perception"};
};
}  // namespace

rt::ComponentPtr PerceptionComponent::make(rt::Context& context, const Params& params) {
  return rt::make_component<Perception>(context, params);
}

void Perception::run() {
  if (lockstep() && !worker_.wait_until_true([&] {
        return points.matched_writers() > 0 && goal.matched_writers() > 0;
      })) {
    return;
  }
  subgoal.make();
  while (worker_.wait_for(std::chrono::milliseconds(200))) {
    goal.take([&](const gpmppi_msgs::msg::Goal& g, const rt::SampleMeta&) {
      if (std::isfinite(g.x()) && std::isfinite(g.y())) goal_xy = {{g.x(), g.y()}};
    });
    if (lockstep()) {
      // Every subgoal depends on the goal: take no cloud before it is here (the sim publishes it
      // first, latched, and sends no second scan before this one is answered).
      if (!goal_xy) continue;
      points.take(
          [&](const gpmppi_msgs::msg::PointCloud& c, const rt::SampleMeta&) { process(c); });
    } else {
      points.take_latest(
          [&](const gpmppi_msgs::msg::PointCloud& c, const rt::SampleMeta&) { process(c); });
    }
  }
}

}  // namespace gpmppi::perception
