#pragma once
// `gpmppi bench realtime`: GP-MPPI RM on Maze #1 MU1 in realtime, composed or split (child
// processes), watched from this process: control cycles at 30 Hz and scans at 10 Hz missed, and the
// latency of each stage by the writers' own timestamps to a scan's first output: scan -> costmap,
// scan -> subgoal, scan -> the first command planned with both.

#include <string>

namespace gpmppi::tools {

int bench_realtime(double seconds, bool split, const std::string& launch_dir);

}  // namespace gpmppi::tools
