// Every component type, started, makes exactly the readers and writers its census counts (built on
// a participant-less runtime, never started): they are what a process's DDS-Security permissions
// grant (docs/security.md), and a topic missing from them is a writer Fast DDS refuses under
// security. A writer made later on the component's thread must be declared where it is built.
#include <fnmatch.h>
#include <gtest/gtest.h>
#include <unistd.h>

#include <filesystem>
#include <string>
#include <thread>

#include "runtime/component/registry.hpp"
#include "runtime/launch/container.hpp"

namespace gpmppi::runtime {
namespace {

const char* kind_name(Endpoint::Kind k) {
  return k == Endpoint::kPublish ? "publish" : "subscribe";
}

bool declared(const Endpoints& declared, const Endpoint& made) {
  for (const Endpoint& d : declared) {
    if (d.kind == made.kind && fnmatch(d.topic.c_str(), made.topic.c_str(), 0) == 0) return true;
  }
  return false;
}

// The params a type needs to be built here: a world that loads, a recording under /tmp.
YAML::Node params_of(const std::string& type, const std::string& output) {
  if (type == "sim") {
    return YAML::Load(std::string("{world: ") + GPMPPI_SOURCE_DIR +
                      "/launch_cfg/worlds/maze1.yaml, start: [0, 0, 0], goal: [5, 0, 0]}");
  }
  if (type == "recorder") return YAML::Load("{output: " + output + "}");
  return YAML::Node(YAML::NodeType::Map);
}

TEST(Endpoints, WhatAComponentMakesRunningIsWhatItsCensusCounts) {
  const Registry& registry = component_registry();
  const std::string output = "/tmp/gpmppi_endpoints_test_" + std::to_string(getpid()) + ".mcap";
  // A remap must move the declared endpoint with it.
  const std::map<std::string, std::map<std::string, std::string>> remaps = {
      {"planner", {{"cmd_vel", "/cmd_vel_nav"}}},
      {"ros2_bridge", {{"points", "/velodyne_points"}}}};
  for (const std::string& type : registry.types()) {
    SCOPED_TRACE(type);
    const ComponentFactory* f = registry.find(type);
    RuntimeOptions o;
    o.domain_id = 183;
    o.name = "endpoints_" + type;
    Runtime runtime(o);
    ComponentEntry entry;
    entry.type = type;
    entry.params = params_of(type, output);
    if (auto it = remaps.find(type); it != remaps.end()) entry.remap = it->second;
    ASSERT_TRUE(f->check(entry.params, "").empty());
    {
      // Started: some writers are made by the worker (the lockstep start, docs/design.md).
      Container container(runtime, Mode::kRealtime, "test", "", {entry}, registry);
      container.start();
      std::this_thread::sleep_for(std::chrono::milliseconds(100));
      container.stop();
    }
    const Endpoints want = f->endpoints(entry.params, entry.remap, "", Mode::kRealtime);
    const Endpoints made = runtime.endpoints();
    EXPECT_FALSE(made.empty());
    for (const Endpoint& e : made) {
      EXPECT_TRUE(declared(want, e))
          << kind_name(e.kind) << " " << e.topic << " is not counted by its census";
    }
    // And nothing declared that it does not make (patterns aside).
    for (const Endpoint& d : want) {
      if (d.topic.find('*') != std::string::npos) continue;
      const bool made_it = std::any_of(made.begin(), made.end(), [&](const Endpoint& e) {
        return e.kind == d.kind && e.topic == d.topic;
      });
      EXPECT_TRUE(made_it) << kind_name(d.kind) << " " << d.topic << " is counted, not made";
    }
  }
  std::filesystem::remove(output);
}

}  // namespace
}  // namespace gpmppi::runtime
