#pragma once
// `gpmppi bench costmap`: per-stage time of one VLP-16 scan into the costmap, stock OctoMap
// insertion side by side, how fast a crossing person enters and leaves the costmap (and whether
// the tracker holds it), and memory after a long drive through Forest #1.

namespace gpmppi::tools {

int bench_costmap(int scans, double drive_minutes);

}  // namespace gpmppi::tools
