#include "runtime/launch/shm_cleaner.hpp"

#include <unistd.h>

#include <algorithm>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <set>
#include <sstream>
#include <system_error>

namespace gpmppi::runtime {

namespace fs = std::filesystem;

bool is_fastdds_shm_name(const std::string& name) {
  return name.rfind("fast_datasharing_", 0) == 0 || name.rfind("fastrtps_", 0) == 0 ||
         name.rfind("sem.fastrtps_", 0) == 0;
}

namespace {

// Adds to held what the process at proc (/proc/<pid>) maps or holds open under prefix.
void add_held(const fs::path& proc, const std::string& prefix, std::set<std::string>& held) {
  std::ifstream maps(proc / "maps");
  std::string line;
  while (std::getline(maps, line)) {
    const auto at = line.find(prefix);
    if (at == std::string::npos) continue;
    std::string path = line.substr(at);
    if (const auto del = path.find(" (deleted)"); del != std::string::npos) path.resize(del);
    held.insert(path);
  }
  std::error_code fd_ec;
  for (const auto& fd : fs::directory_iterator(proc / "fd", fd_ec)) {
    std::error_code link_ec;
    const fs::path target = fs::read_symlink(fd.path(), link_ec);
    if (!link_ec && target.string().rfind(prefix, 0) == 0) held.insert(target.string());
  }
}

std::string prefix_of(const std::string& dir) { return fs::absolute(dir).string() + "/"; }

// The start time of a process in clock ticks since boot (field 22 of /proc/<pid>/stat), 0 when it
// is gone: with the pid, it names one process (pids are reused).
std::uint64_t start_time(int pid) {
  std::ifstream in("/proc/" + std::to_string(pid) + "/stat");
  std::string stat((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  const auto close = stat.rfind(')');  // the command name may hold spaces
  if (close == std::string::npos) return 0;
  std::istringstream rest(stat.substr(close + 2));
  std::string field;
  for (int i = 3; i <= 22 && rest >> field; ++i) {
    if (i == 22) return std::stoull(field);
  }
  return 0;
}

// This process's PID namespace (the inode of /proc/self/ns/pid): a pid means something only in its
// own namespace, and a launcher in another container may share /dev/shm.
std::string pid_namespace() {
  std::error_code ec;
  const std::string link = fs::read_symlink("/proc/self/ns/pid", ec).string();  // pid:[4026531836]
  const auto open = link.find('['), close = link.find(']');
  return open == std::string::npos || close == std::string::npos
             ? "0"
             : link.substr(open + 1, close - open - 1);
}

// The Fast DDS files of names under shm_dir that no process holds are removed; the names of those
// that remain are returned.
std::set<std::string> remove_unheld(const std::string& shm_dir, const std::set<std::string>& names,
                                    std::uintmax_t* bytes, std::vector<std::string>& removed) {
  const auto gone = clean_stale_shm(shm_dir, std::chrono::seconds(0), bytes,
                                    [&](const std::string& n) { return names.count(n) > 0; });
  removed.insert(removed.end(), gone.begin(), gone.end());
  std::set<std::string> left;
  for (const auto& n : names) {
    std::error_code ec;
    if (fs::exists(fs::path(shm_dir) / n, ec)) left.insert(n);
  }
  return left;
}

void write_names(const std::string& path, const std::set<std::string>& names) {
  std::error_code ec;
  if (names.empty()) {
    fs::remove(path, ec);
    return;
  }
  const std::string tmp = path + ".tmp";
  {
    std::ofstream out(tmp);
    for (const auto& n : names) out << n << '\n';
  }
  fs::rename(tmp, path, ec);
}

const char* const kLedgerPrefix = "gpmppi_shm_";

}  // namespace

std::set<std::string> fastdds_shm_names(const std::string& dir) {
  std::set<std::string> out;
  std::error_code ec;
  for (const auto& e : fs::directory_iterator(dir, ec)) {
    const std::string name = e.path().filename();
    if (is_fastdds_shm_name(name)) out.insert(name);
  }
  return out;
}

std::string shm_family(std::string name) {
  for (const std::string suffix : {"_el", "_mutex"}) {
    if (name.size() > suffix.size() &&
        name.compare(name.size() - suffix.size(), std::string::npos, suffix) == 0) {
      name.resize(name.size() - suffix.size());
    }
  }
  if (name.rfind("sem.", 0) == 0) name.erase(0, 4);
  return name;
}

std::vector<std::string> held_files(const std::string& dir) {
  const std::string prefix = prefix_of(dir);
  std::set<std::string> held;
  std::error_code ec;
  for (const auto& proc : fs::directory_iterator("/proc", ec)) {
    const std::string pid = proc.path().filename();
    if (pid.find_first_not_of("0123456789") != std::string::npos) continue;
    add_held(proc.path(), prefix, held);
  }
  return {held.begin(), held.end()};
}

std::vector<std::string> files_held_by(int pid, const std::string& dir) {
  std::set<std::string> held;
  add_held(fs::path("/proc") / std::to_string(pid), prefix_of(dir), held);
  return {held.begin(), held.end()};
}

std::vector<std::string> clean_stale_shm(const std::string& dir, std::chrono::seconds min_age,
                                         std::uintmax_t* bytes,
                                         const std::function<bool(const std::string&)>& keep) {
  std::vector<std::string> removed;
  const auto held_list = held_files(dir);
  const std::set<std::string> held(held_list.begin(), held_list.end());
  const std::string prefix = prefix_of(dir);
  const auto now = fs::file_time_type::clock::now();
  std::error_code ec;
  for (const auto& entry : fs::directory_iterator(dir, ec)) {
    const std::string name = entry.path().filename();
    if (!is_fastdds_shm_name(name) || (keep && !keep(name))) continue;
    // A lock file or a port's mutex is in use while the file it belongs to is held.
    const std::string path = fs::absolute(entry.path()).string();
    if (held.count(path) || held.count(prefix + shm_family(name))) continue;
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

ShmLedger::ShmLedger(std::string ledger_dir, std::string shm_dir)
    : ledger_dir_(std::move(ledger_dir)),
      shm_dir_(std::move(shm_dir)),
      path_(ledger_dir_ + "/" + kLedgerPrefix + pid_namespace() + "_" + std::to_string(getpid()) +
            "_" + std::to_string(start_time(getpid()))) {}

ShmLedger::~ShmLedger() {
  std::error_code ec;
  if (names_.empty()) fs::remove(path_, ec);
}

void ShmLedger::record(const std::vector<int>& pids) {
  const std::size_t before = names_.size();
  for (const int pid : pids) {
    for (const auto& path : files_held_by(pid, shm_dir_)) {
      const std::string file = fs::path(path).filename();
      if (!is_fastdds_shm_name(file)) continue;
      // A segment comes with a lock file (_el) and a port with a named mutex (sem.*_mutex) that
      // is mapped only while it is taken: they are ours with it.
      const std::string name = shm_family(file);
      names_.insert(name);
      names_.insert(name + "_el");
      names_.insert("sem." + name + "_mutex");
    }
  }
  if (names_.size() != before) save();
}

void ShmLedger::save() const { write_names(path_, names_); }

std::vector<std::string> ShmLedger::clean(std::uintmax_t* bytes) {
  std::vector<std::string> removed;
  names_ = remove_unheld(shm_dir_, names_, bytes, removed);
  save();
  return removed;
}

std::vector<std::string> ShmLedger::clean_orphans(const std::string& ledger_dir,
                                                  const std::string& shm_dir,
                                                  std::uintmax_t* bytes) {
  std::vector<std::string> removed;
  const std::string ours = kLedgerPrefix + pid_namespace() + "_";
  std::error_code ec;
  for (const auto& entry : fs::directory_iterator(ledger_dir, ec)) {
    const std::string name = entry.path().filename();
    int pid = 0;
    unsigned long long started = 0;
    if (name.rfind(ours, 0) != 0 || name.find(".tmp") != std::string::npos ||
        std::sscanf(name.c_str() + ours.size(), "%d_%llu", &pid, &started) != 2) {
      continue;  // not a ledger, or one of another PID namespace (its pids mean nothing here)
    }
    if (start_time(pid) == started) continue;  // its launcher still runs
    std::set<std::string> names;
    std::ifstream in(entry.path());
    for (std::string line; std::getline(in, line);) names.insert(line);
    write_names(entry.path().string(), remove_unheld(shm_dir, names, bytes, removed));
  }
  std::sort(removed.begin(), removed.end());
  return removed;
}

}  // namespace gpmppi::runtime
