#pragma once
// The simulator as a component: publishes Clock, Odometry, PointCloud and the Goal, drives the
// base from rt/cmd_vel in realtime or lockstep (docs/design.md, Lockstep), and at the end
// publishes how the Episode ended.

#include <memory>
#include <string>
#include <vector>

#include "runtime/component/component.hpp"
#include "runtime/component/params.hpp"
#include "sim/diff_drive.hpp"
#include "sim/episode.hpp"
#include "sim/lidar.hpp"

namespace gpmppi::sim {

struct SimComponent {
  struct Params {
    std::string world;              ///< .yaml, .world, .sdf or .csv; relative to the launch file
    runtime::Pose2D start;          ///< [m, m, rad]
    runtime::Pose2D goal;           ///< [m, m, rad]
    int seed = 1;                   ///< LiDAR noise
    double control_hz = 30;         ///< ticks per second [Hz]
    int scan_every = 3;             ///< ticks per LiDAR scan (10 Hz at 30 Hz)
    sim::LidarParams lidar;         ///< beams, columns, …; scans at control_hz / scan_every
    sim::DiffDriveParams base;      ///< max_linear, max_angular_accel, …
    sim::EpisodeParams episode;     ///< time_limit, stuck_time, … (it ends at `goal`)
    double lockstep_deadline = 10;  ///< wall seconds to wait for a command before giving up [s]
    bool exit_on_end = false;       ///< end the launch (SIGTERM to the launcher) with the episode
    bool progress = false;          ///< a progress line on stderr every simulated second

    template <class V>
    void visit(V& v) {
      using namespace config;
      v("world", world, rule("a world file"));
      v("start", start, rule(kPoseRule));
      v("goal", goal, rule(kPoseRule));
      v("seed", seed);
      v("control_hz", control_hz, in(1, 1000, "Hz"));
      v("scan_every", scan_every, ge(1, "ticks"));
      v(flat, lidar);
      v(flat, base);
      v(flat, episode);
      v("lockstep_deadline", lockstep_deadline, gt(0, "s"));
      v("exit_on_end", exit_on_end);
      v("progress", progress);
    }
    static constexpr const char* kPoseRule = "within 1,000 km of the origin";
    std::vector<std::string> validate() const;
    /// The world loads (relative to base_dir).
    std::vector<std::string> check_files(const std::string& base_dir) const;
  };

  /// The topics a launch file may remap: a robot driver in between (docs/ros2.md) takes the
  /// simulator's data off the stack's names.
  static const runtime::TopicKeys& topics();
  /// The component, not started. Throws runtime::ConfigError when the world cannot be loaded.
  static runtime::ComponentPtr make(runtime::Context& context, const Params& params);
};

}  // namespace gpmppi::sim
