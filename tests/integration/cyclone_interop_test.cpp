// Interop: a Cyclone DDS subscriber (C API, idlc on our own IDL) on loopback receives our
// PointCloud and our rt/cmd_vel Twist with their values intact.
#include <gtest/gtest.h>

#include <cstdlib>

#include "process.hpp"
#include "runtime/dds/writer.hpp"

namespace gpmppi {
namespace {

using namespace std::chrono_literals;

// Cyclone on loopback only, unicast discovery (lo has no multicast), deep buffers for 1 MiB
// samples.
constexpr const char* kCycloneConfig =
    "<CycloneDDS><Domain id=\"any\"><General><Interfaces><NetworkInterface address=\"127.0.0.1\"/>"
    "</Interfaces><AllowMulticast>false</AllowMulticast></General>"
    "<Internal><SocketReceiveBufferSize min=\"4MB\"/></Internal>"
    "<Discovery><ParticipantIndex>auto</ParticipantIndex>"
    "<MaxAutoParticipantIndex>31</MaxAutoParticipantIndex>"
    "<Peers><Peer address=\"127.0.0.1\"/></Peers></Discovery></Domain></CycloneDDS>";

TEST(CycloneInterop, CycloneSubscriberReadsOurPointCloudAndTwist) {
  constexpr int kDomain = 131;
  setenv("CYCLONEDDS_URI", kCycloneConfig, 1);
  const std::string log = (testing::test_dir("gpmppi_cyclone") / "subscriber.log").string();
  testing::Process subscriber({CYCLONE_SUBSCRIBER, std::to_string(kDomain)}, log);

  runtime::RuntimeOptions o;
  o.domain_id = kDomain;
  o.name = "interop_test";
  runtime::Runtime runtime(o);
  runtime::Writer<gpmppi_msgs::msg::PointCloud> points(runtime, runtime::topics::kPoints);
  runtime::Writer<geometry_msgs::msg::Twist> cmd(runtime, runtime::topics::kCmdVel);
  ASSERT_TRUE(points.wait_for_readers(1, 30s)) << subscriber.log();
  ASSERT_TRUE(cmd.wait_for_readers(1, 30s)) << subscriber.log();

  for (int i = 0; i < 200 && subscriber.running(); ++i) {
    points.publish([](gpmppi_msgs::msg::PointCloud& c) {
      c.stamp().sec(1234);
      c.stamp().nanosec(5678);
      c.seq(42);
      c.count(28800);
      c.sensor_pose().x(1.5f);
      c.sensor_pose().y(-2.25f);
      c.sensor_pose().z(0.385f);
      c.sensor_pose().qx(0);
      c.sensor_pose().qy(0);
      c.sensor_pose().qz(0);
      c.sensor_pose().qw(1);
      for (std::uint32_t k = 0; k < 28800; ++k) {
        c.points()[k].x(static_cast<float>(k) * 0.5f);
        c.points()[k].y(-static_cast<float>(k));
        c.points()[k].z(0.25f);
        c.points()[k].intensity(0.75f);
      }
    });
    geometry_msgs::msg::Twist twist;
    twist.linear().x(0.8);
    twist.angular().z(-1.25);
    cmd.write(twist);
    std::this_thread::sleep_for(100ms);
  }
  const int status = subscriber.wait();
  const std::string out = subscriber.log();
  ASSERT_TRUE(WIFEXITED(status) && WEXITSTATUS(status) == 0) << out;
  EXPECT_NE(out.find("cloud seq=42 count=28800 stamp=1234.5678 pose=1.5,-2.25,0.385,1 "
                     "p0=0,-0,0.25,0.75 p1=0.5,-1,0.25,0.75 p2=1,-2,0.25,0.75 last=14399.5"),
            std::string::npos)
      << out;
  EXPECT_NE(out.find("twist linear=0.8,0,0 angular=0,0,-1.25"), std::string::npos) << out;
}

}  // namespace
}  // namespace gpmppi
