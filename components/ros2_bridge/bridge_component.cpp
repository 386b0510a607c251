#include "bridge_component.hpp"

#include <chrono>
#include <cmath>
#include <cstdio>
#include <map>
#include <optional>

#include "conversions.hpp"
#include "ros2_bridge/standard_outputs.hpp"
#include "runtime/component/input_watch.hpp"
#include "runtime/component/log.hpp"
#include "runtime/component/worker_component.hpp"
#include "runtime/dds/reader.hpp"
#include "runtime/dds/stamp.hpp"
#include "runtime/dds/writer.hpp"

namespace gpmppi::ros2_bridge {

namespace rt = gpmppi::runtime;
using gpmppi_msgs::msg::Costmap;
using gpmppi_msgs::msg::Plan;

std::vector<std::string> BridgeComponent::Params::validate() const {
  rt::Violations v("ros2_bridge");
  config::check_ranges(*this, v);
  v.require(!frame_id.empty(), "frame_id", frame_id, "a frame name");
  v.require(!base_frame.empty(), "base_frame", base_frame, "a frame name");
  return v.take();
}

const rt::TopicKeys& BridgeComponent::topics() {
  static const rt::TopicKeys topics{{"points", "/velodyne_points"},
                                    {"odom", "/odom"},
                                    {"goal", "/goal_pose"},
                                    {"costmap_grid", "/gpmppi/costmap_grid"},
                                    {"path", "/gpmppi/path"},
                                    {"markers", "/gpmppi/markers"},
                                    {"clock", "/clock"},
                                    {"tf", "/tf"},
                                    {"tf_static", "/tf_static"}};
  return topics;
}

namespace {

struct Bridge final : rt::WorkerComponent {
  Bridge(rt::Context& c, const BridgeComponent::Params& p)
      : WorkerComponent(c),
        params_(p),
        outputs(p.frame_id),
        points_name(c.topic("points", BridgeComponent::topics())),
        odom_name(c.topic("odom", BridgeComponent::topics())),
        goal_name(c.topic("goal", BridgeComponent::topics())),
        grid_name(c.topic("costmap_grid", BridgeComponent::topics())),
        path_name(c.topic("path", BridgeComponent::topics())),
        markers_name(c.topic("markers", BridgeComponent::topics())),
        clock_name(c.topic("clock", BridgeComponent::topics())),
        tf_name(c.topic("tf", BridgeComponent::topics())),
        tf_static_name(c.topic("tf_static", BridgeComponent::topics())),
        points_in(c.runtime, {points_name, rt::QosProfile::kSensorData}, worker_.waker()),
        odom_in(c.runtime, {odom_name, rt::QosProfile::kSensorData}, worker_.waker(), 100),
        goal_in(c.runtime, {goal_name, rt::QosProfile::kCommand}, worker_.waker()),
        costmap_in(c.runtime, rt::topics::kCostmap, worker_.waker()),
        plan_in(c.runtime, rt::topics::kPlan, worker_.waker()),
        subgoal_in(c.runtime, rt::topics::kSubgoal, worker_.waker()),
        clock_in(c.runtime, rt::topics::kClock, worker_.waker()),
        tf_in(c.runtime, {tf_name, rt::QosProfile::kSensorData}, worker_.waker(), 100),
        tf_static_in(c.runtime, {tf_static_name, rt::QosProfile::kLatched}, worker_.waker(), 100),
        points_out(c.runtime, rt::topics::kPoints),
        odom_out(c.runtime, rt::topics::kOdom),
        goal_out(c.runtime, rt::topics::kGoal),
        grid_out(c.runtime, {grid_name, rt::QosProfile::kLatched}),
        path_out(c.runtime, {path_name, rt::QosProfile::kStream}),
        markers_out(c.runtime, {markers_name, rt::QosProfile::kStream}),
        clock_out(c.runtime, {clock_name, rt::QosProfile::kCommand}) {}
  void run() override;
  void add_pose(const PoseSample& pose, const gpmppi_msgs::msg::Odometry& odom);
  void take_tf_poses();
  void take_odometry();
  void take_goals();
  void take_points(bool tf_pose);

  const BridgeComponent::Params params_;

  StandardOutputs outputs;  // the costmap, plan and guidance as standard messages
  std::string points_name, odom_name, goal_name, grid_name, path_name, markers_name, clock_name,
      tf_name, tf_static_name;
  rt::Reader<sensor_msgs::msg::PointCloud2> points_in;
  rt::Reader<nav_msgs::msg::Odometry> odom_in;
  rt::Reader<geometry_msgs::msg::PoseStamped> goal_in;
  rt::Reader<Costmap> costmap_in;
  rt::Reader<Plan> plan_in;
  rt::Reader<gpmppi_msgs::msg::Subgoal> subgoal_in;
  rt::Reader<gpmppi_msgs::msg::Clock> clock_in;
  rt::Reader<tf2_msgs::msg::TFMessage> tf_in, tf_static_in;
  rt::Writer<gpmppi_msgs::msg::PointCloud> points_out;
  rt::Writer<gpmppi_msgs::msg::Odometry> odom_out;
  rt::Writer<gpmppi_msgs::msg::Goal> goal_out;
  rt::Writer<nav_msgs::msg::OccupancyGrid> grid_out;
  rt::Writer<nav_msgs::msg::Path> path_out;
  rt::Writer<visualization_msgs::msg::MarkerArray> markers_out;
  rt::Writer<rosgraph_msgs::msg::Clock> clock_out;

  PoseHistory history;
  std::optional<PoseSample> last_pose;
  StaticTransforms transforms;
  std::map<std::string, Mount> mounts;  // by cloud frame, until /tf_static changes

  // The mount of a cloud frame: base_frame <- frame by /tf_static, else the params; found once per
  // frame (and said), not per cloud.
  const Mount& mount_of(const std::string& frame, const Mount& from_params,
                        const std::string& base_frame) {
    if (auto it = mounts.find(frame); it != mounts.end()) return it->second;
    const std::optional<Rigid> linked = transforms.lookup(base_frame, frame);
    const Mount& m = mounts[frame] = linked ? mount_from(*linked) : from_params;
    const std::string source = linked ? tf_static_name + " " + base_frame + " <- " + frame
                                      : "the sensor_* params (no static transform to it)";
    log.say(
        "clouds in frame '%s' placed with %s: (%.3f, %.3f, %.3f) m, yaw "
        "%.3f rad%s",
        frame.c_str(), source.c_str(), m.x, m.y, m.z, m.yaw, m.tilted ? ", tilted" : "");
    return m;
  }
  std::vector<Point> points;
  std::uint32_t seq = 0, goal_id = 0;
  rt::Log log{"ros2_bridge"};

  // Refused inputs, for the watch: how many, and why the last.
  struct Refused {
    std::uint64_t count = 0;
    std::string why;
    void operator()(std::string reason) {
      ++count;
      why = std::move(reason);
    }
  };
  Refused points_refused, pose_refused, goal_refused;
  rt::InputWatch watch;
  template <class T>
  static rt::InputStatus status(const std::string& topic, const rt::Reader<T>& reader,
                                const Refused& refused, bool once = false) {
    return {rt::ros_topic_name(topic),
            rt::ros_type_name(reader.type_name()),
            reader.matched_writers(),
            reader.received(),
            refused.count,
            refused.why,
            once};
  }
  // Says what the robot's inputs lack, by the names the launch file gave them.
  void watch_inputs(bool tf_pose) {
    const std::string line = watch.update(
        rt::InputWatch::Clock::now(),
        {status(points_name, points_in, points_refused),
         tf_pose ? status(tf_name, tf_in, pose_refused) : status(odom_name, odom_in, pose_refused),
         status(goal_name, goal_in, goal_refused, true)});
    if (!line.empty()) log.say("%s", line.c_str());
  }
};
}  // namespace

rt::ComponentPtr BridgeComponent::make(rt::Context& context, const Params& params) {
  return rt::make_component<Bridge>(context, params);
}

void Bridge::run() {
  const bool tf_pose = params_.pose_source == BridgeComponent::Params::PoseSource::kTf;
  while (worker_.wait_for(std::chrono::milliseconds(100))) {
    tf_static_in.take([&](const tf2_msgs::msg::TFMessage& m, const rt::SampleMeta&) {
      for (const auto& t : m.transforms()) {
        transforms.add(t.header().frame_id(), t.child_frame_id(), rigid_of(t.transform()));
      }
      mounts.clear();  // a frame may be linked now, or linked otherwise
    });
    // The base pose first, so that a cloud that came with it finds its pose.
    if (tf_pose) {
      take_tf_poses();
    } else {
      take_odometry();
    }
    take_goals();
    take_points(tf_pose);
    costmap_in.take_latest(
        [&](const Costmap& m, const rt::SampleMeta&) { grid_out.write(outputs.of(m)); });
    plan_in.take_latest(
        [&](const Plan& m, const rt::SampleMeta&) { path_out.write(outputs.of(m)); });
    subgoal_in.take_latest([&](const gpmppi_msgs::msg::Subgoal& m, const rt::SampleMeta&) {
      markers_out.write(outputs.of(m));
    });
    // The simulator's time, for ROS 2 nodes run with use_sim_time (a robot has no such clock).
    clock_in.take_latest([&](const gpmppi_msgs::msg::Clock& m, const rt::SampleMeta&) {
      rosgraph_msgs::msg::Clock c;
      c.clock(m.stamp());
      clock_out.write(c);
    });
    watch_inputs(tf_pose);
  }
}

void Bridge::add_pose(const PoseSample& pose, const gpmppi_msgs::msg::Odometry& odom) {
  history.add(pose);
  last_pose = pose;
  odom_out.publish([&](gpmppi_msgs::msg::Odometry& out) { out = odom; });
}

// The base pose from /tf: only frame_id <- base_frame; the mount comes from /tf_static.
void Bridge::take_tf_poses() {
  tf_in.take([&](const tf2_msgs::msg::TFMessage& m, const rt::SampleMeta&) {
    for (const auto& t : m.transforms()) {
      if (t.header().frame_id() != params_.frame_id || t.child_frame_id() != params_.base_frame) {
        continue;
      }
      PoseSample pose;
      if (auto error = to_pose(t, pose)) {
        pose_refused(*error);
        log("tf", tf_name + " " + params_.frame_id + " <- " + params_.base_frame + ": " + *error +
                      "; dropped");
        continue;
      }
      gpmppi_msgs::msg::Odometry odom;
      to_internal(pose, last_pose, odom);
      add_pose(pose, odom);
    }
  });
}

void Bridge::take_odometry() {
  odom_in.take([&](const nav_msgs::msg::Odometry& m, const rt::SampleMeta&) {
    gpmppi_msgs::msg::Odometry odom;
    if (auto error = to_internal(m, odom)) {
      pose_refused(*error);
      return (void)log("odom", odom_name + ": " + *error + "; dropped");
    }
    add_pose({rt::to_ns(m.header().stamp()), odom.x(), odom.y(), odom.yaw()}, odom);
  });
}

void Bridge::take_goals() {
  goal_in.take([&](const geometry_msgs::msg::PoseStamped& m, const rt::SampleMeta&) {
    gpmppi_msgs::msg::Goal goal;
    if (auto error = to_internal(m, ++goal_id, goal)) {
      goal_refused(*error);
      return (void)log("goal", goal_name + ": " + *error + "; ignored");
    }
    log.say("goal %u (%.2f, %.2f, %.2f rad)", goal.id(), goal.x(), goal.y(), goal.yaw());
    goal_out.publish([&](gpmppi_msgs::msg::Goal& out) { out = goal; });
  });
}

// The latest cloud, placed in the map frame by the base pose at its stamp.
void Bridge::take_points(bool tf_pose) {
  const Mount from_params{params_.sensor_x, params_.sensor_y, params_.sensor_z, params_.sensor_yaw};
  const auto max_gap_ns = static_cast<std::int64_t>(params_.max_pose_gap * 1e9);
  const std::string pose_topic =
      tf_pose ? tf_name + " (" + params_.frame_id + " <- " + params_.base_frame + ")" : odom_name;
  points_in.take_latest([&](const sensor_msgs::msg::PointCloud2& m, const rt::SampleMeta&) {
    CloudRead read;
    if (auto error = read_points(m, static_cast<std::size_t>(params_.max_points), points, read)) {
      points_refused(*error);
      return (void)log("cloud", points_name + ": " + *error + "; dropped");
    }
    if (read.stride > 1) {
      log("stride", points_name + ": " + std::to_string(read.finite) + " finite points; every " +
                        std::to_string(read.stride) + "th kept (max_points " +
                        std::to_string(params_.max_points) + ")");
    }
    const std::int64_t stamp = rt::to_ns(m.header().stamp());
    const std::optional<PoseSample> base = history.at(stamp, max_gap_ns);
    if (!base) {
      points_refused("no base pose on " + pose_topic + " near its stamp");
      return (void)log("pose", points_name + ": no base pose on " + pose_topic + " within " +
                                   std::to_string(params_.max_pose_gap) +
                                   " s of the cloud's stamp (" + std::to_string(stamp * 1e-9) +
                                   " s); cloud dropped");
    }
    const Mount& mount = mount_of(m.header().frame_id(), from_params, params_.base_frame);
    points_out.publish([&](gpmppi_msgs::msg::PointCloud& out) {
      to_internal(points, *base, mount, m.header().stamp(), seq++, out);
    });
  });
}

}  // namespace gpmppi::ros2_bridge
