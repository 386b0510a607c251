// The closed loop through launch files as users run them (launch_cfg/*.yaml, outputs moved to a
// temporary folder): GP-MPPI RM reaches the MU1 goal where plain MPPI is trapped in the U (the
// paper's shape of result; RM as a rate over five seeds, so that no result hangs on one
// trajectory), it avoids the movers of the crossing, and a lockstep run is bit-identical composed
// and split, with movers too.
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <sstream>

#include "process.hpp"

namespace gpmppi {
namespace {

namespace fs = std::filesystem;
using testing::Process;

const std::string kGpmppi = GPMPPI_BIN;
const std::string kLaunch = std::string(GPMPPI_SOURCE_DIR) + "/launch_cfg/";

void replace_all(std::string& s, const std::string& from, const std::string& to) {
  for (std::size_t at = s.find(from); at != std::string::npos; at = s.find(from, at + to.size())) {
    s.replace(at, from.size(), to);
  }
}

// launch_cfg/<name>.yaml with its worlds found and its outputs (and nothing else) moved to dir;
// an optional time limit in place of the file's, a seed (sim and planner) in place of 1, and a
// perception mode in place of fixed.
std::string staged(const std::string& name, const fs::path& dir, const std::string& tag,
                   const std::string& time_limit = "", int seed = 1,
                   const std::string& perception_mode = "fixed") {
  std::string text = testing::read_file(kLaunch + name + ".yaml");
  replace_all(text, "mode: fixed", "mode: " + perception_mode);
  replace_all(text, "seed: 1", "seed: " + std::to_string(seed));
  replace_all(text, "world: worlds/", "world: " + kLaunch + "worlds/");
  replace_all(text, "../out/" + name, (dir / (name + tag)).string());
  replace_all(text, "progress: true", "progress: false");
  if (!time_limit.empty()) replace_all(text, "time_limit: 120", "time_limit: " + time_limit);
  const fs::path file = dir / (name + tag + ".yaml");
  std::ofstream(file) << text;
  return file.string();
}

// Runs a staged launch file to its end; returns its log.
std::string run(const std::string& file, int domain, bool composed, const fs::path& log) {
  std::vector<std::string> args{kGpmppi, "launch", file, "--domain", std::to_string(domain)};
  if (composed) args.push_back("--composed");
  Process p(args, log.string());
  const int status = p.wait(std::chrono::seconds(400));
  EXPECT_TRUE(WIFEXITED(status) && WEXITSTATUS(status) == 0) << p.log();
  return p.log();
}

TEST(ClosedLoop, GpMppiRmReachesTheMu1GoalWherePlainMppiIsTrapped) {
  const fs::path dir = testing::test_dir("gpmppi_closed_loop");
  const std::string mppi =
      testing::episode_line(run(staged("maze1_mu1_mppi", dir, ""), 181, true, dir / "mppi.log"));
  std::printf("MPPI: %s\n", mppi.c_str());
  EXPECT_EQ(mppi.rfind("sim: stuck at", 0), 0u) << mppi;
  int reached = 0, collided = 0;
  for (int seed = 1; seed <= 5; ++seed) {
    const std::string tag = "_seed" + std::to_string(seed);
    const std::string rm =
        testing::episode_line(run(staged("maze1_mu1_gp_mppi_rm", dir, tag, "", seed), 181 + seed,
                                  true, dir / ("rm" + tag + ".log")));
    std::printf("GP-MPPI RM, seed %d: %s\n", seed, rm.c_str());
    reached += rm.rfind("sim: reached at", 0) == 0;
    collided += rm.rfind("sim: collided at", 0) == 0;
    // Every seed leaves the U in which MPPI stays (under 3 m travelled).
    EXPECT_GT(testing::episode_distance(rm), 10.0) << "seed " << seed << ": " << rm;
  }
  // A rate, not one trajectory (docs/measurements.md, "Closed loop": all 5 reach today, as do 20 of
  // seeds 1-20 in bench table1): at least 4 of 5, and none may collide.
  EXPECT_GE(reached, 4) << "of 5 seeds";
  EXPECT_EQ(collided, 0);
  fs::remove_all(dir);
}

// 6 s of a launch file (MU1 unless named) composed on one domain and split on the other, in the
// perception mode given: the exported trajectories must be the same bytes. Returns the composed
// run's wall time [s].
double expect_composed_equals_split(const std::string& perception_mode, int domain_composed,
                                    int domain_split,
                                    const std::string& name = "maze1_mu1_gp_mppi_rm") {
  const fs::path dir = testing::test_dir("gpmppi_closed_loop");
  const auto t0 = std::chrono::steady_clock::now();
  run(staged(name, dir, "_composed", "6", 1, perception_mode), domain_composed, true,
      dir / "composed.log");
  const double wall = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  run(staged(name, dir, "_split", "6", 1, perception_mode), domain_split, false, dir / "split.log");
  const std::string composed =
      testing::exported_trajectory(kGpmppi, dir / (name + "_composed.mcap"));
  const std::string split = testing::exported_trajectory(kGpmppi, dir / (name + "_split.mcap"));
  EXPECT_GT(std::count(composed.begin(), composed.end(), '\n'), 150);  // 6 s at 30 Hz
  EXPECT_TRUE(composed == split) << "the trajectories differ";
  fs::remove_all(dir);
  return wall;
}

TEST(ClosedLoop, LockstepIsBitIdenticalComposedAndSplit) {
  const double wall = expect_composed_equals_split("fixed", 187, 188);
  std::printf("6 s of sim time composed in %.1f s of wall time (with start-up)\n", wall);
}

// Full mode's optimiser runs on its own thread and hands over at fixed scan counts, so its pace
// (another process's load, here) changes no bit.
TEST(ClosedLoop, FullModeLockstepIsBitIdenticalComposedAndSplit) {
  expect_composed_equals_split("full", 198, 199);
}

// Movers move by the sim's clock alone, and the costmap tracks them from the scans it gets: with
// them too, lockstep changes no bit between composed and split.
TEST(ClosedLoop, LockstepWithMoversIsBitIdenticalComposedAndSplit) {
  expect_composed_equals_split("fixed", 155, 156, "crossing_gp_mppi_rm");
}

// The crossing (launch_cfg/worlds/crossing.yaml): a person, a cart and a second person cross the
// way. Over five seeds GP-MPPI RM, costing its rollouts against where the tracked movers will be,
// reaches in at least four and never drives into one (with mover_cost 0, one of five reached
// when this was written: docs/measurements.md, "Moving obstacles").
TEST(ClosedLoop, ACrossingPersonAndCartAreAvoided) {
  const fs::path dir = testing::test_dir("gpmppi_crossing");
  int reached = 0, collided = 0;
  for (int seed = 1; seed <= 5; ++seed) {
    const std::string tag = "_seed" + std::to_string(seed);
    const std::string end =
        testing::episode_line(run(staged("crossing_gp_mppi_rm", dir, tag, "", seed), 166, true,
                                  dir / ("crossing" + tag + ".log")));
    std::printf("crossing, seed %d: %s\n", seed, end.c_str());
    reached += end.rfind("sim: reached at", 0) == 0;
    collided += end.rfind("sim: collided at", 0) == 0;
  }
  EXPECT_GE(reached, 4) << "of 5 seeds";
  EXPECT_EQ(collided, 0);
  fs::remove_all(dir);
}

}  // namespace
}  // namespace gpmppi
