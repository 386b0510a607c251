#pragma once
// `gpmppi bench mcap`: the recorder's cost (10 Hz VLP-16 clouds, 30 Hz odometry and commands,
// serialized and written as the recorder does) per compression, read speed, and the time to open
// a 1 GB file from its index.

namespace gpmppi::tools {

int bench_mcap(double seconds, double big_file_gb);

}  // namespace gpmppi::tools
