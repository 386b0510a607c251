#pragma once
// The launch file of the fault tests (FaultTable, CdrCorpus): the realtime split stack driving the
// forest from one corner to the other, far enough that no fault sequence reaches the goal.

#include <filesystem>
#include <fstream>
#include <string>

namespace gpmppi::testing {

/// Writes it to file: sim, nav (costmap + planner), perception, and when recording is given a
/// recorder of odometry and commands to that file.
inline void write_forest_stack(const std::filesystem::path& file,
                               const std::string& recording = "") {
  std::ofstream out(file);
  out << "mode: realtime\nprocesses:\n"
      << "  - name: sim\n    components:\n"
      << "      - type: sim\n        params:\n"
      << "          world: " << GPMPPI_SOURCE_DIR << "/launch_cfg/worlds/forest1.yaml\n"
      << "          start: [-17.5, -23, 45deg]\n          goal: [21.5, 17, 45deg]\n"
      << "          time_limit: 600\n          stuck_time: 600\n"
      << "  - name: nav\n    components:\n"
      << "      - {type: costmap, params: {resolution: 0.05, size_cells: 200}}\n"
      << "      - {type: planner, params: {controller: gp_mppi_rm}}\n"
      << "  - name: perception\n    components:\n"
      << "      - {type: perception, params: {inducing_points: 400, mode: fixed}}\n";
  if (!recording.empty()) {
    out << "  - name: recorder\n    components:\n"
        << "      - type: recorder\n        params: {output: " << recording
        << ", topics: /gpmppi/odom /cmd_vel}\n";
  }
}

}  // namespace gpmppi::testing
