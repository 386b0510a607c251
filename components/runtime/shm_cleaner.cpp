#include "shm_cleaner.hpp"

#include <algorithm>
#include <filesystem>
#include <fstream>
#include <set>
#include <system_error>

namespace gpmppi::runtime {

namespace fs = std::filesystem;

bool is_fastdds_shm_name(const std::string& name) {
  return name.rfind("fast_datasharing_", 0) == 0 || name.rfind("fastrtps_", 0) == 0 ||
         name.rfind("sem.fastrtps_", 0) == 0;
}

std::vector<std::string> held_files(const std::string& dir) {
  const std::string prefix = fs::absolute(dir).string() + "/";
  std::set<std::string> held;
  std::error_code ec;
  for (const auto& proc : fs::directory_iterator("/proc", ec)) {
    const std::string pid = proc.path().filename();
    if (pid.find_first_not_of("0123456789") != std::string::npos) continue;
    std::ifstream maps(proc.path() / "maps");
    std::string line;
    while (std::getline(maps, line)) {
      const auto at = line.find(prefix);
      if (at == std::string::npos) continue;
      std::string path = line.substr(at);
      if (const auto del = path.find(" (deleted)"); del != std::string::npos) path.resize(del);
      held.insert(path);
    }
    std::error_code fd_ec;
    for (const auto& fd : fs::directory_iterator(proc.path() / "fd", fd_ec)) {
      std::error_code link_ec;
      const fs::path target = fs::read_symlink(fd.path(), link_ec);
      if (!link_ec && target.string().rfind(prefix, 0) == 0) held.insert(target.string());
    }
  }
  return {held.begin(), held.end()};
}

std::vector<std::string> clean_stale_shm(const std::string& dir, std::chrono::seconds min_age,
                                         std::uintmax_t* bytes) {
  std::vector<std::string> removed;
  const auto held_list = held_files(dir);
  const std::set<std::string> held(held_list.begin(), held_list.end());
  const auto now = fs::file_time_type::clock::now();
  std::error_code ec;
  for (const auto& entry : fs::directory_iterator(dir, ec)) {
    const std::string name = entry.path().filename();
    if (!is_fastdds_shm_name(name)) continue;
    if (held.count(fs::absolute(entry.path()).string())) continue;
    std::error_code time_ec;
    const auto written = fs::last_write_time(entry.path(), time_ec);
    if (time_ec || now - written < min_age) continue;
    std::error_code size_ec, rm_ec;
    const std::uintmax_t size = fs::file_size(entry.path(), size_ec);
    if (fs::remove(entry.path(), rm_ec)) {
      removed.push_back(name);
      if (bytes != nullptr && !size_ec) *bytes += size;
    }
  }
  std::sort(removed.begin(), removed.end());
  return removed;
}

}  // namespace gpmppi::runtime
