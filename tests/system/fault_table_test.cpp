// The fault table of docs/measurements.md, measured: a realtime split stack (sim, nav = costmap +
// planner, perception, recorder) drives the forest while each process in turn is killed (SIGKILL)
// and then stopped for 2 s (SIGSTOP, SIGCONT), and at the end the launcher itself is killed. For
// each fault it prints whether the robot stopped and how long until every stream flowed again, and
// checks that it did: the launcher restarts a killed child, a stopped one resumes, the robot never
// drives on commands that no longer come, and a killed launcher takes its children with it.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <filesystem>
#include <map>
#include <optional>

#include "forest_stack.hpp"
#include "process.hpp"
#include "runtime/dds/reader.hpp"

namespace gpmppi {
namespace {

namespace fs = std::filesystem;
namespace rt = gpmppi::runtime;
using Clock = std::chrono::steady_clock;
using testing::Process;
using namespace std::chrono_literals;

const std::string kGpmppi = GPMPPI_BIN;
constexpr int kDomain = 185;

double seconds(Clock::duration d) { return std::chrono::duration<double>(d).count(); }

// What the test sees of the stack: the last time each stream delivered, and the base's speed.
struct Watch {
  explicit Watch(int domain)
      : runtime([&] {
          rt::RuntimeOptions o;
          o.domain_id = domain;
          // UDP alone: a shared-memory port of a SIGKILLed process once left its mutex locked,
          // and this participant aborted on the timeout (Fast DDS throws from its own thread).
          o.transport = rt::Transport::kLoopbackUdp;
          o.data_sharing = false;
          o.name = "fault_table_test";
          return o;
        }()),
        odom(runtime, rt::topics::kOdom),
        cmd(runtime, rt::topics::kCmdVel),
        subgoal(runtime, rt::topics::kSubgoal),
        costmap(runtime, rt::topics::kCostmap) {}

  void poll() {
    const auto now = Clock::now();
    odom.take([&](const gpmppi_msgs::msg::Odometry& m, const rt::SampleMeta&) {
      const float speed = std::abs(m.linear_velocity());
      if (fault_at && !recovered) {
        min_speed = std::min(min_speed, speed);
        odom_gap = std::max(odom_gap, now - std::max(last_odom, *fault_at));
      }
      last_odom = now;
    });
    cmd.take([&](const geometry_msgs::msg::Twist& t, const rt::SampleMeta&) {
      if (t.linear().x() != 0 || t.angular().z() != 0) last_drive = now;
    });
    subgoal.take([&](const auto&, const rt::SampleMeta&) { last_subgoal = now; });
    costmap.take([&](const auto&, const rt::SampleMeta&) { last_costmap = now; });
  }
  // How long ago each stream last delivered, for failure messages.
  std::string ages() const {
    const auto age = [](Clock::time_point t) { return std::to_string(seconds(Clock::now() - t)); };
    return "odom " + age(last_odom) + " s, driving command " + age(last_drive) + " s, subgoal " +
           age(last_subgoal) + " s, costmap " + age(last_costmap) + " s ago";
  }
  // Every stream has delivered within the last 0.5 s, since `since`, and the planner drives.
  bool flowing(Clock::time_point since) const {
    const auto fresh = [&](Clock::time_point t) { return t > since && Clock::now() - t < 500ms; };
    return fresh(last_odom) && fresh(last_drive) && fresh(last_subgoal) && fresh(last_costmap);
  }

  rt::Runtime runtime;
  rt::Reader<gpmppi_msgs::msg::Odometry> odom;
  rt::Reader<geometry_msgs::msg::Twist> cmd;
  rt::Reader<gpmppi_msgs::msg::Subgoal> subgoal;
  rt::Reader<gpmppi_msgs::msg::Costmap> costmap;
  Clock::time_point last_odom{}, last_drive{}, last_subgoal{}, last_costmap{};
  // From the fault until every stream flows again: the base's lowest speed, and the longest time
  // without odometry.
  std::optional<Clock::time_point> fault_at;
  bool recovered = false;
  float min_speed = 0;
  Clock::duration odom_gap{};
};

// The child of launcher that runs process entry name, or -1.
pid_t child_of(const Process& launcher, const std::string& name) {
  for (pid_t p : launcher.children()) {
    if (testing::cmdline(p).find("--process " + name + " ") != std::string::npos) return p;
  }
  return -1;
}

struct Row {
  std::string fault;
  double recovered_s = -1;  // from the fault's end (the kill, or SIGCONT) to every stream flowing
  double min_speed = 0;     // of the base from the fault until it recovered [m/s]
  double odom_gap_s = 0;    // the longest time without odometry meanwhile
};

TEST(FaultTable, EveryProcessKilledOrStoppedIsRecoveredFrom) {
  const fs::path dir = testing::test_dir("gpmppi_fault_table");
  const fs::path file = dir / "faults.yaml";
  testing::write_forest_stack(file, (dir / "run.mcap").string());
  Watch watch(kDomain);
  Process launcher({kGpmppi, "launch", file.string(), "--domain", std::to_string(kDomain)},
                   (dir / "launch.log").string());
  const auto poll_until = [&](auto&& done, std::chrono::seconds timeout) {
    const auto end = Clock::now() + timeout;
    while (!done()) {
      if (Clock::now() > end) return false;
      watch.poll();
      std::this_thread::sleep_for(5ms);
    }
    return true;
  };
  const auto start = Clock::now();
  ASSERT_TRUE(poll_until([&] { return watch.flowing(start); }, 60s))
      << "the stack never drove: " << launcher.log();

  std::vector<Row> rows;
  // The sim's faults come after the others': its restart puts the robot back at the start.
  for (const std::string name : {"perception", "nav", "sim", "recorder"}) {
    for (const int sig : {SIGKILL, SIGSTOP}) {
      SCOPED_TRACE(name + (sig == SIGKILL ? " killed" : " stopped"));
      const auto settled = Clock::now();
      ASSERT_TRUE(
          poll_until([&] { return watch.flowing(settled) && Clock::now() - settled > 2s; }, 60s))
          << launcher.log();
      const pid_t pid = child_of(launcher, name);
      ASSERT_GT(pid, 0) << name << " is not running";
      Row row;
      row.fault = std::string(sig == SIGKILL ? "SIGKILL " : "SIGSTOP 2 s, SIGCONT: ") + name;
      watch.fault_at = Clock::now();
      watch.min_speed = 1e9f;
      watch.odom_gap = {};
      watch.recovered = false;
      kill(pid, sig);
      if (sig == SIGSTOP) {
        poll_until([] { return false; }, 2s);
        kill(pid, SIGCONT);
      }
      const auto fault_end = Clock::now();
      const bool recovered =
          poll_until([&] { return watch.flowing(fault_end) && child_of(launcher, name) > 0; }, 60s);
      watch.recovered = true;
      row.recovered_s = recovered ? seconds(Clock::now() - fault_end) : -1;
      row.min_speed = watch.min_speed;
      row.odom_gap_s = seconds(watch.odom_gap);
      rows.push_back(row);
      EXPECT_TRUE(recovered) << launcher.log();
      // Without commands the base stops (its 0.25 s time-out, then its deceleration).
      if (name == "nav" && sig == SIGSTOP) {
        EXPECT_LT(row.min_speed, 0.05) << "the base drove on without commands";
      }
      if (sig == SIGKILL) {
        EXPECT_NE(child_of(launcher, name), pid);
      }
    }
  }
  // The launcher itself: its children die with it (PR_SET_PDEATHSIG), and the next launch on the
  // domain starts.
  const std::vector<pid_t> children = launcher.children();
  const auto killed = Clock::now();
  launcher.signal(SIGKILL);
  launcher.wait(10s);
  const bool all_gone = testing::eventually(
      [&] {
        for (pid_t p : children) {
          if (kill(p, 0) == 0 && testing::cmdline(p).find("gpmppi") != std::string::npos) {
            return false;
          }
        }
        return true;
      },
      20s);
  const double gone_s = seconds(Clock::now() - killed);
  EXPECT_TRUE(all_gone) << "children outlived their launcher";

  std::printf(
      "| fault | lowest speed until recovered | longest without odometry | recovered in |\n"
      "|---|---:|---:|---:|\n");
  for (const Row& r : rows) {
    std::printf("| %s | %.2f m/s%s | %.1f s | %.1f s |\n", r.fault.c_str(), r.min_speed,
                r.min_speed < 0.05 ? " (stopped)" : "", r.odom_gap_s, r.recovered_s);
  }
  std::printf("| SIGKILL the launcher | children gone in %.1f s | — |\n", gone_s);
  // Every restarted recorder went on in a new file.
  EXPECT_TRUE(fs::exists(dir / "run.1.mcap")) << "the killed recorder did not go on in run.1.mcap";
  fs::remove_all(dir);
}

}  // namespace
}  // namespace gpmppi
