#pragma once
// Two hosts on this machine for system tests: two network namespaces named after the test's
// process, 10.231.0.1 (robot) and 10.231.0.2 (nav) on the ends of a veth pair, gone with the
// test. Needs root and iproute2's ip netns; a test without them is skipped, saying so.

#include <gtest/gtest.h>
#include <unistd.h>

#include <cstdlib>
#include <string>
#include <vector>

namespace gpmppi::testing {

inline bool sh(const std::string& command) { return std::system(command.c_str()) == 0; }

class TwoHosts : public ::testing::Test {
 public:
  // command (a program and its arguments, as a shell reads them) on host ns, with a /dev/shm of
  // its own (or this machine's: two processes of one host share theirs, and Fast DDS uses it
  // between them). Each step execs the next, so the process id is the program's.
  static std::vector<std::string> in(const std::string& ns, const std::string& command,
                                     bool own_shm = true) {
    if (!own_shm) return {"/bin/sh", "-c", "exec ip netns exec " + ns + " " + command};
    return {"/bin/sh", "-c",
            "exec ip netns exec " + ns + " unshare -m /bin/sh -c 'mount -t tmpfs tmpfs /dev/shm" +
                " && exec " + command + "'"};
  }

 protected:
  void SetUp() override {
    if (geteuid() != 0 || !sh("ip netns list > /dev/null 2>&1")) {
      GTEST_SKIP() << "needs root and iproute2's ip netns to make two hosts";
    }
    const std::string id = std::to_string(getpid() % 100000);
    robot_ = "gpmppi_robot_" + id;
    nav_ = "gpmppi_nav_" + id;
    const std::string a = "gpv" + id + "a", b = "gpv" + id + "b";
    made_ = sh("ip netns add " + robot_) && sh("ip netns add " + nav_);
    ASSERT_TRUE(
        made_ && sh("ip link add " + a + " type veth peer name " + b) &&
        sh("ip link set " + a + " netns " + robot_) && sh("ip link set " + b + " netns " + nav_) &&
        sh("ip -n " + robot_ + " addr add 10.231.0.1/24 dev " + a) &&
        sh("ip -n " + nav_ + " addr add 10.231.0.2/24 dev " + b) &&
        sh("ip -n " + robot_ + " link set " + a + " up") &&
        sh("ip -n " + nav_ + " link set " + b + " up") &&
        sh("ip -n " + robot_ + " link set lo up") && sh("ip -n " + nav_ + " link set lo up"))
        << "could not make the two hosts";
  }
  void TearDown() override {
    if (!robot_.empty()) sh("ip netns del " + robot_ + " 2>/dev/null");
    if (!nav_.empty()) sh("ip netns del " + nav_ + " 2>/dev/null");
  }
  std::string robot_, nav_;
  bool made_ = false;
};

}  // namespace gpmppi::testing
