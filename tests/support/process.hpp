#pragma once
// Starting and watching gpmppi processes from system tests.

#include <fcntl.h>
#include <gtest/gtest.h>
#include <signal.h>
#include <spawn.h>
#include <sys/wait.h>
#include <unistd.h>

#include <chrono>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>
#include <thread>
#include <vector>

#include "runtime/launch/shm_cleaner.hpp"
#include "test_dir.hpp"

extern char** environ;

namespace gpmppi::testing {

// gpmppi's commands discover as ROS 2 nodes do, on the subnet unless told otherwise: every
// process a test starts keeps to this host, whatever the shell that runs the tests says. A test
// that wants more says so on its command line, inside network namespaces it makes.
inline const bool kDiscoveryOnThisHost = [] {
  setenv("ROS_AUTOMATIC_DISCOVERY_RANGE", "LOCALHOST", 1);
  unsetenv("ROS_STATIC_PEERS");
  unsetenv("ROS_LOCALHOST_ONLY");
  return true;
}();

/// A file's whole text ("" when it cannot be read).
inline std::string read_file(const std::filesystem::path& path) {
  std::ifstream in(path);
  std::stringstream s;
  s << in.rdbuf();
  return s.str();
}

/// The simulator's report of how its episode ended, the last line of a log that has one:
/// "sim: reached at t = 22.27 s, 27.25 m travelled, 668 commands (0 refused)" ("" when none).
inline std::string episode_line(const std::string& log) {
  const auto at = log.rfind(" m travelled, ");
  if (at == std::string::npos) return "";
  const auto start = log.rfind("sim: ", at);
  const auto end = log.find('\n', at);
  return start == std::string::npos ? "" : log.substr(start, end - start);
}

/// The distance [m] of an episode line, NaN when it has none.
inline double episode_distance(const std::string& line) {
  const auto at = line.find(" m travelled");
  const auto comma = line.rfind(", ", at);
  return at == std::string::npos || comma == std::string::npos
             ? std::nan("")
             : std::stod(line.substr(comma + 2, at - comma - 2));
}

/// A child process with its stderr (and stdout) in a log file.
class Process {
 public:
  Process(std::vector<std::string> args, const std::string& log_path) : log_(log_path) {
    posix_spawn_file_actions_t actions;
    posix_spawn_file_actions_init(&actions);
    posix_spawn_file_actions_addopen(&actions, STDOUT_FILENO, log_path.c_str(),
                                     O_WRONLY | O_CREAT | O_TRUNC, 0644);
    posix_spawn_file_actions_adddup2(&actions, STDOUT_FILENO, STDERR_FILENO);
    std::vector<char*> argv;
    for (auto& a : args) argv.push_back(a.data());
    argv.push_back(nullptr);
    if (posix_spawn(&pid_, argv[0], &actions, nullptr, argv.data(), environ) != 0) pid_ = -1;
    posix_spawn_file_actions_destroy(&actions);
  }
  ~Process() {
    if (running()) {
      kill(pid_, SIGKILL);
      wait();
    }
  }
  pid_t pid() const { return pid_; }
  bool running() {
    if (pid_ <= 0 || status_) return false;
    if (waitpid(pid_, &raw_, WNOHANG) == pid_) status_ = true;
    return !status_;
  }
  void signal(int sig) const { kill(pid_, sig); }
  /// Waits for the exit (at most timeout, then SIGKILL); returns the raw wait status.
  int wait(std::chrono::seconds timeout = std::chrono::seconds(60)) {
    const auto end = std::chrono::steady_clock::now() + timeout;
    while (!status_) {
      if (waitpid(pid_, &raw_, WNOHANG) == pid_) {
        status_ = true;
        break;
      }
      if (std::chrono::steady_clock::now() > end) kill(pid_, SIGKILL);
      std::this_thread::sleep_for(std::chrono::milliseconds(20));
    }
    return raw_;
  }
  std::string log() const { return read_file(log_); }
  /// Direct children, from /proc.
  std::vector<pid_t> children() const {
    std::ifstream in("/proc/" + std::to_string(pid_) + "/task/" + std::to_string(pid_) +
                     "/children");
    std::vector<pid_t> out;
    pid_t p;
    while (in >> p) out.push_back(p);
    return out;
  }

 private:
  pid_t pid_ = -1;
  int raw_ = 0;
  bool status_ = false;
  std::string log_;
};

/// The trajectory of a recording as `gpmppi mcap export` writes it (t,x,y,yaw,v,omega), "" when
/// the export fails: what two runs are compared by.
inline std::string exported_trajectory(const std::string& gpmppi,
                                       const std::filesystem::path& mcap) {
  const std::filesystem::path csv = std::filesystem::path(mcap).replace_extension(".csv");
  Process p({gpmppi, "mcap", "export", mcap.string(), "-o", csv.string()}, csv.string() + ".log");
  const int status = p.wait();
  return WIFEXITED(status) && WEXITSTATUS(status) == 0 ? read_file(csv) : "";
}

inline std::string cmdline(pid_t pid) {
  std::ifstream in("/proc/" + std::to_string(pid) + "/cmdline");
  std::string s((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  for (char& c : s) {
    if (c == '\0') c = ' ';
  }
  return s;
}

/// Fast DDS files that appeared since before and that no live process holds (a port's mutex is
/// in use while its port is held: the test's own participants hold theirs).
inline std::vector<std::string> leftover_shm_files(const std::set<std::string>& before) {
  const auto held = runtime::held_files("/dev/shm");
  const std::set<std::string> held_set(held.begin(), held.end());
  std::vector<std::string> out;
  for (const auto& name : runtime::fastdds_shm_names()) {
    if (!before.count(name) && !held_set.count("/dev/shm/" + name) &&
        !held_set.count("/dev/shm/" + runtime::shm_family(name))) {
      out.push_back(name);
    }
  }
  return out;
}

template <class Pred>
bool eventually(Pred&& pred, std::chrono::seconds timeout) {
  const auto end = std::chrono::steady_clock::now() + timeout;
  while (!pred()) {
    if (std::chrono::steady_clock::now() > end) return false;
    std::this_thread::sleep_for(std::chrono::milliseconds(50));
  }
  return true;
}

}  // namespace gpmppi::testing
