#pragma once
// The paper's missions (Section IV), a trial of one controller on one as a launch file, and the
// scoring of a finished trial from its recording alone (the Episode, odometry, plans, subgoals,
// costmaps): outcome, distance, time, mean speed, A_gp. Shared by `gpmppi run` and
// `gpmppi bench table1`.

#include <array>
#include <cstdint>
#include <optional>
#include <string>
#include <vector>

#include "sim/episode.hpp"

namespace gpmppi::tools {

/// Episode limits shared by every trial.
inline constexpr double kTimeLimit = 120;  ///< [s of sim time]
inline constexpr double kStuckTime = 30;   ///< no progress toward the goal for this long: stuck

struct Mission {
  std::string name;                   ///< forest1, maze1_mu1, maze1_mu2
  std::string title;                  ///< "Forest #1", "Maze #1 MU1", ...
  std::string world;                  ///< absolute, or relative to launch_cfg/
  std::array<double, 3> start, goal;  ///< x, y [m], yaw [rad]
  double time_limit = kTimeLimit;     ///< [s of sim time]
};
const std::vector<Mission>& missions();
/// Throws std::invalid_argument for an unknown name.
const Mission& find_mission(const std::string& name);
/// The missions' names, in order.
std::vector<std::string> mission_names();
/// mppi, log_mppi, gp_mppi_sm, gp_mppi_rm
const std::vector<std::string>& controllers();
bool uses_perception(const std::string& controller);
/// The mission's world file: as it is when absolute, else under launch_dir.
std::string world_path(const Mission& mission, const std::string& launch_dir);

/// Params given on a bench's command line for every trial, each "key: value, ..." over the
/// trial's own (--planner "preset: paper", --costmap …, --perception "mode: full").
struct ExtraParams {
  std::string planner, costmap, perception;
};

struct Trial {
  Mission mission;
  std::string controller;
  int seed = 1;             ///< the sim's LiDAR noise and the planner's sampling
  std::string output;       ///< path without extension: .csv, .json and .mcap are written there
  bool record_all = false;  ///< every topic to the MCAP, else plans, subgoals and costmaps
  bool progress = false;
  ExtraParams extra = {};
  /// Split processes on wall-clock time instead of composed lockstep: what a robot runs, and not
  /// repeatable.
  bool realtime = false;
};

/// Checks every trial's planner, costmap and perception params (the extra over the base) before any
/// trial starts; prints what is wrong, one line each after "gpmppi bench label: ", and returns
/// false then.
bool params_ok(const std::vector<Trial>& trials, const std::string& label);

/// The launch file (lockstep) of a trial; paths in it are absolute or relative to base_dir.
std::string launch_yaml(const Trial& trial, const std::string& launch_dir);

/// t, x, y, yaw, v, omega per odometry message of a recording (a tick), in its order.
using Trajectory = std::vector<std::array<double, 6>>;

struct TrialResult {
  /// How the episode ended, from its Episode message; none when the trial could not be scored.
  std::optional<sim::Outcome> outcome;
  double distance = 0, time = 0, mean_speed = 0;  ///< [m], [s], [m/s]
  double a_gp = 0;                                ///< control steps steered by a GP subgoal [%]
  Trajectory trajectory;
  std::vector<int> mode;                        ///< per tick: 0 goal, 1 SM, 2 RM
  std::vector<float> mean_speed_plan;           ///< per tick: mu_u
  std::vector<std::array<double, 2>> subgoals;  ///< every FRONTIER subgoal
  /// What the planner saw and did last (a failure's picture), from the MCAP.
  struct LastCycle {
    double time = 0;  ///< of the last plan [s]
    double costmap_origin_x = 0, costmap_origin_y = 0, costmap_resolution = 0;
    int costmap_width = 0, costmap_height = 0;
    std::vector<std::uint8_t> costmap;        ///< nav2 values; empty when none was recorded
    std::vector<std::array<double, 2>> plan;  ///< the predicted optimal trajectory
    std::vector<std::vector<std::array<double, 2>>> rollouts;  ///< sampled rollouts
    int mode = 0;
    std::array<double, 2> target{};
    std::vector<std::array<double, 3>> candidates;  ///< the last subgoal's: x, y, J_gp
    int selected = -1;                              ///< index of the chosen one, else -1
    std::vector<float> term_costs, lethal_share;    ///< the last plan's (Plan.idl)
  } last;
  bool reached() const { return outcome == sim::Outcome::kReached; }
  /// The outcome's name, "failed" when there is none.
  std::string outcome_name() const { return outcome ? sim::to_string(*outcome) : "failed"; }
};

/// Starts `gpmppi launch yaml [--composed] --domain domain [extra…]` as a child of this program,
/// stdout and stderr to log; returns its pid, or -1.
int spawn_launch(const std::string& yaml, int domain, const std::string& log,
                 const std::vector<std::string>& extra = {}, bool composed = true);

/// Runs the trials, jobs at a time, each a child on a domain it holds (DomainLease), with a
/// progress bar labelled label; false when SIGINT or SIGTERM stopped them (the running ones are
/// ended).
bool run_trials(const std::vector<Trial>& trials, int jobs, const std::string& label,
                const std::string& launch_dir);

/// launch_cfg/<stem>.yaml is the launch file of a mission and controller; it writes ../out/<stem>.*
std::string launch_file_stem(const Mission& mission, const std::string& controller);
/// The trial that file runs (seed 1, every topic recorded, output relative to launch_cfg/).
Trial launch_file_trial(const Mission& mission, const std::string& controller);
/// Writes launch_cfg/<mission>_<controller>.yaml for every mission and controller.
int write_mission_launch_files(const std::string& launch_dir);

/// Reads a finished trial's MCAP; throws std::runtime_error when it is missing or malformed.
TrialResult score(const Trial& trial);

Trajectory read_trajectory(const std::string& mcap_file);
/// The trajectory as CSV (t,x,y,yaw,v,omega): 9 significant digits give the odometry's floats
/// back exactly. Throws std::runtime_error when the file cannot be written.
void write_trajectory_csv(const Trajectory& trajectory, const std::string& path);

/// The trajectory over the world: RM (and SM) segments coloured, subgoals marked.
void render_trial(const Trial& trial, const TrialResult& result, const std::string& launch_dir,
                  const std::string& png);
/// The last seconds of a trial, close up: the last costmap, the trajectory, the plan and the
/// sampled rollouts, the subgoal candidates and the target, with the mode and outcome.
void render_last_seconds(const Trial& trial, const TrialResult& result,
                         const std::string& launch_dir, const std::string& png);
/// v and mu_u against time with the planner's u_th, RM spans shaded (the paper's Figs. 4-5).
void render_velocity_profile(const Trial& trial, const TrialResult& result, const std::string& png);

}  // namespace gpmppi::tools
