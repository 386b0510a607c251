#pragma once
// The MPPI planner as a component: Costmap, Subgoal, Odometry, Goal in; rt/cmd_vel and Plan out,
// in realtime (own 30 Hz timer, latest inputs) or lockstep (one command per odometry tick, once
// the costmap, and for GP-MPPI the subgoal, of the latest scan are in).

#include <memory>
#include <string>
#include <vector>

#include "runtime/component.hpp"
#include "runtime/params.hpp"
#include "runtime/worker.hpp"

namespace gpmppi::planner {

class PlannerComponent : public runtime::Component {
 public:
  struct Params {
    std::string controller = "gp_mppi_rm";  ///< mppi, log_mppi, gp_mppi_sm, gp_mppi_rm
    int samples = 2528;                     ///< rollouts M
    int horizon_steps = 180;                ///< N
    double lambda = 0;                      ///< 0: the paper's (0.572 MPPI, 0.169 log-MPPI)
    int seed = 1;
    int threads = 2;
    double control_hz = 30;            ///< realtime cycle rate [Hz]; dt = 1 / control_hz
    double u_th = 0.55;                ///< RM threshold on mean |v| [m/s]
    double rm_goal_radius = 1.0;       ///< RM never engages this close to the goal [m]
    int rm_hysteresis = 0;             ///< RM cycles held once engaged
    double goal_tolerance = 0.25;      ///< stop within this of the goal [m] …
    double goal_yaw_tolerance = 0.15;  ///< … and this of its heading [rad]
    double max_input_age = 0.5;  ///< realtime: zero velocity when odometry or costmap is older [s]
    double lockstep_deadline =
        10;  ///< lockstep: wall seconds to wait for an input before saying so [s]
    // The authors' released code, as options (docs/paper.md):
    bool dt_scaled_cost = false;
    bool crash_persists = false;  ///< a crashed rollout pays every step after (see README)
    double rollout_clamp = 1.0;
    bool aim_heading = false;
    bool hold_last_control = false;

    template <class V>
    void visit(V& v) {
      v("controller", controller);
      v("samples", samples);
      v("horizon_steps", horizon_steps);
      v("lambda", lambda);
      v("seed", seed);
      v("threads", threads);
      v("control_hz", control_hz);
      v("u_th", u_th);
      v("rm_goal_radius", rm_goal_radius);
      v("rm_hysteresis", rm_hysteresis);
      v("goal_tolerance", goal_tolerance);
      v("goal_yaw_tolerance", goal_yaw_tolerance);
      v("max_input_age", max_input_age);
      v("lockstep_deadline", lockstep_deadline);
      v("dt_scaled_cost", dt_scaled_cost);
      v("crash_persists", crash_persists);
      v("rollout_clamp", rollout_clamp);
      v("aim_heading", aim_heading);
      v("hold_last_control", hold_last_control);
    }
    std::vector<std::string> validate() const;
  };

  PlannerComponent(runtime::Context& context, const Params& params);
  ~PlannerComponent() override;
  void start() override;
  void stop() override;

 private:
  struct Impl;
  void run();

  Params params_;
  runtime::Mode mode_;
  runtime::Worker worker_;
  std::unique_ptr<Impl> impl_;
};

}  // namespace gpmppi::planner
