// The recorder component over DDS in one process: every published message is in the file, with
// its stamp as publish time and the bytes that decode to what was published; and the npm packages
// Foxglove reads MCAP with (@mcap/core with CRC checks on, @foxglove/omgidl-serialization and
// @foxglove/rosmsg2-serialization with the schema stored in the file) decode the same field
// values, the stack's types and the ROS 2 ones alike: the cloud as a PointCloud2 with its sensor
// pose on /tf, and the base on /tf (docs/ros2.md, Recordings).
#include <gtest/gtest.h>
#include <unistd.h>

#include <cmath>
#include <cstdio>
#include <cstring>
#include <filesystem>
#include <nlohmann/json.hpp>
#include <set>
#include <thread>

#include "mcap/reader.hpp"
#include "recording/record_types.hpp"
#include "recording/recorder_component.hpp"
#include "runtime/dds/message_types.hpp"
#include "runtime/dds/writer.hpp"

namespace gpmppi::recording {
namespace {

namespace rt = gpmppi::runtime;
using namespace std::chrono_literals;

constexpr int kOdom = 5, kClouds = 3, kTwists = 4;
// Each odometry has its base on /tf, each cloud its sensor pose.
constexpr int kMessages = 2 * kOdom + 2 * kClouds + kTwists;
constexpr int kWithoutRos2Types = kOdom + 2 * kClouds + kTwists;
// The clouds' sensor pose: 10, 20, 0.5 m, level, facing +x.
constexpr float kSensorX = 10, kSensorY = 20, kSensorZ = 0.5f;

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
  void record(double max_size_mb = 0, bool ros2_types = true) {
    RecorderComponent::Params p;
    p.output = path;
    p.max_size_mb = max_size_mb;
    p.ros2_types = ros2_types;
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
        m.sensor_pose().x(kSensorX);
        m.sensor_pose().y(kSensorY);
        m.sensor_pose().z(kSensorZ);
        m.sensor_pose().qw(1);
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
      if (n == static_cast<std::uint64_t>(ros2_types ? kMessages : kWithoutRos2Types)) break;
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
      auto msg = std::make_unique<sensor_msgs::msg::PointCloud2>();
      ASSERT_TRUE(rt::from_cdr(m.data, m.size, *msg, payload));
      EXPECT_EQ(msg->width(), 100u);
      EXPECT_EQ(msg->header().frame_id(), kSensorFrame);
      EXPECT_EQ(msg->header().stamp().sec(), 200 + i);
      ASSERT_EQ(msg->data().size(), 1600u);
      float p[4];
      std::memcpy(p, msg->data().data() + 16 * 99, sizeof p);
      EXPECT_EQ(p[0], point_x(i, 99));  // as the sensor measured it
      EXPECT_EQ(p[1], 1.0f);
      EXPECT_EQ(p[2], -1.0f);
      EXPECT_EQ(p[3], 0.5f);
    } else if (ch.topic == "/tf") {
      auto msg = std::make_unique<tf2_msgs::msg::TFMessage>();
      ASSERT_TRUE(rt::from_cdr(m.data, m.size, *msg, payload));
      ASSERT_EQ(msg->transforms().size(), 1u);
      const auto& t = msg->transforms()[0];
      EXPECT_EQ(t.header().frame_id(), "odom");
      const int k = counts[t.child_frame_id()]++;
      if (t.child_frame_id() == "base_link") {
        EXPECT_EQ(t.transform().translation().x(), odom_x(k));
        EXPECT_DOUBLE_EQ(t.transform().rotation().z(), std::sin(0.25));
      } else {
        EXPECT_EQ(t.child_frame_id(), kSensorFrame);
        EXPECT_EQ(t.header().stamp().sec(), 200 + k);
        EXPECT_EQ(t.transform().translation().x(), kSensorX);
        EXPECT_EQ(t.transform().translation().z(), kSensorZ);
        EXPECT_EQ(t.transform().rotation().w(), 1.0);
      }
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
  EXPECT_EQ(counts["/tf"], kOdom + kClouds);
  EXPECT_EQ(counts["base_link"], kOdom);
  EXPECT_EQ(counts[kSensorFrame], kClouds);
  std::map<std::string, std::string> encodings;
  for (const auto& [id, s] : r.schemas()) encodings[s.name] = s.encoding;
  EXPECT_EQ(encodings,
            (std::map<std::string, std::string>{{"gpmppi_msgs::msg::Odometry", "omgidl"},
                                                {"geometry_msgs::msg::Twist", "omgidl"},
                                                {"tf2_msgs/msg/TFMessage", "ros2msg"},
                                                {"sensor_msgs/msg/PointCloud2", "ros2msg"}}));
}

// The player's way back from what the recorder wrote gives the cloud bit for bit.
TEST(RecordTypes, ACloudComesBackBitForBit) {
  auto cloud = std::make_unique<gpmppi_msgs::msg::PointCloud>();
  cloud->stamp().sec(7);
  cloud->stamp().nanosec(33'333'333);
  cloud->seq(42);
  cloud->count(1000);
  cloud->sensor_pose().x(1.0f / 3);
  cloud->sensor_pose().y(-2.7182817f);
  cloud->sensor_pose().z(0.385f);
  cloud->sensor_pose().qz(std::sin(0.35f));
  cloud->sensor_pose().qw(std::cos(0.35f));
  for (std::size_t k = 0; k < 1000; ++k) {
    auto& p = cloud->points()[k];
    p.x(std::sqrt(static_cast<float>(k)) / 7);
    p.y(-static_cast<float>(k) / 3);
    p.z(k % 2 ? NAN : 1e-30f);
    p.intensity(static_cast<float>(k % 255));
  }
  sensor_msgs::msg::PointCloud2 points;
  geometry_msgs::msg::TransformStamped pose;
  to_record(*cloud, "odom", points, pose);
  auto back = std::make_unique<gpmppi_msgs::msg::PointCloud>();
  ASSERT_TRUE(from_record(points, pose, 42, *back));
  eprosima::fastrtps::rtps::SerializedPayload_t a, b;
  ASSERT_TRUE(rt::to_cdr(*cloud, a));
  ASSERT_TRUE(rt::to_cdr(*back, b));
  ASSERT_EQ(a.length, b.length);
  EXPECT_EQ(std::memcmp(a.data, b.data, a.length), 0);
  points.fields()[3].name("rgb");  // not a cloud the recorder wrote
  EXPECT_FALSE(from_record(points, pose, 42, *back));
}

TEST_F(Recorder, WithoutRos2TypesOnlyTheTopicsAndTheSensorPosesAreRecorded) {
  record(0, false);
  mcap::Reader r(path);
  std::set<std::string> topics;
  for (const auto& [id, ch] : r.channels()) topics.insert(ch.topic);
  EXPECT_EQ(topics, (std::set<std::string>{"/gpmppi/odom", "/gpmppi/points", "/tf", "/cmd_vel"}));
  EXPECT_EQ(r.statistics().message_count, static_cast<std::uint64_t>(kWithoutRos2Types));
}

TEST_F(Recorder, SplitsBySizeAndEveryPartIsAWholeFile) {
  record(0.004);  // a cloud is 1.7 kB: one or two in each part
  ASSERT_GE(files.size(), 2u);
  std::uint64_t messages = 0;
  for (const std::string& f : files) {
    mcap::Reader r(f);
    EXPECT_TRUE(r.indexed()) << f;
    EXPECT_EQ(r.channels().size(), 4u) << f;  // each part stands alone
    messages += r.statistics().message_count;
    if (f != path) std::filesystem::remove(f);
  }
  EXPECT_EQ(messages, static_cast<std::uint64_t>(kMessages));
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
      EXPECT_EQ(j["schemas"]["/gpmppi/points"], "sensor_msgs/msg/PointCloud2");
      EXPECT_EQ(j["schemas"]["/tf"], "tf2_msgs/msg/TFMessage");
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
    } else if (topic == "/tf") {
      const auto& t = m["transforms"][0];
      const std::string child = t["child_frame_id"];
      const int k = counts[child]++;
      EXPECT_EQ(t["transform"]["translation"]["x"].get<float>(),
                child == "base_link" ? odom_x(k) : kSensorX);
    } else if (topic == "/gpmppi/points") {
      EXPECT_EQ(m["width"].get<int>(), 100);
      EXPECT_EQ(m["header"]["frame_id"], kSensorFrame);
      EXPECT_EQ(m["fields"][3]["name"], "intensity");
      // The first point's x, little-endian float32 from the first four bytes.
      std::uint8_t bytes[4];
      for (int b = 0; b < 4; ++b) bytes[b] = m["data"][b].get<std::uint8_t>();
      float x;
      std::memcpy(&x, bytes, 4);
      EXPECT_EQ(x, point_x(i, 0));
    } else {
      EXPECT_EQ(m["linear"]["x"].get<double>(), twist_v(i));
      EXPECT_EQ(m["angular"]["z"].get<double>(), -twist_v(i));
    }
  }
  EXPECT_TRUE(summary);
  EXPECT_EQ(counts["/gpmppi/odom"], kOdom);
  EXPECT_EQ(counts["/gpmppi/points"], kClouds);
  EXPECT_EQ(counts["/cmd_vel"], kTwists);
  EXPECT_EQ(counts["/tf"], kOdom + kClouds);
  EXPECT_EQ(counts["base_link"], kOdom);
  EXPECT_EQ(counts[kSensorFrame], kClouds);
}

}  // namespace
}  // namespace gpmppi::recording
