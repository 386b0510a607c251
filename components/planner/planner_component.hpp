#pragma once
// The MPPI planner as a component: Costmap, Subgoal, Odometry, Goal in; rt/cmd_vel and Plan out,
// in realtime (own 30 Hz timer, latest inputs) or lockstep (one command per odometry tick, once
// the costmap, and for GP-MPPI the subgoal, of the latest scan are in).

#include <memory>
#include <string>
#include <vector>

#include "mppi/escape.hpp"
#include "mppi/guidance.hpp"
#include "mppi/params.hpp"
#include "mppi/presets.hpp"
#include "runtime/component/component.hpp"
#include "runtime/component/params.hpp"

namespace gpmppi::planner {

struct PlannerComponent {
  struct Params {
    mppi::Controller controller = mppi::Controller::kGpMppiRm;
    /// Sets the defaults of mppi, guidance and escape (core/mppi/presets.hpp). Keys given in the
    /// file still win.
    mppi::Preset preset = mppi::Preset::kGpmppi;
    double goal_tolerance = 0.25;      ///< stop within this of the goal [m] …
    double goal_yaw_tolerance = 0.15;  ///< … and this of its heading [rad]
    /// realtime: zero velocity when the last odometry came longer ago, or the costmap's scan is
    /// older than the last odometry by more than this (by their stamps: a backlog delivered after
    /// a stall arrives now but is old) [s]
    double max_input_age = 0.5;
    /// realtime: GP-MPPI steers to the goal, as MPPI does, while the latest subgoal's scan is
    /// older than the last odometry by more than this (perception stopped or killed) [s]
    double max_subgoal_age = 1.0;
    double lockstep_deadline =
        10;  ///< lockstep: wall seconds to wait for an input before saying so [s]
    /// cmd_vel as geometry_msgs/TwistStamped (header: the odometry's stamp, base_frame), as
    /// ros2_control's diff_drive_controller takes it with use_stamped_vel; false: Twist (the sim).
    bool cmd_vel_stamped = false;
    std::string base_frame = "base_link";
    mppi::MppiParams mppi;          ///< the optimiser; its dt is also the realtime cycle period
    mppi::GuidanceParams guidance;  ///< what MPPI steers to (SM, RM)
    mppi::EscapeParams escape;      ///< what it steers to once the robot has stood still

    template <class V>
    void visit(V& v) {
      using namespace config;
      v("controller", controller, choice(mppi::controller_names()));
      v("preset", preset, choice(mppi::preset_names()));
      v("goal_tolerance", goal_tolerance, gt(0, "m"));
      v("goal_yaw_tolerance", goal_yaw_tolerance, gt(0, "rad"));
      v("max_input_age", max_input_age, gt(0, "s"));
      v("max_subgoal_age", max_subgoal_age, gt(0, "s"));
      v("lockstep_deadline", lockstep_deadline, gt(0, "s"));
      v("cmd_vel_stamped", cmd_vel_stamped);
      v("base_frame", base_frame, rule("a frame name when cmd_vel_stamped"));
      v(flat, mppi);
      v(flat, guidance);
      v(flat, escape);
    }
    std::vector<std::string> validate() const;
    /// These params' controller and preset, with the preset's defaults (see parse_params).
    Params with_preset() const;
  };

  /// cmd_vel (/cmd_vel): remap it to a command mux's input (cmd_mux, navigation).
  static const runtime::TopicKeys& topics();
  /// The component, not started.
  static runtime::ComponentPtr make(runtime::Context& context, const Params& params);
};

}  // namespace gpmppi::planner
