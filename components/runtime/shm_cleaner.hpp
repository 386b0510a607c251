#pragma once
// Removes Fast DDS shared-memory files that no live process holds. `fastdds shm clean` alone leaves
// the data-sharing segments (fast_datasharing_*) behind.

#include <chrono>
#include <string>
#include <vector>

namespace gpmppi::runtime {

/// True for the names Fast DDS gives its files in /dev/shm.
bool is_fastdds_shm_name(const std::string& name);

/// Every file under dir (full paths) that some process maps or holds open, read from /proc.
std::vector<std::string> held_files(const std::string& dir = "/dev/shm");

/// Removes the Fast DDS files in dir that no process holds and that are older than min_age (a file
/// being created has not been mapped yet). Returns the names removed; adds their size to *bytes.
std::vector<std::string> clean_stale_shm(const std::string& dir = "/dev/shm",
                                         std::chrono::seconds min_age = std::chrono::seconds(1),
                                         std::uintmax_t* bytes = nullptr);

}  // namespace gpmppi::runtime
