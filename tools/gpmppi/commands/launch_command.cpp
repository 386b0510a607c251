#include "commands/launch_command.hpp"

#include <signal.h>
#include <sys/prctl.h>
#include <sys/wait.h>
#include <unistd.h>

#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <filesystem>
#include <iostream>
#include <map>
#include <optional>
#include <vector>

#include "command.hpp"
#include "exec_child.hpp"
#include "runtime/component/registry.hpp"
#include "runtime/dds/ros2_discovery.hpp"
#include "runtime/dds/runtime.hpp"
#include "runtime/launch/container.hpp"
#include "runtime/launch/keystore.hpp"
#include "runtime/launch/launch_file.hpp"
#include "runtime/launch/shm_cleaner.hpp"
#include "signals.hpp"

namespace gpmppi::tools {

namespace rt = gpmppi::runtime;
using Clock = std::chrono::steady_clock;

namespace {

// How long a launch listens for a stack already on its domain: discovery on one host answers in
// a few milliseconds.
constexpr auto kStackProbeWait = std::chrono::milliseconds(500);

// Who launched this process, for the participants' user_data: "host pid N" of the launcher.
std::string stack_id() {
  char host[256] = {};
  ::gethostname(host, sizeof host - 1);
  const char* launcher = std::getenv("GPMPPI_LAUNCHER_PID");
  return std::string(host) + " pid " + (launcher ? launcher : std::to_string(::getpid()));
}

constexpr const char* kSecuredStack = "secured";

constexpr auto kStopGrace = std::chrono::seconds(5);  // SIGTERM → SIGKILL

void log(const std::string& line) { std::cerr << "[launch] " << line << std::endl; }

std::string describe_status(int status) {
  if (WIFEXITED(status)) return "exit status " + std::to_string(WEXITSTATUS(status));
  if (WIFSIGNALED(status)) return std::string("signal ") + strsignal(WTERMSIG(status));
  return "status " + std::to_string(status);
}

// Says what a clean-up of /dev/shm removed: a killed launch leaves megabytes there.
void say_removed(const std::vector<std::string>& removed, std::uintmax_t bytes,
                 const std::string& whose) {
  if (removed.empty()) return;
  char mb[32];
  std::snprintf(mb, sizeof mb, "%.1f", static_cast<double>(bytes) / 1e6);
  log("removed " + std::to_string(removed.size()) + " stale shared-memory files (" + mb + " MB) " +
      whose);
}

// Removes the Fast DDS files this launch's processes held that none holds any more (ShmLedger:
// never another stack's, which may live in a container whose processes /proc does not show).
void clean_shm(rt::ShmLedger& ledger, const std::string& whose) {
  std::uintmax_t bytes = 0;
  const auto removed = ledger.clean(&bytes);
  say_removed(removed, bytes, whose);
}

// The identity of a process running entries: its entry's enclave, or the composed one.
rt::Security security_of(const rt::LaunchFile& file,
                         const std::vector<const rt::ProcessEntry*>& entries) {
  if (file.keystore.empty()) return {};
  return {file.keystore,
          entries.size() == 1 ? rt::enclave_of_process(entries[0]->name) : rt::kComposedEnclave};
}

// Refuses, before anything starts, a keystore that lacks an enclave this launch needs.
bool keystore_has_enclaves(const rt::LaunchFile& file, const std::vector<rt::Security>& needed) {
  for (const rt::Security& s : needed) {
    if (const std::string missing = rt::missing_enclave_file(s); !missing.empty()) {
      std::cerr << file.path << ": security." << missing << "\n";
      return false;
    }
    if (const std::string problem = rt::certificate_problem(s); !problem.empty()) {
      std::cerr << file.path << ": security: enclave " << s.enclave << ": " << problem << "\n";
      return false;
    }
  }
  return true;
}

int run_in_process(const rt::LaunchFile& file, const std::vector<const rt::ProcessEntry*>& entries,
                   int domain, bool data_sharing, const LaunchOptions& options) {
  int status = 0;
  // The launcher of a composed run cleans up after itself; a split run's child leaves it to its
  // launcher.
  std::optional<rt::ShmLedger> ledger;
  if (!options.process) ledger.emplace();
  {
    rt::RuntimeOptions ro;
    ro.domain_id = domain;
    ro.transport = rt::parse_transport(options.transport);
    ro.data_sharing = data_sharing;
    ro.name = "gpmppi/" + (entries.size() == 1 ? entries[0]->name : std::string("composed"));
    ro.security = security_of(file, entries);
    // Participant data is announced in the clear even with DDS-Security: a secured stack says
    // only that it is one.
    ro.stack = ro.security.enabled() ? kSecuredStack : stack_id();
    rt::Runtime runtime(ro);
    const std::string base_dir = std::filesystem::path(file.path).parent_path().string();
    std::vector<std::unique_ptr<rt::Container>> containers;
    for (const rt::ProcessEntry* e : entries) {
      containers.push_back(std::make_unique<rt::Container>(
          runtime, file.mode, e->name, base_dir, e->components, rt::component_registry()));
    }
    for (auto& c : containers) c->start();
    const auto end = deadline_after(options.duration);
    for (;;) {
      if (ledger) ledger->record({getpid()});
      const int sig = wait_signal(std::min(end, Clock::now() + std::chrono::seconds(1)));
      if (sig == SIGUSR1) {
        for (auto& c : containers) c->save();
      }
      if (sig == SIGINT || sig == SIGTERM || Clock::now() >= end) break;
    }
    if (ledger) ledger->record({getpid()});
    for (auto it = containers.rbegin(); it != containers.rend(); ++it) (*it)->stop();
  }
  if (ledger) clean_shm(*ledger, "at the end");
  return status;
}

struct Child {
  const rt::ProcessEntry* entry = nullptr;
  pid_t pid = -1;
  int restarts = 0;
  int last_status = 0;
  bool running = false;
  bool told_to_stop = false;
  /// When an exited child is started again (max: not waiting for a restart).
  Clock::time_point restart_at = Clock::time_point::max();
};

// The wait before the n-th restart (n >= 1): 0.25 s, doubling up to 8 s. A child that fails at
// once (a full disk) was restarted in a tight loop.
Clock::duration restart_delay(int n) {
  return std::chrono::milliseconds(250) * (1 << std::min(n - 1, 5));
}

pid_t spawn(const LaunchOptions& options, const rt::ProcessEntry& entry, int domain) {
  std::vector<std::string> args = {
      "gpmppi",         "launch",   options.file,           "--process",
      entry.name,       "--domain", std::to_string(domain), "--transport",
      options.transport};
  if (options.mode) {
    args.push_back("--mode");
    args.push_back(*options.mode);
  }
  const pid_t pid = fork();
  if (pid != 0) return pid;
  // Child: receive signals normally again, and die with the launcher.
  unblock_shutdown_signals();
  prctl(PR_SET_PDEATHSIG, SIGTERM);
  exec_child("/proc/self/exe", std::move(args));
}

// The children of a split launch, started, restarted and stopped by their entries' policies.
class Supervisor {
 public:
  Supervisor(const rt::LaunchFile& file, int domain, const LaunchOptions& options)
      : domain_(domain), options_(options) {
    for (const auto& entry : file.processes) children_.push_back({&entry});
    for (auto& c : children_) {
      start(c);
      log("started " + c.entry->name + " (pid " + std::to_string(c.pid) + ")");
    }
  }

  int run() {
    const auto end = deadline_after(options_.duration);
    while (live() > 0) {
      std::vector<int> pids;
      for (const auto& c : children_) {
        if (c.running) pids.push_back(c.pid);
      }
      ledger_.record(pids);
      auto wake = std::min({end, kill_at_, Clock::now() + std::chrono::seconds(1)});
      for (const auto& c : children_) wake = std::min(wake, c.restart_at);
      const int sig = wait_signal(wake);
      if (sig == SIGUSR1) {
        for (auto& c : children_) {
          if (c.running) kill(c.pid, SIGUSR1);
        }
      }
      if (!stopping_ && (sig == SIGINT || sig == SIGTERM || Clock::now() >= end)) {
        stopping_ = true;
        log("stopping");
        stop_next();
      }
      restart_due();
      kill_overdue();
      reap();
    }
    clean_shm(ledger_, "at the end");
    return config_error_ ? 2 : failed_ ? 1 : 0;
  }

 private:
  void start(Child& c) {
    c.pid = spawn(options_, *c.entry, domain_);
    c.running = c.pid > 0;
  }

  int live() const {
    int n = 0;
    for (const auto& c : children_) n += c.running || c.restart_at != Clock::time_point::max();
    return n;
  }

  // Children stop one at a time, the last of the file first: a reader must not hold a zero-copy
  // loan when the writer's process goes, for its segment is unmapped then (the costmap crashed
  // reading a stamp of the sim's that had just stopped). Files list producers first.
  void stop_next() {
    for (auto it = children_.rbegin(); it != children_.rend(); ++it) {
      if (!it->running) continue;
      if (!it->told_to_stop) {
        kill(it->pid, SIGTERM);
        it->told_to_stop = true;
        kill_at_ = Clock::now() + kStopGrace;
      }
      return;
    }
  }

  void restart_due() {
    for (auto& c : children_) {
      if (c.restart_at == Clock::time_point::max() || (!stopping_ && Clock::now() < c.restart_at)) {
        continue;
      }
      c.restart_at = Clock::time_point::max();
      if (stopping_) continue;  // a restart still waiting when the launch stops: none
      // A killed child leaves its segments behind; remove them before its successor starts.
      clean_shm(ledger_, "of " + c.entry->name);
      start(c);
    }
  }

  void kill_overdue() {
    if (!stopping_ || Clock::now() < kill_at_) return;
    for (auto& c : children_) {
      if (c.running && c.told_to_stop) {
        log(c.entry->name + " did not stop in time: SIGKILL");
        kill(c.pid, SIGKILL);
      }
    }
    kill_at_ = Clock::time_point::max();
  }

  void reap() {
    int status = 0;
    pid_t pid;
    while ((pid = waitpid(-1, &status, WNOHANG)) > 0) {
      for (auto& c : children_) {
        if (c.pid != pid || !c.running) continue;
        exited(c, status);
        break;
      }
    }
  }

  void exited(Child& c, int status) {
    c.running = false;
    c.last_status = status;
    const bool ok = WIFEXITED(status) && WEXITSTATUS(status) == 0;
    if (!stopping_ && WIFEXITED(status) && WEXITSTATUS(status) == 2) {
      // Bad configuration: a restart would fail the same way.
      log(c.entry->name + " refused its configuration; stopping");
      config_error_ = true;
      stopping_ = true;
      stop_next();
      return;
    }
    if (stopping_) {
      if (!ok) failed_ = true;
      log(c.entry->name + " stopped (" + describe_status(status) + ")");
      stop_next();
      return;
    }
    const bool restart = c.entry->restart == rt::Restart::kAlways ||
                         (c.entry->restart == rt::Restart::kOnFailure && !ok);
    if (restart && c.restarts < c.entry->max_restarts) {
      ++c.restarts;
      const auto delay = restart_delay(c.restarts);
      char in[32];
      std::snprintf(in, sizeof in, " in %.2f s", std::chrono::duration<double>(delay).count());
      log(c.entry->name + " exited (" + describe_status(status) + "); restart " +
          std::to_string(c.restarts) + "/" + std::to_string(c.entry->max_restarts) + in);
      c.restart_at = Clock::now() + delay;
    } else {
      if (!ok) failed_ = true;
      log(c.entry->name + " exited (" + describe_status(status) + ")" +
          (restart ? "; no restarts left" : ""));
    }
  }

  const int domain_;
  const LaunchOptions& options_;
  std::vector<Child> children_;
  bool stopping_ = false, failed_ = false, config_error_ = false;
  Clock::time_point kill_at_ = Clock::time_point::max();
  rt::ShmLedger ledger_;
};

int supervise(const rt::LaunchFile& file, int domain, const LaunchOptions& options) {
  return Supervisor(file, domain, options).run();
}

// The launch's domain: --domain, else GPMPPI_DOMAIN_ID, else ROS_DOMAIN_ID (a ROS 2 user's shell
// sets it), else the file's; -1 when a variable set is not a domain (said on stderr).
int launch_domain(const rt::LaunchFile& file, const LaunchOptions& options) {
  int domain = file.domain_id;
  for (const char* name : {"GPMPPI_DOMAIN_ID", "ROS_DOMAIN_ID"}) {
    const char* env = std::getenv(name);
    if (env == nullptr || *env == '\0') continue;
    char* rest = nullptr;
    const long v = std::strtol(env, &rest, 10);
    if (*rest != '\0' || v < 0 || v > 232) {
      std::cerr << name << " (" << env << ") must be an integer in 0..232\n";
      return -1;
    }
    domain = static_cast<int>(v);
    break;
  }
  return options.domain ? *options.domain : domain;
}

// ROS 2's discovery variables, when the transport follows them: false when they are unusable
// (said on stderr). The launcher says what they choose, once; its children read the same.
bool ros2_discovery_usable(rt::Transport transport, const LaunchOptions& options) {
  if (transport != rt::Transport::kRos2) return true;
  const rt::Ros2Discovery discovery = rt::read_ros2_discovery();
  try {
    (void)rt::peer_addresses(discovery);
  } catch (const std::invalid_argument& e) {
    std::cerr << e.what() << "\n";
    return false;
  }
  if (!options.process) {
    for (const auto& w : discovery.warnings) log("warning: " + w);
    log("discovery: " + rt::describe(discovery) + " (ROS 2's variables; --transport chooses)");
  }
  return true;
}

// The whole file, composed or split, once no other stack runs on the domain and what earlier
// launches left in /dev/shm is gone.
int launch_stack(const rt::LaunchFile& file, int domain, rt::Transport transport,
                 const LaunchOptions& options) {
  // One stack per domain: two sims fed both planners and two recorders wrote one file.
  const auto before_probe = rt::fastdds_shm_names();
  rt::RuntimeOptions probe;
  probe.domain_id = domain;
  probe.transport = transport;
  probe.name = "gpmppi/launch_probe";
  std::vector<const rt::ProcessEntry*> all;
  for (const auto& p : file.processes) all.push_back(&p);
  const bool composed = options.composed || file.processes.size() == 1;
  if (!file.keystore.empty()) {
    probe.security = {file.keystore, rt::kLauncherEnclave};
    std::vector<rt::Security> needed = {probe.security};
    if (composed) {
      needed.push_back(security_of(file, all));
    } else {
      for (const auto* p : all) needed.push_back(security_of(file, {p}));
    }
    if (!keystore_has_enclaves(file, needed)) return 2;
  }
  if (const std::string other = rt::find_running_stack(probe, kStackProbeWait); !other.empty()) {
    std::cerr << options.file << ": a gpmppi stack already runs on domain " << domain
              << (other == kSecuredStack ? " (a secured one, which does not announce its host)"
                                         : " (launched on " + other + ")")
              << "; stop it or choose another --domain\n";
    return 2;
  }
  {
    std::uintmax_t bytes = 0;
    const auto removed = rt::ShmLedger::clean_orphans("/dev/shm", "/dev/shm", &bytes);
    say_removed(removed, bytes, "of an earlier launch that was killed");
  }
  // The probe's participant is gone; Fast DDS leaves its ports' mutexes behind.
  rt::clean_stale_shm("/dev/shm", std::chrono::seconds(0), nullptr,
                      [&](const std::string& n) { return before_probe.count(n) == 0; });
  // Children (and components that end the launch, such as a sim with exit_on_end) find us here.
  setenv("GPMPPI_LAUNCHER_PID", std::to_string(getpid()).c_str(), 1);
  if (composed) {
    log("composed: " + std::to_string(all.size()) + " process entries in one process, domain " +
        std::to_string(domain));
    return run_in_process(file, all, domain, false, options);
  }
  log("split: " + std::to_string(file.processes.size()) + " processes, domain " +
      std::to_string(domain));
  return supervise(file, domain, options);
}

}  // namespace

int launch(const LaunchOptions& options) {
  rt::LaunchFile file;
  try {
    file = rt::load_launch_file(options.file, rt::component_registry());
    if (options.mode) file.mode = rt::parse_mode(*options.mode);
  } catch (const rt::LaunchError& e) {
    for (const auto& line : e.lines()) std::cerr << line << "\n";
    return 2;
  }
  const int domain = launch_domain(file, options);
  if (domain < 0) return 2;
  rt::Transport transport;
  try {
    transport = rt::parse_transport(options.transport);
  } catch (const std::invalid_argument& e) {
    std::cerr << "--" << e.what() << "\n";
    return 2;
  }
  if (!ros2_discovery_usable(transport, options)) return 2;
  try {
    if (options.process) {
      for (const auto& p : file.processes) {
        if (p.name == *options.process) return run_in_process(file, {&p}, domain, true, options);
      }
      std::cerr << options.file << ": --process (" << *options.process
                << ") must name a process of the file\n";
      return 2;
    }
    return launch_stack(file, domain, transport, options);
  } catch (const rt::ConfigError& e) {
    std::cerr << options.file << ": " << e.what() << "\n";
    return 2;
  }
}

namespace {

const bool kLaunch = register_command("", "launch", [](CLI::App& app) {
  struct Options {
    LaunchOptions launch;
    int domain = -1;
    std::string process, mode;
  };
  auto o = std::make_shared<Options>();
  auto* cmd = app.add_subcommand("launch", "run a launch file, composed or split");
  cmd->add_option("file", o->launch.file, "launch file (YAML, docs/design.md, Launch files)")
      ->required();
  cmd->add_flag("--composed", o->launch.composed, "run every process entry in this process");
  cmd->add_option("--domain,-d", o->domain,
                  "DDS domain id, overrides the file and GPMPPI_DOMAIN_ID")
      ->check(CLI::Range(0, 232));
  add_transport_option(cmd, o->launch.transport);
  cmd->add_option("--duration", o->launch.duration, "stop after this many seconds (0: on SIGINT)");
  cmd->add_option("--mode", o->mode, "realtime or lockstep, overrides the file")
      ->check(CLI::IsMember({"realtime", "lockstep"}));
  cmd->add_option("--process", o->process, "run only this process entry")
      ->group("");  // internal: how the launcher starts its children
  return Command{cmd, [o] {
                   if (o->domain >= 0) o->launch.domain = o->domain;
                   if (!o->process.empty()) o->launch.process = o->process;
                   if (!o->mode.empty()) o->launch.mode = o->mode;
                   return launch(o->launch);
                 }};
});

const bool kComponents = register_command("", "components", [](CLI::App& app) {
  auto* cmd = app.add_subcommand("components", "list component types and their params");
  return Command{cmd, [] {
                   const auto& registry = rt::component_registry();
                   for (const auto& type : registry.types()) {
                     const auto* f = registry.find(type);
                     std::cout << type << ": " << f->summary << "\n" << f->defaults();
                     if (!f->topics.empty()) std::cout << "  topics (remap: {key: /name}):\n";
                     for (const auto& [key, name] : f->topics) {
                       std::cout << "    " << key << ": " << name << "\n";
                     }
                   }
                   return 0;
                 }};
});

}  // namespace

}  // namespace gpmppi::tools
