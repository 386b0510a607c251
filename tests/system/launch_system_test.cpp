// The launcher end to end: composed and split layouts deliver every cloud, a killed child is
// restarted and traffic resumes, SIGUSR1 reaches a child's component as a save request, shutdown
// leaves no shared-memory files, bad files start nothing.
#include <fcntl.h>
#include <gtest/gtest.h>

#include <atomic>
#include <filesystem>

#include "process.hpp"
#include "runtime/dds/reader.hpp"
#include "runtime/dds/writer.hpp"

namespace gpmppi {
namespace {

namespace fs = std::filesystem;
using testing::Process;
using namespace std::chrono_literals;

const std::string kGpmppi = GPMPPI_BIN;

std::string write_file(const std::string& name, const std::string& text) {
  const fs::path dir = testing::test_dir("gpmppi_system");
  std::ofstream(dir / name) << text;
  return (dir / name).string();
}

std::string demo_file(bool split, int count) {
  // The source waits for the follower: a reader not yet discovered misses what came before it.
  const std::string source =
      "{type: cloud_source, params: {rate_hz: 10, points: 28800, count: " + std::to_string(count) +
      ", wait_for_readers: 1}}";
  const std::string follower = "{type: cloud_follower}";
  if (split) {
    return "processes:\n  - {name: source, components: [" + source +
           "]}\n  - {name: follower, components: [" + follower + "]}\n";
  }
  return "processes:\n  - {name: demo, components: [" + source + ", " + follower + "]}\n";
}

// Watches the follower's Diagnostics and the Twists on rt/cmd_vel. It takes on the test's own
// thread: a listener that takes from another reader under a shared lock can deadlock against the
// DDS thread delivering to that reader (the hang CI saw).
struct Observer {
  explicit Observer(int domain)
      : runtime([&] {
          runtime::RuntimeOptions o;
          o.domain_id = domain;
          o.data_sharing = true;
          o.name = "system_test";
          return o;
        }()),
        diagnostics(runtime, runtime::topics::kDiagnostics),
        cmd(runtime, runtime::topics::kCmdVel) {}
  void poll() {
    diagnostics.take([&](const gpmppi_msgs::msg::Diagnostics& d, const runtime::SampleMeta&) {
      cycles = d.cycles();
      dropped = d.dropped();
      rejected = d.rejected();
    });
    cmd.take([&](const geometry_msgs::msg::Twist& t, const runtime::SampleMeta&) {
      ++twists;
      last_speed = t.linear().x();
    });
  }
  std::uint32_t get_cycles() {
    poll();
    return cycles;
  }
  runtime::Runtime runtime;
  runtime::Reader<gpmppi_msgs::msg::Diagnostics> diagnostics;
  runtime::Reader<geometry_msgs::msg::Twist> cmd;
  std::uint32_t cycles = 0, dropped = 0, rejected = 0;
  std::uint64_t twists = 0;
  double last_speed = 0;
};

void delivers_every_cloud(bool split, int domain) {
  const auto before = runtime::fastdds_shm_names();
  const std::string file =
      write_file(split ? "split.yaml" : "composed.yaml", demo_file(split, 1000));
  Observer observer(domain);
  Process launcher({kGpmppi, "launch", file, "--domain", std::to_string(domain)}, file + ".log");
  // 1,000 clouds at 10 Hz take 100 s; the limit only keeps a hang from blocking the suite.
  const bool all = testing::eventually([&] { return observer.get_cycles() >= 1000; }, 400s);
  std::this_thread::sleep_for(500ms);
  launcher.signal(SIGTERM);
  const int status = launcher.wait();
  observer.poll();
  {
    EXPECT_TRUE(all) << "follower received " << observer.cycles << "\n" << launcher.log();
    EXPECT_EQ(observer.cycles, 1000u);
    EXPECT_EQ(observer.dropped, 0u);
    EXPECT_EQ(observer.rejected, 0u);
    EXPECT_GT(observer.twists, 0u);
    // The ring is centred on the sensor: the centroid is (almost) at the origin.
    EXPECT_LT(observer.last_speed, 0.01);
  }
  EXPECT_TRUE(WIFEXITED(status) && WEXITSTATUS(status) == 0) << status << "\n" << launcher.log();
  EXPECT_EQ(testing::leftover_shm_files(before), std::vector<std::string>{});
}

TEST(LaunchSystem, ComposedDeliversAThousandClouds) { delivers_every_cloud(false, 120); }
TEST(LaunchSystem, SplitDeliversAThousandClouds) { delivers_every_cloud(true, 121); }

TEST(LaunchSystem, KilledChildIsRestartedAndTrafficResumes) {
  constexpr int kDomain = 122;
  const auto before = runtime::fastdds_shm_names();
  const std::string file = write_file("restart.yaml", demo_file(true, 0));
  Observer observer(kDomain);
  Process launcher({kGpmppi, "launch", file, "--domain", std::to_string(kDomain)}, file + ".log");
  ASSERT_TRUE(testing::eventually([&] { return observer.get_cycles() >= 10; }, 60s))
      << launcher.log();

  pid_t source = -1;
  for (pid_t child : launcher.children()) {
    if (testing::cmdline(child).find("--process source") != std::string::npos) source = child;
  }
  ASSERT_GT(source, 0) << launcher.log();
  kill(source, SIGKILL);
  ASSERT_TRUE(testing::eventually(
      [&] {
        for (pid_t child : launcher.children()) {
          if (child != source &&
              testing::cmdline(child).find("--process source") != std::string::npos) {
            return true;
          }
        }
        return false;
      },
      30s))
      << launcher.log();
  // The follower kept running: its count goes on growing from the new source's clouds.
  const std::uint32_t after_kill = observer.get_cycles();
  EXPECT_TRUE(testing::eventually([&] { return observer.get_cycles() >= after_kill + 10; }, 60s))
      << launcher.log();

  launcher.signal(SIGTERM);
  const int status = launcher.wait();
  EXPECT_TRUE(WIFEXITED(status) && WEXITSTATUS(status) == 0) << status << "\n" << launcher.log();
  // Restarts back off (0.25 s, doubling up to 8 s): one that fails at once is not a tight loop.
  EXPECT_NE(launcher.log().find("source exited (signal Killed); restart 1/5 in 0.25 s"),
            std::string::npos)
      << launcher.log();
  EXPECT_EQ(testing::leftover_shm_files(before), std::vector<std::string>{});
}

TEST(LaunchSystem, SigusrOneMakesTheCostmapInItsChildSaveItsOctoMap) {
  constexpr int kDomain = 123;
  const auto before = runtime::fastdds_shm_names();
  const fs::path bt = testing::test_dir("gpmppi_system") / "save_request.bt";
  fs::remove(bt);
  const std::string file = write_file(
      "save_request.yaml",
      "mode: realtime\nprocesses:\n  - {name: sim, components: [{type: sim, params: {world: " +
          std::string(GPMPPI_SOURCE_DIR) +
          "/launch_cfg/worlds/maze1.yaml, start: [-5, -8, 60deg], goal: [4, 4, 45deg]}}]}\n"
          "  - {name: costmap, components: [{type: costmap, params: {snapshot: " +
          bt.string() + "}}]}\n");
  Observer observer(kDomain);
  runtime::Reader<gpmppi_msgs::msg::Costmap> costmaps(observer.runtime, runtime::topics::kCostmap);
  Process launcher({kGpmppi, "launch", file, "--domain", std::to_string(kDomain)}, file + ".log");
  // A costmap out means the costmap child is up (and its signals are blocked, as main does first).
  ASSERT_TRUE(testing::eventually(
      [&] { return costmaps.take([](const auto&, const runtime::SampleMeta&) {}) > 0; }, 60s))
      << launcher.log();
  EXPECT_FALSE(fs::exists(bt));
  launcher.signal(SIGUSR1);
  EXPECT_TRUE(testing::eventually([&] { return fs::exists(bt) && fs::file_size(bt) > 0; }, 30s))
      << launcher.log();
  launcher.signal(SIGINT);
  const int status = launcher.wait();
  EXPECT_TRUE(WIFEXITED(status) && WEXITSTATUS(status) == 0) << status << "\n" << launcher.log();
  const std::string log = launcher.log();
  const std::string written = "costmap: OctoMap written to " + bt.string();
  const auto first = log.find(written);
  ASSERT_NE(first, std::string::npos) << log;
  EXPECT_NE(log.find(written, first + 1), std::string::npos) << log;  // and again on exit
  EXPECT_EQ(log.find("restart"), std::string::npos) << log;           // no child died of it
  EXPECT_EQ(testing::leftover_shm_files(before), std::vector<std::string>{});
  fs::remove(bt);
}

const std::string kWorld = std::string(GPMPPI_SOURCE_DIR) + "/tests/data/worlds/maze1.world";

std::string sim(const std::string& params) {
  return "processes:\n  - {name: a, components: [{type: sim, params: {" + params + "}}]}\n";
}

TEST(LaunchSystem, BadFilesExitWithStatusTwoAndStartNothing) {
  const std::vector<std::pair<std::string, std::string>> cases = {
      {"bad_yaml.yaml", "processes: [\n"},
      {"unknown_type.yaml", "processes:\n  - {name: a, components: [{type: nope}]}\n"},
      {"unknown_key.yaml",
       "processes:\n  - {name: a, components: [{type: cloud_source}]}\nextra: 1\n"},
      {"bad_param.yaml",
       "processes:\n  - name: a\n    components:\n      - {type: cloud_source, params: {rate_hz: "
       "-1}}\n"},
      {"complex_key.yaml",  // a key that is a list: once an abort (status 134)
       "processes:\n  - {name: a, components: [{type: cloud_source, params: {? [a, b] : 1}}]}\n"},
      // Found by the launch, not by the sim once the processes run:
      {"missing_world.yaml", sim("world: nope.yaml")},
      {"garbage_world.yaml", sim("world: garbage_world.yaml")},  // a launch file is no world
      {"slow_clock.yaml", sim("world: " + kWorld + ", control_hz: 1e-300")},
      {"far_start.yaml", sim("world: " + kWorld + ", start: [1e30, 1e30, 0]")},
  };
  for (const auto& [name, text] : cases) {
    SCOPED_TRACE(name);
    const std::string file = write_file(name, text);
    Process p({kGpmppi, "launch", file}, file + ".log");
    const int status = p.wait();
    EXPECT_TRUE(WIFEXITED(status) && WEXITSTATUS(status) == 2) << status;
    const std::string log = p.log();
    EXPECT_EQ(std::count(log.begin(), log.end(), '\n'), 1) << log;
    EXPECT_EQ(log.rfind(file + ":", 0), 0u) << log;
    EXPECT_EQ(log.find("[launch]"), std::string::npos) << log;
  }
  const std::string file = write_file("bad_param2.yaml",
                                      "processes:\n  - name: a\n    components:\n      - {type: "
                                      "cloud_source, params: {rate_hz: -1}}\n");
  Process p({kGpmppi, "launch", file}, file + ".log");
  p.wait();
  EXPECT_EQ(p.log(), file + ":4: cloud_source.rate_hz (-1) must be in (0, 1000]\n");
}

TEST(LaunchSystem, ABenchRefusesBadExtraParamsBeforeAnyTrial) {
  const std::string out = testing::test_dir("gpmppi_bench_params").string();
  for (const std::string extra : {"foo: 1", "? [a]: 1", "horizon: {"}) {
    SCOPED_TRACE(extra);
    Process p({kGpmppi, "bench", "table1", "--trials", "1", "--missions", "forest1",
               "--controllers", "mppi", "--planner", extra, "-o", out},
              out + "/bench.log");
    const int status = p.wait();
    EXPECT_TRUE(WIFEXITED(status) && WEXITSTATUS(status) == 2) << status << p.log();
    EXPECT_NE(p.log().find("gpmppi bench table1: --planner: "), std::string::npos) << p.log();
    EXPECT_FALSE(fs::exists(out + "/forest1_mppi_1.yaml"));  // no trial was started
  }
}

// A campaign's merge refuses what is not one whole campaign, naming why; --shard takes only K/N.
TEST(LaunchSystem, BenchMergeNamesWhatACampaignLacks) {
  const fs::path dir = testing::test_dir("gpmppi_bench_merge");
  auto shard = [&](const std::string& name, int k, int n, int trials) {
    fs::create_directories(dir / name);
    std::ofstream(dir / name / "shard.json")
        << "{\"bench\": \"table1\", \"shard\": " << k << ", \"shards\": " << n
        << ", \"trials\": " << trials << ", \"options\": {\"trials\": " << trials
        << ", \"first_seed\": 1}}";
  };
  shard("a", 1, 3, 1);
  shard("b", 2, 3, 1);
  shard("c", 2, 3, 1);
  shard("d", 3, 3, 2);  // another campaign's options
  const std::vector<std::pair<std::vector<std::string>, std::string>> cases{
      {{"a", "b"}, "shards 3 of 3 are missing"},
      {{"a", "b", "c"}, "shard 2 is in both"},
      {{"a", "b", "d"}, "holds a shard of another campaign"},
      {{"a", "b", "nowhere"}, "nowhere"}};
  for (const auto& [dirs, reason] : cases) {
    std::vector<std::string> args{kGpmppi, "bench", "merge"};
    for (const auto& d : dirs) args.push_back((dir / d).string());
    args.insert(args.end(), {"-o", (dir / "merged").string()});
    Process p(args, (dir / "merge.log").string());
    const int status = p.wait();
    EXPECT_TRUE(WIFEXITED(status) && WEXITSTATUS(status) != 0) << reason;
    EXPECT_NE(p.log().find(reason), std::string::npos) << p.log();
  }
  for (const std::string bad : {"0/2", "3/2", "1", "a/b", "1/2x"}) {
    Process p({kGpmppi, "bench", "table1", "--shard", bad, "-o", (dir / "x").string()},
              (dir / "shard.log").string());
    const int status = p.wait();
    EXPECT_TRUE(WIFEXITED(status) && WEXITSTATUS(status) != 0) << bad;
    EXPECT_NE(p.log().find("--shard"), std::string::npos) << p.log();
  }
  fs::remove_all(dir);
}

TEST(LaunchSystem, TopicListMarksAReaderThatNoWriterMatchesInQos) {
  constexpr int kDomain = 178;
  namespace rt = gpmppi::runtime;
  rt::RuntimeOptions options;
  options.domain_id = kDomain;
  rt::Runtime runtime(options);
  // A best-effort goal writer (a sensor's QoS) before the stack's reliable goal reader.
  rt::Writer<gpmppi_msgs::msg::Goal> writer(runtime,
                                            {"rt/gpmppi/goal", rt::QosProfile::kSensorData});
  const std::string log = write_file("list.log", "");
  auto list = [&] {
    Process p({kGpmppi, "topic", "list", "--domain", std::to_string(kDomain), "--wait", "2"}, log);
    p.wait();
    return p.log();
  };
  EXPECT_EQ(list().find("no QoS match"), std::string::npos);  // no reader yet: nothing to match
  rt::Reader<gpmppi_msgs::msg::Goal> reader(runtime, rt::topics::kGoal);
  const std::string out = list();
  EXPECT_NE(out.find("no QoS match: a reliable reader, best-effort writers"), std::string::npos)
      << out;
}

TEST(LaunchSystem, TopicHzSaysNoNewMessagesOnceTheTopicStops) {
  constexpr int kDomain = 124;
  // 20 clouds at 10 Hz once hz (the one reader) is there, then nothing.
  const std::string file = write_file(
      "hz.yaml",
      "processes:\n  - {name: source, components: [{type: cloud_source, params: {rate_hz: 10, "
      "points: 1000, count: 20, wait_for_readers: 1}}]}\n");
  const std::string log = fs::path(file).replace_extension(".hz.log").string();
  Process hz({kGpmppi, "topic", "hz", "/gpmppi/points", "--domain", std::to_string(kDomain),
              "--duration", "8"},
             log);
  Process source({kGpmppi, "launch", file, "--domain", std::to_string(kDomain)}, file + ".log");
  hz.wait();
  source.signal(SIGINT);
  source.wait();
  const std::string out = hz.log();
  EXPECT_NE(out.find("average rate: "), std::string::npos) << out;
  // Once the 20 clouds are through, the window's old rate is not repeated.
  const std::string end = "no new messages\n";
  ASSERT_GE(out.size(), end.size()) << out;
  EXPECT_EQ(out.substr(out.size() - end.size()), end) << out;
}

TEST(LaunchSystem, ASecondStackOnTheDomainIsRefusedNamingTheFirst) {
  constexpr int kDomain = 125;
  const std::string file = write_file("first.yaml", demo_file(false, 0));
  Process first({kGpmppi, "launch", file, "--domain", std::to_string(kDomain)}, file + ".log");
  ASSERT_TRUE(
      testing::eventually([&] { return first.log().find("composed: ") != std::string::npos; }, 60s))
      << first.log();
  // A tool on the domain is no stack: the probe ignores it.
  Process tool({kGpmppi, "topic", "hz", "/gpmppi/points", "--domain", std::to_string(kDomain),
                "--duration", "30"},
               file + ".hz.log");
  const std::string again = write_file("second.yaml", demo_file(false, 0));
  // The first one's participant may take a moment to exist: ask until it is refused.
  int status = 0;
  std::string log;
  for (int i = 0; i < 20; ++i) {
    Process second(
        {kGpmppi, "launch", again, "--domain", std::to_string(kDomain), "--duration", "1"},
        again + ".log");
    status = second.wait();
    log = second.log();
    if (WIFEXITED(status) && WEXITSTATUS(status) == 2) break;
  }
  EXPECT_TRUE(WIFEXITED(status) && WEXITSTATUS(status) == 2) << status << log;
  EXPECT_NE(log.find("a gpmppi stack already runs on domain 125 (launched on "), std::string::npos)
      << log;
  EXPECT_NE(log.find(" pid " + std::to_string(first.pid()) + ")"), std::string::npos) << log;
  tool.signal(SIGINT);
  tool.wait();
  first.signal(SIGINT);
  const int first_status = first.wait();
  EXPECT_TRUE(WIFEXITED(first_status) && WEXITSTATUS(first_status) == 0) << first.log();
}

TEST(LaunchSystem, TheDomainComesFromGpmppiDomainIdThenRosDomainId) {
  const std::string file = write_file("env_domain.yaml", demo_file(false, 0));
  auto domain_of = [&](const char* gpmppi, const char* ros) {
    if (gpmppi) setenv("GPMPPI_DOMAIN_ID", gpmppi, 1);
    if (ros) setenv("ROS_DOMAIN_ID", ros, 1);
    Process p({kGpmppi, "launch", file, "--duration", "1"}, file + ".log");
    p.wait();
    unsetenv("GPMPPI_DOMAIN_ID");
    unsetenv("ROS_DOMAIN_ID");
    const std::string log = p.log();
    const auto at = log.find(", domain ");
    return at == std::string::npos ? log : log.substr(at + 9, 3);
  };
  EXPECT_EQ(domain_of(nullptr, "126"), "126");  // a ROS 2 user's shell
  EXPECT_EQ(domain_of("127", "126"), "127");    // ours wins
}

}  // namespace
}  // namespace gpmppi
