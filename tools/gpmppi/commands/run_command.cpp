// gpmppi run, the main job (tools/run): GP-MPPI RM on Maze #1 MU1 as
// launch_cfg/maze1_mu1_gp_mppi_rm.yaml, composed in lockstep, then scored and drawn.

#include <sys/resource.h>

#include <chrono>
#include <cstdio>
#include <iostream>
#include <memory>

#include "command.hpp"
#include "commands/launch_command.hpp"
#include "missions/missions.hpp"

namespace gpmppi::tools {

namespace {

// CPU time of this process and its children so far [s], every thread's user and system time.
double cpu_seconds() {
  double s = 0;
  for (int who : {RUSAGE_SELF, RUSAGE_CHILDREN}) {
    rusage u{};
    getrusage(who, &u);
    s += u.ru_utime.tv_sec + u.ru_stime.tv_sec + 1e-6 * (u.ru_utime.tv_usec + u.ru_stime.tv_usec);
  }
  return s;
}

int run_main_job(double duration) {
  const std::string dir = launch_dir();
  const auto& mission = find_mission("maze1_mu1");
  Trial trial = launch_file_trial(mission, "gp_mppi_rm");
  trial.output = dir + trial.output;
  LaunchOptions o;
  o.file = dir + launch_file_stem(mission, "gp_mppi_rm") + ".yaml";
  o.composed = true;
  o.transport = "loopback";  // a self-contained simulation: nothing leaves this host
  o.duration = duration;
  const auto t0 = std::chrono::steady_clock::now();
  const double cpu0 = cpu_seconds();
  const int status = launch(o);
  const double cpu = cpu_seconds() - cpu0;
  const double wall = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  if (status != 0) return status;
  const auto r = score(trial);
  std::printf(
      "\n%s, GP-MPPI RM: %s\n  distance %.2f m, time %.2f s, mean speed %.2f m/s, "
      "A_gp %.1f %% (control steps steered by a GP subgoal)\n"
      "  lockstep:   %.2f s of mission in %.2f s of wall time (start-up included), %.1fx real "
      "time\n"
      "  CPU:        %.2f s over every thread, %.3f s per mission second\n",
      trial.mission.title.c_str(), r.outcome_name().c_str(), r.distance, r.time, r.mean_speed,
      r.a_gp, r.time, wall, r.time / wall, cpu, cpu / r.time);
  write_trajectory_csv(r.trajectory, trial.output + ".csv");  // as `gpmppi mcap export`
  render_trial(trial, r, dir, trial.output + ".png");
  render_velocity_profile(trial, r, trial.output + "_velocity.png");
  std::printf(
      "  picture:    %s.png (orange: steering to a GP subgoal)\n"
      "  velocity:   %s_velocity.png\n"
      "  trajectory: %s.csv\n"
      "  recording:  %s.mcap (every topic; opens in Foxglove)\n",
      trial.output.c_str(), trial.output.c_str(), trial.output.c_str(), trial.output.c_str());
  return r.reached() ? 0 : 1;
}

const bool kRun = register_command("", "run", [](CLI::App& app) {
  auto duration = std::make_shared<double>(900);
  auto* cmd = app.add_subcommand(
      "run",
      "the main job: GP-MPPI RM on Maze #1 MU1, composed, in lockstep; pictures and an MCAP");
  cmd->add_option("--duration", *duration, "give up after this many wall seconds");
  return Command{cmd, [duration] { return run_main_job(*duration); }};
});

}  // namespace

}  // namespace gpmppi::tools
