// The recorder component over DDS in one process: every published message is in the file, with
// its stamp as publish time and the bytes that decode to what was published; and the npm packages
// Foxglove reads MCAP with (@mcap/core with CRC checks on, @foxglove/omgidl-serialization with the
// schema stored in the file) decode the same field values.
#include <gtest/gtest.h>
#include <unistd.h>

#include <cstdio>
#include <filesystem>
#include <nlohmann/json.hpp>
#include <thread>

#include "mcap/reader.hpp"
#include "recording/recorder_component.hpp"
#include "runtime/message_types.hpp"
#include "runtime/writer.hpp"

namespace gpmppi::recording {
namespace {

namespace rt = gpmppi::runtime;
using namespace std::chrono_literals;

constexpr int kOdom = 5, kClouds = 3, kTwists = 4;

float odom_x(int i) { return 0.25f * static_cast<float>(i) - 1.0f / 3.0f; }
float point_x(int c, int k) { return static_cast<float>(c) + 0.001f * static_cast<float>(k); }
double twist_v(int i) { return 0.1 * i + 1.0 / 7.0; }

struct Recorder : ::testing::Test {
  Recorder()
      : runtime([] {
          rt::RuntimeOptions o;
          o.domain_id = 164;
          o.name = "recorder_test";
          return o;
        }()),
        path((std::filesystem::temp_directory_path() /
              ("gpmppi_recorder_" + std::to_string(::getpid()) + ".mcap"))
                 .string()) {}
  ~Recorder() override { std::filesystem::remove(path); }

  // Publishes the messages, recorded by a recorder of these topics; returns when it has them all.
  void record(double max_size_mb = 0) {
    RecorderComponent::Params p;
    p.output = path;
    p.max_size_mb = max_size_mb;
    p.topics = "/gpmppi/odom /gpmppi/points rt/cmd_vel";
    ASSERT_TRUE(p.validate().empty());
    rt::Context context{runtime, rt::Mode::kRealtime, "test", ""};
    RecorderComponent recorder(context, p);
    recorder.start();
    rt::Writer<gpmppi_msgs::msg::Odometry> odom(runtime, rt::topics::kOdom);
    rt::Writer<gpmppi_msgs::msg::PointCloud> points(runtime, rt::topics::kPoints);
    rt::Writer<geometry_msgs::msg::Twist> twist(runtime, rt::topics::kCmdVel);
    ASSERT_TRUE(odom.wait_for_readers(1, 10s) && points.wait_for_readers(1, 10s) &&
                twist.wait_for_readers(1, 10s));
    for (int i = 0; i < kOdom; ++i) {
      odom.publish([&](gpmppi_msgs::msg::Odometry& m) {
        m.stamp().sec(100 + i);
        m.stamp().nanosec(5);
        m.x(odom_x(i));
        m.y(-odom_x(i));
        m.yaw(0.5f);
        m.linear_velocity(0);
        m.angular_velocity(0);
      });
      std::this_thread::sleep_for(5ms);  // within the readers' history depth
    }
    for (int c = 0; c < kClouds; ++c) {
      points.publish([&](gpmppi_msgs::msg::PointCloud& m) {
        m.stamp().sec(200 + c);
        m.stamp().nanosec(0);
        m.seq(static_cast<std::uint32_t>(c));
        m.count(100);
        for (int k = 0; k < 100; ++k) {
          m.points()[static_cast<std::size_t>(k)].x(point_x(c, k));
          m.points()[static_cast<std::size_t>(k)].y(1);
          m.points()[static_cast<std::size_t>(k)].z(-1);
          m.points()[static_cast<std::size_t>(k)].intensity(0.5f);
        }
      });
      std::this_thread::sleep_for(5ms);
    }
    for (int i = 0; i < kTwists; ++i) {
      twist.publish([&](geometry_msgs::msg::Twist& m) {
        m.linear().x(twist_v(i));
        m.linear().y(0);
        m.linear().z(0);
        m.angular().x(0);
        m.angular().y(0);
        m.angular().z(-twist_v(i));
      });
      std::this_thread::sleep_for(5ms);
    }
    for (int i = 0; i < 200; ++i) {  // until the recorder has taken them all (at most 20 s)
      std::uint64_t n = 0;
      for (const auto& t : recorder.status().topics) n += t.messages;
      if (n == kOdom + kClouds + kTwists) break;
      std::this_thread::sleep_for(100ms);
    }
    recorder.stop();
    files = recorder.status().files;
  }

  rt::Runtime runtime;
  std::string path;
  std::vector<std::string> files;
};

TEST_F(Recorder, EveryMessageIsRecordedAndDecodesToWhatWasPublished) {
  record();
  mcap::Reader r(path);
  ASSERT_TRUE(r.indexed()) << r.recovery_note();
  std::map<std::string, int> counts;
  r.read({}, [&](const mcap::Channel& ch, const mcap::MessageView& m) {
    const int i = counts[ch.topic]++;
    eprosima::fastrtps::rtps::SerializedPayload_t payload;
    if (ch.topic == "/gpmppi/odom") {
      auto msg = std::make_unique<gpmppi_msgs::msg::Odometry>();
      ASSERT_TRUE(rt::from_cdr(m.data, m.size, *msg, payload));
      EXPECT_EQ(msg->x(), odom_x(i));
      EXPECT_EQ(m.publish_time, (100ull + static_cast<unsigned>(i)) * 1'000'000'000ull + 5);
    } else if (ch.topic == "/gpmppi/points") {
      auto msg = std::make_unique<gpmppi_msgs::msg::PointCloud>();
      ASSERT_TRUE(rt::from_cdr(m.data, m.size, *msg, payload));
      EXPECT_EQ(msg->count(), 100u);
      EXPECT_EQ(msg->points()[99].x(), point_x(i, 99));
    } else {
      EXPECT_EQ(ch.topic, "/cmd_vel");
      auto msg = std::make_unique<geometry_msgs::msg::Twist>();
      ASSERT_TRUE(rt::from_cdr(m.data, m.size, *msg, payload));
      EXPECT_EQ(msg->linear().x(), twist_v(i));
    }
  });
  EXPECT_EQ(counts["/gpmppi/odom"], kOdom);
  EXPECT_EQ(counts["/gpmppi/points"], kClouds);
  EXPECT_EQ(counts["/cmd_vel"], kTwists);
  EXPECT_EQ(r.schemas().size(), 3u);
  for (const auto& [id, s] : r.schemas()) {
    EXPECT_EQ(s.encoding, "omgidl");
    EXPECT_NE(s.data.find("struct"), std::string::npos) << s.name;
  }
}

TEST_F(Recorder, SplitsBySizeAndEveryPartIsAWholeFile) {
  record(1.5);  // a cloud is 1 MB before compression: one or two in each part
  ASSERT_GE(files.size(), 2u);
  std::uint64_t messages = 0;
  for (const std::string& f : files) {
    mcap::Reader r(f);
    EXPECT_TRUE(r.indexed()) << f;
    EXPECT_EQ(r.channels().size(), 3u) << f;  // each part stands alone
    messages += r.statistics().message_count;
    if (f != path) std::filesystem::remove(f);
  }
  EXPECT_EQ(messages, static_cast<std::uint64_t>(kOdom + kClouds + kTwists));
  EXPECT_NE(files[1].find("_001.mcap"), std::string::npos) << files[1];
}

TEST_F(Recorder, FoxgloveLibrariesDecodeTheSameValues) {
  const std::string check = std::string(GPMPPI_SOURCE_DIR) + "/tools/foxglove_check";
  if (!std::filesystem::exists(check + "/node_modules/@mcap/core") ||
      std::system("node --version > /dev/null 2>&1") != 0) {
    GTEST_SKIP() << "node or " << check << "/node_modules is missing (tools/setup installs them)";
  }
  record();
  const std::string command = "node " + check + "/check_recording.mjs " + path + " --max-array 100";
  std::FILE* pipe = ::popen(command.c_str(), "r");
  ASSERT_NE(pipe, nullptr);
  std::string out;
  char buffer[65536];
  for (std::size_t n; (n = std::fread(buffer, 1, sizeof buffer, pipe)) > 0;) out.append(buffer, n);
  ASSERT_EQ(::pclose(pipe), 0) << out;
  std::map<std::string, int> counts;
  std::istringstream lines(out);
  bool summary = false;
  for (std::string line; std::getline(lines, line);) {
    const auto j = nlohmann::json::parse(line);
    if (j.contains("summary")) {
      summary = true;
      continue;
    }
    const std::string topic = j["topic"];
    const int i = counts[topic]++;
    const auto& m = j["message"];
    if (topic == "/gpmppi/odom") {
      EXPECT_EQ(m["x"].get<float>(), odom_x(i));
      EXPECT_EQ(m["stamp"]["sec"].get<int>(), 100 + i);
      EXPECT_EQ(j["publish_time"].get<std::string>(),
                std::to_string((100ull + static_cast<unsigned>(i)) * 1'000'000'000ull + 5));
    } else if (topic == "/gpmppi/points") {
      EXPECT_EQ(m["count"].get<int>(), 100);
      EXPECT_EQ(m["points"][99]["x"].get<float>(), point_x(i, 99));
      EXPECT_EQ(m["points"][3]["intensity"].get<float>(), 0.5f);
    } else {
      EXPECT_EQ(m["linear"]["x"].get<double>(), twist_v(i));
      EXPECT_EQ(m["angular"]["z"].get<double>(), -twist_v(i));
    }
  }
  EXPECT_TRUE(summary);
  EXPECT_EQ(counts["/gpmppi/odom"], kOdom);
  EXPECT_EQ(counts["/gpmppi/points"], kClouds);
  EXPECT_EQ(counts["/cmd_vel"], kTwists);
}

}  // namespace
}  // namespace gpmppi::recording
