#include "runtime/launch/launch_file.hpp"

#include <gtest/gtest.h>

#include <fstream>

namespace gpmppi::runtime {
namespace {

// A component type for the tests only, so that launch parsing is tested apart from real components.
class Probe : public Component {
 public:
  struct Params {
    double rate_hz = 1;
    template <class V>
    void visit(V& v) {
      v("rate_hz", rate_hz);
    }
    std::vector<std::string> validate() const {
      Violations v("probe");
      v.require(rate_hz > 0, "rate_hz", rate_hz, "> 0");
      return v.take();
    }
  };
  static ComponentPtr make(Context&, const Params&) { return make_component<Probe>(); }
  void start() override {}
  void stop() override {}
};

// A component with remappable topics.
class Edge : public Probe {
 public:
  static const TopicKeys& topics() {
    static const TopicKeys t{{"points", "/velodyne_points"}, {"odom", "/odom"}};
    return t;
  }
};

const Registry& registry() {
  static const Registry r = [] {
    Registry reg;
    reg.add<Probe>("probe", "test component");
    reg.add<Probe>("other", "test component");
    reg.add<Edge>("edge", "test component with topics");
    return reg;
  }();
  return r;
}

LaunchFile parse(const std::string& text) { return parse_launch_file(text, "f.yaml", registry()); }

// The one error line a text gives.
std::string error_of(const std::string& text) {
  try {
    parse(text);
  } catch (const LaunchError& e) {
    EXPECT_EQ(e.lines().size(), 1u) << e.what();
    return e.lines().empty() ? "" : e.lines().front();
  }
  ADD_FAILURE() << "no error for:\n" << text;
  return "";
}

TEST(LaunchFile, RemapsAComponentsTopicsAndNamesWhatCannotBeRemapped) {
  const std::string head = "processes:\n  - name: p\n    components:\n      - ";
  const LaunchFile f = parse(head + "{type: edge, remap: {points: /lidar/points}}\n");
  const ComponentEntry& e = f.processes[0].components[0];
  EXPECT_EQ(e.remap.at("points"), "/lidar/points");
  EXPECT_EQ(e.remap.count("odom"), 0u);
  EXPECT_EQ(topic_name(e.remap, "points", Edge::topics()), "rt/lidar/points");
  EXPECT_EQ(topic_name(e.remap, "odom", Edge::topics()), "rt/odom");

  EXPECT_EQ(error_of(head + "{type: edge, remap: {cloud: /x}}\n"),
            "f.yaml:4: processes[0].components[0].remap.cloud (cloud) must be one of edge's "
            "topics: points, odom");
  EXPECT_EQ(error_of(head + "{type: edge, remap: {points: lidar}}\n"),
            "f.yaml:4: processes[0].components[0].remap.points (lidar) must be an absolute ROS "
            "topic name such as /velodyne_points");
  EXPECT_EQ(error_of(head + "{type: probe, remap: {points: /x}}\n"),
            "f.yaml:4: processes[0].components[0].remap.points (points) must be absent: probe has "
            "no topics to remap");
}

TEST(LaunchFile, ParsesTheDesignShape) {
  const LaunchFile f = parse(R"(domain_id: 7
mode: lockstep
processes:
  - name: nav
    restart: always
    max_restarts: 2
    components:
      - {type: probe, params: {rate_hz: 3}}
      - {type: other}
  - name: sim
    components:
      - {type: probe, params: {}}
)");
  EXPECT_EQ(f.domain_id, 7);
  EXPECT_EQ(f.mode, Mode::kLockstep);
  ASSERT_EQ(f.processes.size(), 2u);
  EXPECT_EQ(f.processes[0].name, "nav");
  EXPECT_EQ(f.processes[0].restart, Restart::kAlways);
  EXPECT_EQ(f.processes[0].max_restarts, 2);
  ASSERT_EQ(f.processes[0].components.size(), 2u);
  EXPECT_EQ(f.processes[0].components[0].type, "probe");
  EXPECT_EQ(f.processes[0].components[0].params["rate_hz"].as<double>(), 3);
  EXPECT_EQ(f.processes[1].restart, Restart::kOnFailure);
  EXPECT_EQ(f.processes[1].max_restarts, 5);
}

TEST(LaunchFile, DefaultsToRealtimeOnDomainZero) {
  const LaunchFile f = parse("processes: [{name: a, components: [{type: probe}]}]");
  EXPECT_EQ(f.domain_id, 0);
  EXPECT_EQ(f.mode, Mode::kRealtime);
}

TEST(LaunchFile, BadYamlNamesFileAndLine) {
  EXPECT_EQ(error_of("processes: [\n  {name: a\n"),
            "f.yaml:3: not valid YAML: end of map flow not found");
}

TEST(LaunchFile, EveryRuleHasItsMessage) {
  EXPECT_EQ(error_of("- 1\n"), "f.yaml:1: the file must be a map with processes: [...]");
  EXPECT_EQ(error_of("domain_id: 0\n"), "f.yaml:1: processes () must be a non-empty list");
  EXPECT_EQ(error_of("processes: []\n"), "f.yaml:1: processes ([]) must be a non-empty list");
  EXPECT_EQ(error_of("domainid: 3\nprocesses: [{name: a, components: [{type: probe}]}]\n"),
            "f.yaml:1: domainid (3) must be one of the known keys: domain_id, mode, processes, "
            "security");
  EXPECT_EQ(error_of("security: keys\nprocesses: [{name: a, components: [{type: probe}]}]\n"),
            "f.yaml:1: security (keys) must be a map {keystore: <folder made by gpmppi security "
            "init>}");
  EXPECT_EQ(error_of("security: {keystore: k, store: 1}\nprocesses: [{name: a, components: [{type: "
                     "probe}]}]\n"),
            "f.yaml:1: security.store (1) must be one of the known keys: keystore");
  EXPECT_EQ(error_of("domain_id: 300\nprocesses: [{name: a, components: [{type: probe}]}]\n"),
            "f.yaml:1: domain_id (300) must be an integer in 0..232");
  EXPECT_EQ(error_of("mode: fast\nprocesses: [{name: a, components: [{type: probe}]}]\n"),
            "f.yaml:1: mode (fast) must be realtime or lockstep");
  EXPECT_EQ(error_of("processes:\n  - {name: a, colour: red, components: [{type: probe}]}\n"),
            "f.yaml:2: processes[0].colour (red) must be one of the known keys: components, "
            "max_restarts, name, restart");
  EXPECT_EQ(
      error_of("processes:\n  - {name: A!, components: [{type: probe}]}\n"),
      "f.yaml:2: processes[0].name (A!) must be a name of lower-case letters, digits, _ or -");
  EXPECT_EQ(error_of("processes:\n  - {name: a, components: [{type: probe}]}\n"
                     "  - {name: a, components: [{type: probe}]}\n"),
            "f.yaml:3: processes[1].name (a) must be unique");
  EXPECT_EQ(
      error_of("processes:\n  - {name: a, restart: sometimes, components: [{type: probe}]}\n"),
      "f.yaml:2: processes[0].restart (sometimes) must be never, on-failure or always");
  EXPECT_EQ(error_of("processes:\n  - {name: a, max_restarts: -1, components: [{type: probe}]}\n"),
            "f.yaml:2: processes[0].max_restarts (-1) must be an integer >= 0");
  EXPECT_EQ(error_of("processes:\n  - {name: a, components: []}\n"),
            "f.yaml:2: processes[0].components ([]) must be a non-empty list");
  EXPECT_EQ(error_of("processes:\n  - {name: a, components: [{type: probe, with: 1}]}\n"),
            "f.yaml:2: processes[0].components[0].with (1) must be one of the known keys: params, "
            "remap, type");
}

TEST(LaunchFile, UnknownComponentTypeListsTheKnownOnes) {
  EXPECT_EQ(error_of("processes:\n  - name: a\n    components:\n      - {type: planer}\n"),
            "f.yaml:4: processes[0].components[0].type (planer) must be a known component type: "
            "edge, other, probe");
}

TEST(LaunchFile, ParamErrorsCarryTheirLine) {
  EXPECT_EQ(error_of("processes:\n  - name: a\n    components:\n      - type: probe\n"
                     "        params:\n          rate_hz: -2\n"),
            "f.yaml:6: probe.rate_hz (-2) must be > 0");
  EXPECT_EQ(error_of("processes:\n  - name: a\n    components:\n      - type: probe\n"
                     "        params: {rate: 2}\n"),
            "f.yaml:5: probe.rate (2) must be one of the known parameters: rate_hz");
}

TEST(LaunchFile, ReportsEveryErrorAtOnce) {
  try {
    parse(
        "mode: x\nprocesses:\n  - {name: a, components: [{type: nope}, {type: probe, params: "
        "{rate_hz: 0}}]}\n");
    FAIL();
  } catch (const LaunchError& e) {
    EXPECT_EQ(e.lines().size(), 3u) << e.what();
  }
}

TEST(LaunchFile, MissingFileIsOneLine) {
  try {
    load_launch_file("/nonexistent/x.yaml", registry());
    FAIL();
  } catch (const LaunchError& e) {
    ASSERT_EQ(e.lines().size(), 1u);
    EXPECT_EQ(e.lines()[0], "/nonexistent/x.yaml: cannot open the launch file");
  }
}

}  // namespace
}  // namespace gpmppi::runtime
