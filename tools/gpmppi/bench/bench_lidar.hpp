#pragma once
// `gpmppi bench lidar`: milliseconds per full VLP-16 scan of the paper's worlds, on one core.

namespace gpmppi::tools {

int bench_lidar(int scans);

}  // namespace gpmppi::tools
