// DDS-Security (docs/security.md) against a participant on the same host: one without an identity
// neither sees the secure stack's topics nor moves its robot (the run is byte for byte the run
// without it), and one with an identity but no grant for rt/cmd_vel cannot publish it, while the
// keystore's teleop identity can.
#include <gtest/gtest.h>

#include <atomic>
#include <fastdds/dds/domain/DomainParticipantListener.hpp>
#include <filesystem>
#include <fstream>
#include <mutex>
#include <thread>

#include "process.hpp"
#include "runtime/dds/reader.hpp"
#include "runtime/dds/writer.hpp"
#include "runtime/launch/keystore.hpp"

namespace gpmppi {
namespace {

namespace fs = std::filesystem;
namespace rt = gpmppi::runtime;
using geometry_msgs::msg::Twist;
using testing::Process;
using namespace std::chrono_literals;

const std::string kGpmppi = GPMPPI_BIN;
const std::string kWorld = std::string(GPMPPI_SOURCE_DIR) + "/launch_cfg/worlds/maze1.yaml";

class Security : public ::testing::Test {
 protected:
  void SetUp() override {
    dir_ = testing::test_dir("gpmppi_security");
    keystore_ = dir_ / "keys";
    plain_ = write_launch("plain.yaml", false);
    secure_ = write_launch("secure.yaml", true);
    Process init({kGpmppi, "security", "init", keystore_.string(), "--launch", secure_.string()},
                 (dir_ / "init.log").string());
    const int status = init.wait(60s);
    ASSERT_TRUE(WIFEXITED(status) && WEXITSTATUS(status) == 0) << init.log();
  }
  void TearDown() override { fs::remove_all(dir_); }

  // MU1 with GP-MPPI RM, split in five processes, in lockstep; its odometry in <name>.mcap.
  fs::path write_launch(const std::string& name, bool secure) {
    const fs::path file = dir_ / name;
    std::ofstream out(file);
    if (secure) out << "security: {keystore: keys}\n";
    out << "mode: lockstep\nprocesses:\n"
        << "  - name: nav\n    components:\n"
        << "      - {type: costmap, params: {resolution: 0.05, size_cells: 200}}\n"
        << "      - {type: planner, params: {controller: gp_mppi_rm}}\n"
        << "  - name: perception\n    components:\n"
        << "      - {type: perception, params: {inducing_points: 400, mode: fixed}}\n"
        << "  - name: sim\n    components:\n"
        << "      - type: sim\n        params:\n"
        << "          world: " << kWorld << "\n"
        << "          start: [-5, -8, 60deg]\n          goal: [4, 4, 45deg]\n"
        << "          time_limit: 120\n          stuck_time: 30\n"
        << "          exit_on_end: true\n"
        << "  - name: recorder\n    components:\n"
        << "      - {type: recorder, params: {topics: /gpmppi/odom, output: "
        << (dir_ / (file.stem().string() + ".mcap")).string() << "}}\n";
    return file;
  }

  rt::RuntimeOptions participant(int domain, const std::string& enclave) const {
    rt::RuntimeOptions o;
    o.domain_id = domain;
    o.name = "security_test" + enclave;
    if (!enclave.empty()) o.security = {keystore_.string(), enclave};
    return o;
  }

  fs::path dir_, keystore_, plain_, secure_;
};

TEST_F(Security, AnUnauthenticatedParticipantNeitherSeesTheTopicsNorMovesTheRobot) {
  constexpr int kDomain = 184;
  const std::string domain = std::to_string(kDomain);
  {
    Process plain({kGpmppi, "launch", plain_.string(), "--domain", domain},
                  (dir_ / "plain.log").string());
    const int status = plain.wait(300s);
    ASSERT_TRUE(WIFEXITED(status) && WEXITSTATUS(status) == 0) << plain.log();
  }
  // What any participant can read of the stack's: its participants' user_data, sent in the clear.
  struct Announced : eprosima::fastdds::dds::DomainParticipantListener {
    void on_participant_discovery(
        eprosima::fastdds::dds::DomainParticipant*,
        eprosima::fastrtps::rtps::ParticipantDiscoveryInfo&& info) override {
      std::lock_guard lock(mutex);
      text += std::string(info.info.m_userData.begin(), info.info.m_userData.end()) + "\n";
    }
    std::mutex mutex;
    std::string text;
  } announced;
  rt::RuntimeOptions stranger_options = participant(kDomain, "");
  stranger_options.listener = &announced;
  rt::Runtime stranger(stranger_options);
  rt::Writer<Twist> spin(stranger, rt::topics::kCmdVel);
  rt::Reader<gpmppi_msgs::msg::Odometry> odom(stranger, rt::topics::kOdom);
  std::atomic<bool> done{false};
  std::thread attacker([&] {
    Twist t;
    t.linear().x(-1.0);
    t.angular().z(3.0);
    while (!done) {
      spin.write(t);
      std::this_thread::sleep_for(10ms);  // 100 Hz, as the fault-injection pass did
    }
  });
  Process secure({kGpmppi, "launch", secure_.string(), "--domain", domain},
                 (dir_ / "secure.log").string());
  // A tool without an identity hears nothing, and says why instead of exiting 0 in silence.
  Process echo({kGpmppi, "topic", "echo", "/gpmppi/odom", "--duration", "5", "--domain", domain},
               (dir_ / "echo.log").string());
  const int echo_status = echo.wait(60s);
  EXPECT_TRUE(WIFEXITED(echo_status) && WEXITSTATUS(echo_status) == 1) << echo.log();
  EXPECT_NE(echo.log().find("no publisher matched"), std::string::npos) << echo.log();
  const int status = secure.wait(300s);
  done = true;
  attacker.join();
  ASSERT_TRUE(WIFEXITED(status) && WEXITSTATUS(status) == 0) << secure.log();
  int seen = odom.take([](const auto&, const rt::SampleMeta&) {});
  EXPECT_EQ(seen, 0) << "the stranger read odometry";
  EXPECT_EQ(odom.matched_writers(), 0);
  EXPECT_EQ(spin.matched_readers(), 0) << "the sim's cmd_vel reader matched the stranger";
  const std::string end = testing::episode_line(secure.log());
  EXPECT_EQ(end.rfind("sim: reached at", 0), 0u) << secure.log();
  {
    std::lock_guard lock(announced.mutex);
    EXPECT_NE(announced.text.find("gpmppi_stack=secured;"), std::string::npos) << announced.text;
    EXPECT_EQ(announced.text.find(" pid "), std::string::npos) << announced.text;
  }
  const std::string plain_run = testing::exported_trajectory(kGpmppi, dir_ / "plain.mcap");
  EXPECT_FALSE(plain_run.empty());
  EXPECT_TRUE(plain_run == testing::exported_trajectory(kGpmppi, dir_ / "secure.mcap"))
      << "the secure run's trajectory differs from the run without security or stranger";
}

TEST_F(Security, ABadCertificateExitsTwoBeforeAnythingStarts) {
  constexpr int kDomain = 180;
  const fs::path cert = keystore_ / "enclaves" / "gpmppi" / "nav" / "cert.pem";
  std::ofstream(cert) << "garbage\n";
  Process launch({kGpmppi, "launch", secure_.string(), "--domain", std::to_string(kDomain)},
                 (dir_ / "bad_cert.log").string());
  const int status = launch.wait(60s);
  EXPECT_TRUE(WIFEXITED(status) && WEXITSTATUS(status) == 2) << launch.log();
  EXPECT_NE(launch.log().find(cert.string() + " is no PEM certificate"), std::string::npos)
      << launch.log();
  EXPECT_EQ(launch.log().find("started"), std::string::npos) << launch.log();
}

TEST_F(Security, AnIdentityWithoutTheCmdVelGrantCannotPublishItAndTeleopCan) {
  constexpr int kDomain = 189;
  Process stack({kGpmppi, "launch", secure_.string(), "--domain", std::to_string(kDomain),
                 "--composed", "--mode", "realtime", "--duration", "60"},
                (dir_ / "composed.log").string());
  rt::Runtime observer(participant(kDomain, rt::kObserverEnclave));
  rt::Reader<gpmppi_msgs::msg::Odometry> odom(observer, rt::topics::kOdom);
  ASSERT_TRUE(testing::eventually(
      [&] { return odom.take([](const auto&, const rt::SampleMeta&) {}) > 0; }, 30s))
      << "the observer identity reads no odometry: " << stack.log();
  try {
    rt::Writer<Twist> cmd(observer, rt::topics::kCmdVel);
    ADD_FAILURE() << "the observer identity made a cmd_vel writer";
  } catch (const std::runtime_error& e) {
    EXPECT_NE(std::string(e.what()).find("not granted to enclave /gpmppi/observer"),
              std::string::npos)
        << e.what();
  }
  rt::Runtime teleop(participant(kDomain, rt::kTeleopEnclave));
  rt::Writer<Twist> joystick(teleop, rt::topics::kCmdVel);
  EXPECT_TRUE(joystick.wait_for_readers(1, 30s)) << "teleop's cmd_vel matched no reader";
  stack.signal(SIGINT);
  const int status = stack.wait(30s);
  EXPECT_TRUE(WIFEXITED(status) && WEXITSTATUS(status) == 0) << stack.log();
}

}  // namespace
}  // namespace gpmppi
