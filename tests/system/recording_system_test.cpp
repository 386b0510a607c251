// `gpmppi record` against a running demo: closed by SIGINT, an indexed file; killed by SIGKILL, a
// file whose complete chunks the reader recovers.
//
// Recorded-topic playback: the sim's inputs of a recording (Goal, Clock, Odometry, PointCloud)
// played in lockstep into the costmap, perception and planner components give the Costmap,
// Subgoal and Twist of the recording, bit for bit. Once on a recording made here and now (a few
// seconds of GP-MPPI RM on Maze #1 MU1), once on the regression fixture in tests/data.
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <iterator>
#include <map>
#include <nlohmann/json.hpp>
#include <set>
#include <sstream>

#include "process.hpp"
#include "recording/player.hpp"
#include "ros2_bridge/standard_outputs.hpp"
#include "runtime/dds/message_types.hpp"
#include "runtime/dds/reader.hpp"

namespace gpmppi {
namespace {

namespace fs = std::filesystem;
namespace rt = gpmppi::runtime;
using testing::Process;

const std::string kGpmppi = GPMPPI_BIN;
const std::string kSource = GPMPPI_SOURCE_DIR;

// The stack of launch_cfg/maze1_mu1_gp_mppi_rm.yaml; with the sim and a recorder when recording.
std::string stack_file(const std::string& recording, double seconds) {
  std::string f =
      "mode: lockstep\nprocesses:\n"
      "  - name: nav\n    components:\n"
      "      - {type: costmap, params: {resolution: 0.05, size_cells: 200}}\n"
      "      - {type: planner, params: {controller: gp_mppi_rm}}\n"
      "  - name: perception\n    components:\n"
      "      - {type: perception, params: {inducing_points: 400, mode: fixed}}\n";
  if (!recording.empty()) {
    f += "  - name: sim\n    components:\n      - type: sim\n        params: {world: " + kSource +
         "/launch_cfg/worlds/maze1.yaml, start: [-5, -8, 60deg], goal: [4, 4, 45deg], "
         "time_limit: " +
         std::to_string(seconds) +
         ", exit_on_end: true}\n"
         "  - name: recorder\n    components:\n      - {type: recorder, params: {output: " +
         recording + "}}\n";
  }
  return f;
}

std::string write(const fs::path& path, const std::string& text) {
  std::ofstream(path) << text;
  return path.string();
}

using Bytes = std::map<std::string, std::vector<std::string>>;  // by MCAP topic, in order

const std::vector<std::string> kOutputs{"/gpmppi/costmap", "/gpmppi/subgoal", "/cmd_vel"};

Bytes recorded_outputs(const std::string& file) {
  Bytes out;
  mcap::Reader r(file);
  mcap::ReadOptions o;
  o.topics = kOutputs;
  r.read(o, [&](const mcap::Channel& ch, const mcap::MessageView& m) {
    out[ch.topic].emplace_back(reinterpret_cast<const char*>(m.data), m.size);
  });
  return out;
}

// True when the recording holds the costmap as an OccupancyGrid (the fixture predates that).
bool costmap_as_grid(const std::string& file) {
  mcap::Reader r(file);
  for (const auto& [id, ch] : r.channels()) {
    if (ch.topic == "/gpmppi/costmap") return r.schemas().at(ch.schema_id).encoding == "ros2msg";
  }
  return false;
}

// Takes the outputs of a stack as CDR bytes, serialized as the recorder serializes them (the
// costmap as its OccupancyGrid, when as_grid).
struct Outputs {
  Outputs(rt::Runtime& runtime, bool as_grid)
      : as_grid(as_grid),
        costmap(runtime, rt::topics::kCostmap, {}, 64),
        subgoal(runtime, rt::topics::kSubgoal, {}, 64),
        twist(runtime, rt::topics::kCmdVel, {}, 64) {}  // cmd_vel's own depth is 1
  template <class T>
  void take(rt::Reader<T>& reader, const std::string& topic) {
    reader.take([&](const T& m, const rt::SampleMeta&) {
      eprosima::fastrtps::rtps::SerializedPayload_t payload;
      if constexpr (std::is_same_v<T, gpmppi_msgs::msg::Costmap>) {
        ASSERT_TRUE(as_grid ? rt::to_cdr(grids.of(m), payload) : rt::to_cdr(m, payload));
      } else {
        ASSERT_TRUE(rt::to_cdr(m, payload));
      }
      got[topic].emplace_back(reinterpret_cast<const char*>(payload.data), payload.length);
    });
  }
  void take_all() {
    take(costmap, "/gpmppi/costmap");
    take(subgoal, "/gpmppi/subgoal");
    take(twist, "/cmd_vel");
  }
  bool as_grid;
  rt::Reader<gpmppi_msgs::msg::Costmap> costmap;
  rt::Reader<gpmppi_msgs::msg::Subgoal> subgoal;
  rt::Reader<geometry_msgs::msg::Twist> twist;
  ros2_bridge::StandardOutputs grids{"odom"};
  Bytes got;
};

// Replays the recording into a fresh stack on `domain` and compares its outputs with the
// recording's: every recorded output, in order, byte for byte (the recording may lack the last
// ticks' outputs, which the sim's end cut off).
void expect_replay_matches(const std::string& recording, int domain) {
  const Bytes want = recorded_outputs(recording);
  ASSERT_GT(want.at("/gpmppi/subgoal").size(), 5u);
  const fs::path dir = testing::test_dir("gpmppi_playback");
  Process stack({kGpmppi, "launch", write(dir / "replay.yaml", stack_file("", 0)), "--composed",
                 "--domain", std::to_string(domain)},
                (dir / ("replay_" + std::to_string(domain) + ".log")).string());
  rt::RuntimeOptions o;
  o.domain_id = domain;
  o.name = "playback_test";
  o.data_sharing = true;
  rt::Runtime runtime(o);
  Outputs outputs(runtime, costmap_as_grid(recording));
  recording::Player player(runtime, recording,
                           {"/gpmppi/goal", "/gpmppi/clock", "/gpmppi/odom", "/gpmppi/points"});
  const auto ticks = player.play_lockstep(std::chrono::seconds(60), [&](std::uint64_t) {
    outputs.take_all();
    return true;
  });
  std::this_thread::sleep_for(std::chrono::milliseconds(300));
  outputs.take_all();
  stack.signal(SIGINT);
  stack.wait();
  ASSERT_GE(ticks, want.at("/cmd_vel").size()) << stack.log();
  for (const std::string& topic : kOutputs) {
    const auto& w = want.at(topic);
    const auto& g = outputs.got[topic];
    ASSERT_GE(g.size(), w.size()) << topic;
    // The sim's end stops the recorder within a tick or two of the last outputs, so the
    // recording may lack those; a message lost in between would shift and fail every compare.
    ASSERT_LE(g.size(), w.size() + 2) << topic;
    for (std::size_t i = 0; i < w.size(); ++i) {
      ASSERT_EQ(g[i].size(), w[i].size()) << topic << " " << i;
      EXPECT_TRUE(g[i] == w[i]) << topic << " message " << i << " differs";
    }
    std::printf("%s: %zu recorded, %zu replayed, equal\n", topic.c_str(), w.size(), g.size());
  }
}

// Every message of the recording as Foxglove's npm packages decode it (tools/foxglove_check),
// against our own decoding of the same bytes: counts per topic, and the fields the stack steers by.
void expect_foxglove_decodes(const std::string& recording, bool with_views) {
  const std::string check = kSource + "/tools/foxglove_check";
  if (!fs::exists(check + "/node_modules/@mcap/core") ||
      std::system("node --version > /dev/null 2>&1") != 0) {
    std::printf("node or %s/node_modules is missing: the Foxglove check is skipped\n",
                check.c_str());
    return;
  }
  std::map<std::string, std::vector<std::string>> ours;  // topic -> a key field per message
  mcap::Reader r(recording);
  r.read({}, [&](const mcap::Channel& ch, const mcap::MessageView& m) {
    eprosima::fastrtps::rtps::SerializedPayload_t payload;
    std::ostringstream key;
    key.precision(17);
    if (ch.topic == "/gpmppi/odom") {
      gpmppi_msgs::msg::Odometry o;
      rt::from_cdr(m.data, m.size, o, payload);
      key << o.x() << " " << o.y();
    } else if (ch.topic == "/cmd_vel") {
      geometry_msgs::msg::Twist t;
      rt::from_cdr(m.data, m.size, t, payload);
      key << t.linear().x() << " " << t.angular().z();
    } else if (ch.topic == "/gpmppi/subgoal") {
      auto g = std::make_unique<gpmppi_msgs::msg::Subgoal>();
      rt::from_cdr(m.data, m.size, *g, payload);
      key << g->status() << " " << g->x() << " " << g->y();
    }
    ours[ch.topic].push_back(key.str());
  });
  std::FILE* pipe = ::popen(("node " + check + "/check_recording.mjs " + recording).c_str(), "r");
  ASSERT_NE(pipe, nullptr);
  std::string out;
  char buffer[1 << 16];
  for (std::size_t n; (n = std::fread(buffer, 1, sizeof buffer, pipe)) > 0;) out.append(buffer, n);
  ASSERT_EQ(::pclose(pipe), 0) << out.substr(0, 2000);
  std::map<std::string, std::vector<std::string>> theirs;
  nlohmann::json schemas;
  std::istringstream lines(out);
  for (std::string line; std::getline(lines, line);) {
    const auto j = nlohmann::json::parse(line);
    if (j.contains("summary")) {
      schemas = j["schemas"];
      continue;
    }
    const std::string topic = j["topic"];
    const auto& m = j["message"];
    std::ostringstream key;
    key.precision(17);
    if (topic == "/gpmppi/odom") {
      key << m["x"].get<float>() << " " << m["y"].get<float>();
    } else if (topic == "/cmd_vel") {
      key << m["linear"]["x"].get<double>() << " " << m["angular"]["z"].get<double>();
    } else if (topic == "/gpmppi/subgoal") {
      key << m["status"].get<unsigned>() << " " << m["x"].get<float>() << " "
          << m["y"].get<float>();
    }
    theirs[topic].push_back(key.str());
  }
  EXPECT_EQ(theirs.size(), ours.size());
  for (const auto& [topic, keys] : ours) EXPECT_EQ(theirs[topic], keys) << topic;
  // The ROS 2 standard types, under the schema names Foxglove's 3D panel draws; and every topic
  // the shipped layout shows is in the recording.
  const std::map<std::string, std::string> views{
      {"/gpmppi/points", "sensor_msgs/msg/PointCloud2"},
      {"/tf", "tf2_msgs/msg/TFMessage"},
      {"/gpmppi/costmap", "nav_msgs/msg/OccupancyGrid"},
      {"/gpmppi/markers", "visualization_msgs/msg/MarkerArray"}};
  if (!with_views) return;  // the fixture was recorded before the standard types
  for (const auto& [topic, schema] : views) {
    EXPECT_EQ(schemas.value(topic, ""), schema) << topic;
    EXPECT_GT(theirs[topic].size(), 0u) << topic;
  }
  std::ifstream layout_file(kSource + "/docs/foxglove_layout.json");
  const auto layout = nlohmann::json::parse(layout_file);
  for (const auto& [topic, config] : layout["configById"]["3D!gpmppi"]["topics"].items()) {
    EXPECT_TRUE(schemas.contains(topic)) << "the layout shows " << topic << ", not recorded";
  }
  for (const auto& path : layout["configById"]["Plot!speed"]["paths"]) {
    const std::string value = path["value"];
    EXPECT_TRUE(schemas.contains(value.substr(0, value.find('.')))) << value;
  }
}

TEST(Playback, AFreshRecordingReplaysBitForBit) {
  const fs::path dir = testing::test_dir("gpmppi_playback");
  const std::string recording = (dir / "run.mcap").string();
  Process run({kGpmppi, "launch", write(dir / "record.yaml", stack_file(recording, 3.0)),
               "--composed", "--domain", "171"},
              (dir / "record.log").string());
  const int status = run.wait(std::chrono::seconds(300));
  ASSERT_TRUE(WIFEXITED(status)) << run.log();
  ASSERT_TRUE(fs::exists(recording)) << run.log();
  expect_foxglove_decodes(recording, true);
  expect_replay_matches(recording, 172);
  fs::remove_all(dir);
}

TEST(Playback, TheFixtureReplaysBitForBit) {
  expect_foxglove_decodes(kSource + "/tests/data/gp_mppi_rm_mu1_1s.mcap", false);
  expect_replay_matches(kSource + "/tests/data/gp_mppi_rm_mu1_1s.mcap", 173);
}

// A demo publishing 10 clouds/s on `domain`, and `gpmppi record` of its clouds into file; the
// recorder gets `sig` once its file holds 300 kB (a chunk closes at 4 MB before compression).
void record_demo(int domain, int sig, const std::string& file) {
  const fs::path dir = testing::test_dir("gpmppi_playback");
  const std::string demo = write(dir / ("demo_" + std::to_string(domain) + ".yaml"),
                                 "processes:\n  - {name: demo, components: [{type: cloud_source, "
                                 "params: {rate_hz: 10, points: 28800, count: 0}}]}\n");
  Process source({kGpmppi, "launch", demo, "--domain", std::to_string(domain)},
                 (dir / ("demo_" + std::to_string(domain) + ".log")).string());
  Process rec({kGpmppi, "record", "-o", file, "/gpmppi/points", "--no-ros2-types", "--domain",
               std::to_string(domain)},
              (dir / ("record_" + std::to_string(domain) + ".log")).string());
  // Until the file holds a chunk or two: at most 60 s.
  for (int i = 0; i < 600 && (!fs::exists(file) || fs::file_size(file) < 300'000); ++i) {
    std::this_thread::sleep_for(std::chrono::milliseconds(100));
  }
  rec.signal(sig);
  const int status = rec.wait();
  if (sig == SIGINT) {
    EXPECT_TRUE(WIFEXITED(status) && WEXITSTATUS(status) == 0) << rec.log();
  } else {
    EXPECT_TRUE(WIFSIGNALED(status)) << rec.log();
  }
  source.signal(SIGINT);
  source.wait();
}

TEST(Record, SigintClosesTheFileWithItsSummary) {
  const std::string file = (testing::test_dir("gpmppi_playback") / "sigint.mcap").string();
  record_demo(174, SIGINT, file);
  mcap::Reader r(file);
  EXPECT_TRUE(r.indexed()) << r.recovery_note();
  EXPECT_GE(r.statistics().message_count, 8u);
  std::set<std::string> topics;
  for (const auto& [id, ch] : r.channels()) topics.insert(ch.topic);
  EXPECT_EQ(topics, (std::set<std::string>{"/gpmppi/points", "/tf"}));  // the sensor's pose
  fs::remove(file);
}

TEST(Record, SigkillLeavesItsCompleteChunksReadable) {
  const std::string file = (testing::test_dir("gpmppi_playback") / "sigkill.mcap").string();
  record_demo(175, SIGKILL, file);
  mcap::Reader r(file);
  EXPECT_FALSE(r.indexed());
  std::uint64_t n = 0;
  r.read({}, [&](const mcap::Channel& ch, const mcap::MessageView& m) {
    if (ch.topic == "/tf") return;  // the clouds' sensor poses
    EXPECT_EQ(ch.topic, "/gpmppi/points");
    EXPECT_GT(m.size, 28800u * 16);
    ++n;
  });
  EXPECT_GE(n, 8u);  // a whole chunk at least
  // A recorder started again on it (a launcher's restart) keeps it and goes on in sigkill.1.mcap.
  const auto size = fs::file_size(file);
  const std::string next = fs::path(file).replace_extension(".1.mcap").string();
  Process again(
      {kGpmppi, "record", "-o", file, "/gpmppi/points", "--domain", "175", "--duration", "1"},
      file + ".again.log");
  const int status = again.wait();
  EXPECT_TRUE(WIFEXITED(status) && WEXITSTATUS(status) == 0) << again.log();
  EXPECT_EQ(fs::file_size(file), size);
  EXPECT_TRUE(fs::exists(next)) << again.log();
  EXPECT_NE(again.log().find("was cut short (no summary): kept"), std::string::npos) << again.log();
  fs::remove(file);
  fs::remove(next);
}

// On a full disk (/dev/full) recording stops with an error and exit status 1: it was SIGABRT.
TEST(Record, AFullDiskEndsTheRecordingWithAnErrorNotAnAbort) {
  const fs::path dir = testing::test_dir("gpmppi_playback");
  const std::string demo = write(dir / "demo_177.yaml",
                                 "processes:\n  - {name: demo, components: [{type: cloud_source, "
                                 "params: {rate_hz: 10, points: 28800, count: 0}}]}\n");
  Process source({kGpmppi, "launch", demo, "--domain", "177"}, (dir / "demo_177.log").string());
  Process rec({kGpmppi, "record", "-o", "/dev/full", "/gpmppi/points", "--domain", "177",
               "--duration", "60"},
              (dir / "full.log").string());
  const int status = rec.wait(std::chrono::seconds(90));
  source.signal(SIGINT);
  source.wait();
  EXPECT_TRUE(WIFEXITED(status) && WEXITSTATUS(status) == 1) << status << rec.log();
  EXPECT_NE(rec.log().find("No space left on device"), std::string::npos) << rec.log();
}

// A recording cut short (a SIGKILLed recorder, a full disk) has no summary: play schedules from
// its chunks' own times. It once waited from time 0, that is for decades.
TEST(Playback, AFileWithoutASummaryPlaysItsCompleteChunksAndEnds) {
  const fs::path dir = testing::test_dir("gpmppi_playback");
  const std::string fixture = kSource + "/tests/data/gp_mppi_rm_mu1_1s.mcap";
  const std::string cut = (dir / "cut.mcap").string();
  {
    std::ifstream in(fixture, std::ios::binary);
    std::string bytes((std::istreambuf_iterator<char>(in)), {});
    // Cut in the last chunk: the summary gone, the chunks before it whole (the fixture has two).
    std::ofstream(cut, std::ios::binary) << bytes.substr(0, bytes.size() * 9 / 10);
  }
  Process play({kGpmppi, "play", cut, "--rate", "4", "--domain", "176"}, cut + ".log");
  const int status = play.wait(std::chrono::seconds(120));
  EXPECT_TRUE(WIFEXITED(status) && WEXITSTATUS(status) == 0) << status << play.log();
  EXPECT_NE(play.log().find("has no summary"), std::string::npos) << play.log();
  EXPECT_EQ(play.log().find("published 0 messages"), std::string::npos) << play.log();
  EXPECT_NE(play.log().find("published "), std::string::npos) << play.log();
  // Looping over nothing (every message before the offset) ends instead of spinning.
  Process loop({kGpmppi, "play", cut, "--loop", "--start-offset", "1000", "--domain", "176"},
               cut + ".loop.log");
  const int loop_status = loop.wait(std::chrono::seconds(120));
  EXPECT_TRUE(WIFEXITED(loop_status) && WEXITSTATUS(loop_status) == 0) << loop.log();
  EXPECT_NE(loop.log().find("nothing to publish"), std::string::npos) << loop.log();
  fs::remove_all(dir);
}

}  // namespace
}  // namespace gpmppi
