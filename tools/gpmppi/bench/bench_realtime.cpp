#include "bench/bench_realtime.hpp"

#include <sys/wait.h>
#include <unistd.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <map>
#include <thread>

#include "bench/bench_stats.hpp"
#include "command.hpp"
#include "missions/missions.hpp"
#include "observer_runtime.hpp"
#include "runtime/component/worker.hpp"
#include "runtime/dds/reader.hpp"
#include "runtime/dds/stamp.hpp"
#include "signals.hpp"

namespace gpmppi::tools {

namespace rt = gpmppi::runtime;
namespace fs = std::filesystem;
using Clock = std::chrono::steady_clock;

namespace {

constexpr int kDomain = 211;

// The stack's traffic as an observer sees it: writers' timestamps [ns], by the scan stamp they
// belong to, and every Plan's. Its readers exist before the stack starts.
struct Traffic {
  explicit Traffic(rt::Runtime& runtime)
      : points(runtime, rt::topics::kPoints, wake.waker(), 64),
        costmap(runtime, rt::topics::kCostmap, wake.waker(), 64),
        subgoal(runtime, rt::topics::kSubgoal, wake.waker(), 64),
        plan(runtime, rt::topics::kPlan, wake.waker(), 64) {}

  // Takes what arrives until the child exits, seconds pass or the user stops; then stops it.
  void watch(pid_t child, double seconds) {
    const auto end = Clock::now() + std::chrono::duration_cast<Clock::duration>(
                                        std::chrono::duration<double>(seconds));
    int raw = 0;
    bool exited = false;
    while (Clock::now() < end && !exited) {
      wake.wait_for(std::chrono::milliseconds(50));
      points.take([&](const gpmppi_msgs::msg::PointCloud& m, const rt::SampleMeta& meta) {
        cloud_at[rt::to_ns(m.stamp())] = meta.source_timestamp_ns;
      });
      costmap.take([&](const gpmppi_msgs::msg::Costmap& m, const rt::SampleMeta& meta) {
        costmap_at[rt::to_ns(m.source_stamp())] = meta.source_timestamp_ns;
      });
      subgoal.take([&](const gpmppi_msgs::msg::Subgoal& m, const rt::SampleMeta& meta) {
        subgoal_at[rt::to_ns(m.source_stamp())] = meta.source_timestamp_ns;
      });
      plan.take([&](const gpmppi_msgs::msg::Plan&, const rt::SampleMeta& meta) {
        plan_at.push_back(meta.source_timestamp_ns);
      });
      if (shutdown_requested({})) break;
      exited = waitpid(child, &raw, WNOHANG) == child;
    }
    if (!exited) {
      kill(child, SIGINT);
      waitpid(child, &raw, 0);
    }
  }

  rt::Wakeup wake;
  rt::Reader<gpmppi_msgs::msg::PointCloud> points;
  rt::Reader<gpmppi_msgs::msg::Costmap> costmap;
  rt::Reader<gpmppi_msgs::msg::Subgoal> subgoal;
  rt::Reader<gpmppi_msgs::msg::Plan> plan;
  std::map<std::int64_t, std::int64_t> cloud_at, costmap_at, subgoal_at;
  std::vector<std::int64_t> plan_at;
};

// The stages' latencies, and the first command sent once both inputs of a scan were in; the
// command intervals and the cycles missed.
void print_latencies(const Trial& trial, const Traffic& t) {
  std::vector<double> to_costmap, to_subgoal, to_twist;
  int scans_without = 0;
  for (const auto& [stamp, at] : t.cloud_at) {
    const auto c = t.costmap_at.find(stamp);
    const auto s = t.subgoal_at.find(stamp);
    if (c == t.costmap_at.end() || s == t.subgoal_at.end()) {
      ++scans_without;
      continue;
    }
    to_costmap.push_back((c->second - at) * 1e-6);
    to_subgoal.push_back((s->second - at) * 1e-6);
    const std::int64_t ready = std::max(c->second, s->second);
    const auto p = std::lower_bound(t.plan_at.begin(), t.plan_at.end(), ready);
    if (p != t.plan_at.end()) to_twist.push_back((*p - at) * 1e-6);
  }
  const double period_ms = 1000.0 / 30;
  std::int64_t missed = 0;
  std::vector<double> intervals;
  for (std::size_t i = 1; i < t.plan_at.size(); ++i) {
    const double dt = (t.plan_at[i] - t.plan_at[i - 1]) * 1e-6;
    intervals.push_back(dt);
    missed += std::max<std::int64_t>(0, std::lround(dt / period_ms) - 1);
  }
  const double span_s = (t.plan_at.back() - t.plan_at.front()) * 1e-9;
  const double expected = span_s * 30;
  std::printf("Realtime, composed, 2 cores: %s, GP-MPPI RM (perception fixed mode), %.1f s\n\n",
              trial.mission.title.c_str(), span_s);
  std::printf("| stage | n | p50 ms | p99 ms | max ms |\n|---|---:|---:|---:|---:|\n");
  auto row = [](const char* name, const std::vector<double>& v) {
    std::printf("| %s | %zu | %.1f | %.1f | %.1f |\n", name, v.size(), percentile(v, 0.5),
                percentile(v, 0.99), v.empty() ? NAN : *std::max_element(v.begin(), v.end()));
  };
  row("scan -> costmap", to_costmap);
  row("scan -> subgoal", to_subgoal);
  row("scan -> first command planned with both", to_twist);
  row("command interval (30 Hz: 33.3)", intervals);
  std::printf("\ncontrol cycles: %zu sent, %lld missed of %.0f expected (%.2f %%)\n",
              t.plan_at.size(), static_cast<long long>(missed), expected,
              100.0 * missed / expected);
  std::printf("scans: %zu published, %d without their costmap or subgoal (%.2f %%)\n",
              t.cloud_at.size(), scans_without, 100.0 * scans_without / t.cloud_at.size());
}

}  // namespace

int bench_realtime(double seconds, const std::string& launch_dir) {
  const std::string out = launch_dir + "../out/realtime";
  fs::create_directories(out);
  Trial trial{find_mission("maze1_mu1"), "gp_mppi_rm", 1,
              fs::absolute(out + "/maze1_mu1_gp_mppi_rm").string()};
  const std::string yaml = trial.output + ".yaml";
  std::ofstream(yaml) << launch_yaml(trial, launch_dir);

  rt::Runtime runtime(observer_options(kDomain, "loopback", "bench_realtime"));
  Traffic traffic(runtime);
  const std::string log = trial.output + ".log";
  const pid_t child = spawn_launch(yaml, kDomain, log, {"--mode", "realtime"});
  if (child < 0) {
    std::perror("gpmppi bench realtime: spawn");
    return 1;
  }
  std::fprintf(stderr, "bench realtime: %s in realtime (pid %d), watching for up to %.0f s\n",
               trial.mission.title.c_str(), child, seconds);
  traffic.watch(child, seconds);
  if (traffic.plan_at.size() < 30 || traffic.cloud_at.size() < 3) {
    std::fprintf(stderr, "gpmppi bench realtime: too little traffic (see %s)\n", log.c_str());
    return 1;
  }
  print_latencies(trial, traffic);
  try {
    const TrialResult r = score(trial);
    std::printf("robot: %s after %.2f m in %.2f s\n", r.outcome_name().c_str(), r.distance, r.time);
  } catch (const std::exception& e) {
    std::printf("robot: %s\n", e.what());
  }
  return 0;
}

namespace {
const bool kBenchRealtime = register_command("bench", "realtime", [](CLI::App& bench) {
  auto seconds = std::make_shared<double>(150);
  auto* cmd = bench.add_subcommand(
      "realtime", "GP-MPPI RM on MU1 in realtime: missed cycles, per-stage latency p50/p99");
  cmd->add_option("--seconds", *seconds, "watch for at most this long")->check(CLI::PositiveNumber);
  return Command{cmd, [seconds] { return bench_realtime(*seconds, launch_dir()); }};
});
}  // namespace

}  // namespace gpmppi::tools
