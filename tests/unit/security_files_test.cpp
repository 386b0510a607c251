// The grants `gpmppi security init` signs, from launch files (docs/security.md): a process entry
// may publish what its components publish, under their remaps, and nothing else.
#include <gtest/gtest.h>

#include <algorithm>

#include "runtime/component/registry.hpp"
#include "runtime/dds/security.hpp"
#include "runtime/launch/keystore.hpp"
#include "runtime/launch/launch_file.hpp"

namespace gpmppi::runtime {
namespace {

const Grant& grant_of(const std::vector<Grant>& grants, const std::string& enclave) {
  const auto it = std::find_if(grants.begin(), grants.end(),
                               [&](const Grant& g) { return g.enclave == enclave; });
  if (it == grants.end()) throw std::runtime_error("no grant for " + enclave);
  return *it;
}

bool has(const std::vector<std::string>& topics, const std::string& topic) {
  return std::find(topics.begin(), topics.end(), topic) != topics.end();
}

std::vector<Grant> grants(const std::string& text) {
  return grants_of({parse_launch_file(text, "f.yaml", component_registry())}, component_registry());
}

TEST(SecurityFiles, OnlyThePlannersProcessPublishesCmdVelAndOnlyTheSimsOdometry) {
  const auto g = grants(
      "processes:\n"
      "  - {name: nav, components: [{type: costmap}, {type: planner}]}\n"
      "  - {name: sim, components: [{type: sim, params: {world: " GPMPPI_SOURCE_DIR
      "/launch_cfg/worlds/maze1.yaml, start: [0, 0, 0], goal: [1, 0, 0]}}]}\n");
  const Grant& nav = grant_of(g, "/gpmppi/nav");
  const Grant& sim = grant_of(g, "/gpmppi/sim");
  EXPECT_TRUE(has(nav.publish, "rt/cmd_vel"));
  EXPECT_FALSE(has(nav.publish, "rt/gpmppi/odom"));
  EXPECT_TRUE(has(nav.subscribe, "rt/gpmppi/odom"));
  EXPECT_TRUE(has(sim.publish, "rt/gpmppi/odom"));
  EXPECT_FALSE(has(sim.publish, "rt/cmd_vel"));
  EXPECT_TRUE(has(sim.subscribe, "rt/cmd_vel"));
  const Grant& composed = grant_of(g, kComposedEnclave);
  EXPECT_TRUE(has(composed.publish, "rt/cmd_vel") && has(composed.publish, "rt/gpmppi/odom"));
  EXPECT_TRUE(grant_of(g, kObserverEnclave).publish.empty());
  EXPECT_TRUE(grant_of(g, kLauncherEnclave).publish.empty());
  EXPECT_TRUE(has(grant_of(g, kTeleopEnclave).publish, "rt/cmd_vel"));
}

TEST(SecurityFiles, ARemapMovesTheGrant) {
  const auto g = grants(
      "processes:\n"
      "  - {name: nav, components: [{type: planner, remap: {cmd_vel: /cmd_vel_nav}}]}\n");
  const Grant& nav = grant_of(g, "/gpmppi/nav");
  EXPECT_TRUE(has(nav.publish, "rt/cmd_vel_nav"));
  EXPECT_FALSE(has(nav.publish, "rt/cmd_vel"));
}

TEST(SecurityFiles, PermissionsNameTheSubjectAndDenyTheRest) {
  const std::string xml = permissions_xml({"/gpmppi/nav", {"rt/a<b"}, {}}, 0, 232,
                                          "2026-01-01T00:00:00", "2036-01-01T00:00:00");
  EXPECT_NE(xml.find("<subject_name>CN=/gpmppi/nav</subject_name>"), std::string::npos);
  EXPECT_NE(xml.find("<topic>rt/a&lt;b</topic>"), std::string::npos);
  EXPECT_EQ(xml.find("<subscribe>"), std::string::npos);
  EXPECT_NE(xml.find("<default>DENY</default>"), std::string::npos);
  EXPECT_NE(governance_xml().find("<allow_unauthenticated_participants>false"), std::string::npos);
}

}  // namespace
}  // namespace gpmppi::runtime
