#pragma once
// What MPPI steers to (Section III-C): the goal (MPPI, log-MPPI), always the GP subgoal (GP-MPPI
// simple mode), or the goal with the subgoal taking over while the robot is about to stall
// (GP-MPPI recovery mode).

#include <deque>
#include <optional>
#include <string>
#include <vector>

#include "config/field.hpp"
#include "mppi/optimizer.hpp"

namespace gpmppi::mppi {

enum class Controller { kMppi, kLogMppi, kGpMppiSm, kGpMppiRm };
/// "mppi", "log_mppi", "gp_mppi_sm", "gp_mppi_rm", in the order of Controller.
const std::vector<std::string>& controller_names();
/// One of controller_names(); throws std::invalid_argument otherwise.
Controller parse_controller(const std::string& name);

enum class Mode { kDirect = 0, kSimple = 1, kRecovery = 2 };  ///< as Plan.mode

/// The sampler a controller uses: log-MPPI's normal–log-normal mixture, else Gaussian.
Sampler sampler_of(Controller controller);

/// A subgoal as the recommender scored it: world [m] and J_gp.
struct Candidate {
  double x = 0, y = 0;
  double cost = 0;
};

struct GuidanceParams {
  double u_th = 0.55;  ///< RM engages while the mean |v| of the optimal sequence is below [m/s]
  double goal_radius = 1.0;  ///< RM never engages this close to the goal [m]
  /// Once engaged, RM stays for at least this many cycles (0: none, as the paper): without it the
  /// target flips between goal and subgoal every few cycles while mu_u hovers about u_th.
  int hysteresis = 30;
  /// SM steers to the goal itself this close to it (0: always to the subgoal, as the paper) [m].
  double sm_goal_radius = 1.5;
  /// The subgoal steered to is kept while its frontier is still a candidate (one within
  /// subgoal_reached of where it was; a frontier moves with the robot) whose cost is within
  /// subgoal_margin of the best one's, and the robot is not within subgoal_reached of it (0: the
  /// best every cycle, as the paper): frontiers of about the same cost must not take turns
  /// (docs/paper.md, What gpmppi does differently by default).
  double subgoal_margin = 5;     ///< [J_gp: 5 is 1 m nearer the goal at k_dst = 5]
  double subgoal_reached = 1.5;  ///< [m]
  /// A candidate within visited_radius of where the robot has been costs visited_cost more
  /// (0: J_gp alone, as the paper), so that it does not go round the same loop again [J_gp].
  double visited_cost = 25;
  double visited_radius = 1.0;  ///< [m]
  /// RM engages on mu_u only after a cycle toward the goal (false: after any cycle, the paper,
  /// and so on the first, with the robot at rest).
  bool stall_on_goal_only = true;
  /// RM engages also when the best plan toward the goal goes through an obstacle
  /// (StepResult::plan_blocked): such a plan may keep mu_u high while the robot waits at a wall
  /// (false: on mu_u alone, the paper).
  bool engage_on_blocked_plan = true;
  /// A held subgoal the robot came no subgoal_progress closer to in subgoal_stall cycles is given
  /// up (a frontier seen through a gap the robot does not fit): for subgoal_ban cycles no
  /// candidate within subgoal_ban_radius of it is chosen; the next best is (0: never, the paper).
  int subgoal_stall = 90;
  double subgoal_progress = 0.25;  ///< [m]
  int subgoal_ban = 300;
  double subgoal_ban_radius = 1.5;  ///< [m]

  std::vector<std::string> validate() const;
  template <class V>
  void visit(V& v) {
    using namespace config;
    v("u_th", u_th, ge(0, "m/s"));
    v("goal_radius", goal_radius, ge(0, "m"));
    v("hysteresis", hysteresis, ge(0, "cycles"));
    v("sm_goal_radius", sm_goal_radius, ge(0, "m"));
    v("subgoal_reached", subgoal_reached, ge(0, "m"));
    v("subgoal_margin", subgoal_margin, ge(0, "J_gp"));
    v("visited_cost", visited_cost, ge(0, "J_gp"));
    v("visited_radius", visited_radius, gt(0, "m"));
    v("stall_on_goal_only", stall_on_goal_only);
    v("engage_on_blocked_plan", engage_on_blocked_plan);
    v("subgoal_stall", subgoal_stall, ge(0, "cycles"));
    v("subgoal_progress", subgoal_progress, ge(0, "m"));
    v("subgoal_ban", subgoal_ban, ge(0, "cycles"));
    v("subgoal_ban_radius", subgoal_ban_radius, ge(0, "m"));
  }
};

class Guidance {
 public:
  Guidance(Controller controller, const GuidanceParams& params);
  /// The target of the next cycle. mean_speed is mu_u of the previous cycle, plan_blocked its
  /// StepResult::plan_blocked; subgoals are the latest GP recommendation's candidates, the
  /// recommended one first (empty: none).
  Target choose(double x, double y, const Target& goal, const std::vector<Candidate>& subgoals,
                double mean_speed, bool plan_blocked);
  Mode mode() const { return mode_; }

 private:
  Controller controller_;
  GuidanceParams params_;
  /// The subgoal to steer to now: the held one, or the best of subgoals not given up.
  Target commit(double x, double y, const std::vector<Candidate>& subgoals);
  /// The candidate that is the held subgoal's frontier this cycle, if it is still worth keeping
  /// (within subgoal_margin of best_score, the best candidate's score).
  const Candidate* kept(double x, double y, const std::vector<Candidate>& subgoals,
                        double best_score) const;
  bool banned(const Candidate& t) const;
  /// J_gp and visited_cost if the robot has been there.
  double score(const Candidate& c) const;

  Mode mode_ = Mode::kDirect;
  int engaged_for_ = 0;
  bool toward_goal_ = false;  ///< the last cycle steered to the goal: its mu_u is a measure
  std::optional<Candidate> held_;
  std::optional<Candidate> tracked_;  ///< the subgoal progress is measured to
  double closest_ = 0;                ///< the robot's closest approach to it [m]
  int no_progress_for_ = 0;           ///< cycles since it last came subgoal_progress closer
  struct Ban {
    double x, y;
    int cycles_left;
  };
  std::vector<Ban> bans_;
  struct Point {
    double x, y;
  };
  /// Where the robot has been, visited_radius / 2 apart; the last kTrailPoints only (1 km at the
  /// default radius), so that scoring stays cheap however long the robot drives.
  static constexpr std::size_t kTrailPoints = 2000;
  std::deque<Point> trail_;
};

}  // namespace gpmppi::mppi
