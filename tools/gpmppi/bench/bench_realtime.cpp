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
#include "bench/stage_latency.hpp"
#include "command.hpp"
#include "missions/domain_lease.hpp"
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
        Arrivals::note(seen.cloud, rt::to_ns(m.stamp()), meta.source_timestamp_ns);
      });
      costmap.take([&](const gpmppi_msgs::msg::Costmap& m, const rt::SampleMeta& meta) {
        Arrivals::note(seen.costmap, rt::to_ns(m.source_stamp()), meta.source_timestamp_ns);
      });
      subgoal.take([&](const gpmppi_msgs::msg::Subgoal& m, const rt::SampleMeta& meta) {
        Arrivals::note(seen.subgoal, rt::to_ns(m.source_stamp()), meta.source_timestamp_ns);
      });
      plan.take([&](const gpmppi_msgs::msg::Plan&, const rt::SampleMeta& meta) {
        seen.plan.push_back(meta.source_timestamp_ns);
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
  Arrivals seen;
};

// The stages' latencies, and the first command sent once both inputs of a scan were in; the
// command intervals and the cycles missed.
void print_latencies(const Trial& trial, const Arrivals& t, bool split) {
  const StageLatencies l = stage_latencies(t);
  const double period_ms = 1000.0 / 30;
  std::int64_t missed = 0;
  std::vector<double> intervals;
  for (std::size_t i = 1; i < t.plan.size(); ++i) {
    const double dt = (t.plan[i] - t.plan[i - 1]) * 1e-6;
    intervals.push_back(dt);
    missed += std::max<std::int64_t>(0, std::lround(dt / period_ms) - 1);
  }
  const double span_s = (t.plan.back() - t.plan.front()) * 1e-9;
  const double expected = span_s * 30;
  std::printf("Realtime, %s, 2 cores: %s, GP-MPPI RM (perception fixed mode), %.1f s\n\n",
              split ? "split" : "composed", trial.mission.title.c_str(), span_s);
  std::printf("| stage | n | p50 ms | p99 ms | max ms |\n|---|---:|---:|---:|---:|\n");
  auto row = [](const char* name, const std::vector<double>& v) {
    std::printf("| %s | %zu | %.1f | %.1f | %.1f |\n", name, v.size(), percentile(v, 0.5),
                percentile(v, 0.99), v.empty() ? NAN : *std::max_element(v.begin(), v.end()));
  };
  row("scan -> costmap", l.to_costmap);
  row("scan -> subgoal", l.to_subgoal);
  row("scan -> first command planned with both", l.to_command);
  row("command interval (30 Hz: 33.3)", intervals);
  std::printf("\ncontrol cycles: %zu sent, %lld missed of %.0f expected (%.2f %%)\n", t.plan.size(),
              static_cast<long long>(missed), expected, 100.0 * missed / expected);
  std::printf("scans: %zu published, %d without their costmap or subgoal (%.2f %%)\n",
              t.cloud.size(), l.scans_without, 100.0 * l.scans_without / t.cloud.size());
}

}  // namespace

int bench_realtime(double seconds, bool split, const std::string& launch_dir) {
  const std::string out = launch_dir + "../out/realtime";
  fs::create_directories(out);
  Trial trial{find_mission("maze1_mu1"), "gp_mppi_rm", 1,
              fs::absolute(out + "/maze1_mu1_gp_mppi_rm").string()};
  const std::string yaml = trial.output + ".yaml";
  std::ofstream(yaml) << launch_yaml(trial, launch_dir);

  const std::optional<DomainLease> domain = DomainLease::take();
  if (!domain) {
    std::fprintf(stderr, "gpmppi bench realtime: every trial domain is held by another bench\n");
    return 1;
  }
  rt::Runtime runtime(observer_options(domain->id(), "loopback", "bench_realtime"));
  Traffic traffic(runtime);
  const std::string log = trial.output + ".log";
  const pid_t child = spawn_launch(yaml, domain->id(), log, {"--mode", "realtime"}, !split);
  if (child < 0) {
    std::perror("gpmppi bench realtime: spawn");
    return 1;
  }
  std::fprintf(stderr, "bench realtime: %s in realtime, %s (pid %d), watching for up to %.0f s\n",
               trial.mission.title.c_str(), split ? "split" : "composed", child, seconds);
  traffic.watch(child, seconds);
  if (traffic.seen.plan.size() < 30 || traffic.seen.cloud.size() < 3) {
    std::fprintf(stderr, "gpmppi bench realtime: too little traffic (see %s)\n", log.c_str());
    return 1;
  }
  print_latencies(trial, traffic.seen, split);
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
  auto split = std::make_shared<bool>(false);
  auto* cmd = bench.add_subcommand(
      "realtime", "GP-MPPI RM on MU1 in realtime: missed cycles, per-stage latency p50/p99");
  cmd->add_option("--seconds", *seconds, "watch for at most this long")->check(CLI::PositiveNumber);
  cmd->add_flag("--split", *split, "one process per component (default: composed in one)");
  return Command{cmd, [seconds, split] { return bench_realtime(*seconds, *split, launch_dir()); }};
});
}  // namespace

}  // namespace gpmppi::tools
