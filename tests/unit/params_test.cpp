#include "runtime/component/params.hpp"

#include <gtest/gtest.h>

#include <cmath>

namespace gpmppi::runtime {
namespace {

struct Example {
  double rate_hz = 10;
  int points = 100;
  bool enabled = true;
  std::string name = "a";
  template <class V>
  void visit(V& v) {
    v("rate_hz", rate_hz, config::gt(0, "Hz"));
    v("points", points, config::in(1, 1000));
    v("enabled", enabled);
    v("name", name, config::choice({"a", "b"}));
  }
  std::vector<std::string> validate() const {
    Violations v("example");
    config::check_ranges(*this, v);
    return v.take();
  }
};

std::vector<ParamError> parse(const std::string& yaml, Example& out) {
  return parse_params(YAML::Load(yaml), "example", out);
}

TEST(Params, MissingKeysKeepDefaults) {
  Example e;
  EXPECT_TRUE(parse("{}", e).empty());
  EXPECT_EQ(e.rate_hz, 10);
  EXPECT_EQ(e.points, 100);
  Example n;
  EXPECT_TRUE(parse_params(YAML::Node(), "example", n).empty());
}

TEST(Params, ReadsEveryType) {
  Example e;
  EXPECT_TRUE(parse("{rate_hz: 2.5, points: 7, enabled: false, name: b}", e).empty());
  EXPECT_EQ(e.rate_hz, 2.5);
  EXPECT_EQ(e.points, 7);
  EXPECT_FALSE(e.enabled);
  EXPECT_EQ(e.name, "b");
}

TEST(Params, IllTypedValuesAreErrorsNamingFieldAndValue) {
  Example e;
  auto errors = parse("rate_hz: fast\npoints: 2.5\nenabled: maybe\nname: [1, 2]\n", e);
  ASSERT_EQ(errors.size(), 4u);
  EXPECT_EQ(errors[0].message, "example.rate_hz (fast) must be a finite number");
  EXPECT_EQ(errors[0].line, 1);
  EXPECT_EQ(errors[1].message, "example.points (2.5) must be an integer");
  EXPECT_EQ(errors[1].line, 2);
  EXPECT_EQ(errors[2].message, "example.enabled (maybe) must be true or false");
  EXPECT_NE(errors[3].message.find("example.name ("), std::string::npos);
  EXPECT_NE(errors[3].message.find(") must be a string"), std::string::npos);
}

TEST(Params, NonFiniteNumbersAreRefused) {
  Example e;
  auto errors = parse("{rate_hz: .nan}", e);
  ASSERT_EQ(errors.size(), 1u);
  EXPECT_EQ(errors[0].message, "example.rate_hz (.nan) must be a finite number");
  EXPECT_EQ(parse("{rate_hz: .inf}", e).size(), 1u);
}

TEST(Params, UnknownKeyIsAnError) {
  Example e;
  auto errors = parse("rate_hz: 1\nrate: 5\n", e);
  ASSERT_EQ(errors.size(), 1u);
  EXPECT_EQ(errors[0].line, 2);
  EXPECT_EQ(errors[0].message,
            "example.rate (5) must be one of the known parameters: enabled, name, points, rate_hz");
}

TEST(Params, AComplexKeyIsAnErrorNotACrash) {
  Example e;
  auto errors = parse("{? [a, b] : 1}", e);
  ASSERT_EQ(errors.size(), 1u);
  EXPECT_EQ(errors[0].message,
            "example: the key [a, b] (1) must be a parameter name, one of: enabled, name, points, "
            "rate_hz");
}

TEST(Params, ValidateReportsEveryViolationOnItsLine) {
  Example e;
  auto errors = parse("rate_hz: -1\npoints: 0\n", e);
  ASSERT_EQ(errors.size(), 2u);
  EXPECT_EQ(errors[0].message, "example.rate_hz (-1) must be > 0");
  EXPECT_EQ(errors[0].line, 1);
  EXPECT_EQ(errors[1].message, "example.points (0) must be in 1..1000");
  EXPECT_EQ(errors[1].line, 2);
}

TEST(Params, ParamsMustBeAMap) {
  Example e;
  auto errors = parse("[1, 2]", e);
  ASSERT_EQ(errors.size(), 1u);
  EXPECT_EQ(errors[0].message, "example.params must be a map of name: value");
}

TEST(Params, PrinterListsDefaults) {
  Example e;
  ParamPrinter p;
  e.visit(p);
  EXPECT_EQ(p.str(),
            "  rate_hz: 10                       # [Hz] > 0\n"
            "  points: 100                       # in 1..1000\n"
            "  enabled: true\n"
            "  name: a                           # a or b\n");
}

TEST(Params, TheDeclaredRangesAreChecked) {
  Example e;
  e.rate_hz = NAN;  // not > 0, and a range of doubles holds only finite values
  e.points = 1001;
  e.name = "c";
  EXPECT_EQ(e.validate(), (std::vector<std::string>{"example.rate_hz (nan) must be > 0",
                                                    "example.points (1001) must be in 1..1000",
                                                    "example.name (c) must be a or b"}));
  e = Example{};
  e.rate_hz = INFINITY;
  EXPECT_EQ(e.validate(), std::vector<std::string>{"example.rate_hz (inf) must be > 0"});
}

// Each kind of range, as a message and in `gpmppi components`.
TEST(Params, RangesReadAsTheyAreChecked) {
  using namespace config;
  EXPECT_EQ(ge(0, "m").range_text(false), ">= 0");
  EXPECT_EQ(in(2, 8).range_text(true), "in 2..8");
  EXPECT_EQ(in(2, 8).range_text(false), "in [2, 8]");
  EXPECT_EQ(in_open(0.5, 1).range_text(false), "in (0.5, 1)");
  EXPECT_EQ(in_above(0, 1).range_text(false), "in (0, 1]");
  EXPECT_EQ(in_below(0, 3).range_text(false), "in [0, 3)");
  EXPECT_EQ(in(1, 512).because("capacity").range_text(true), "in 1..512 (capacity)");
  EXPECT_EQ(rule("> min_range").range_text(false), "> min_range");
  EXPECT_FALSE(in_open(0.5, 1).contains(0.5));
  EXPECT_TRUE(in_above(0, 1).contains(1));
  EXPECT_FALSE(in_below(0, 3).contains(3));
  EXPECT_TRUE(rule("checked by validate()").contains(-1e9));
}

enum class Speed { kSlow, kFast };
const std::vector<std::string>& speed_names() {
  static const std::vector<std::string> names{"slow", "fast"};
  return names;
}

// A component's params over a core struct (Example), whose keys are its own, with an enum preset
// that changes one of the core struct's defaults.
struct Outer {
  Speed preset = Speed::kSlow;
  int level = 1;
  Example inner;
  template <class V>
  void visit(V& v) {
    v("preset", preset, config::choice(speed_names()));
    v("level", level);
    v(config::flat, inner);
  }
  std::vector<std::string> validate() const {
    Violations v("outer");
    v.require(level >= 0, "level", level, ">= 0");
    v.flat(inner.validate());
    return v.take();
  }
  Outer with_preset() const {
    Outer o;
    o.preset = preset;
    if (preset == Speed::kFast) o.inner.rate_hz = 50;
    return o;
  }
};

TEST(Params, ACoreStructsKeysAreTheComponentsOwn) {
  Outer o;
  auto errors = parse_params(YAML::Load("level: 2\npoints: 7\nname: b\n"), "outer", o);
  EXPECT_TRUE(errors.empty());
  EXPECT_EQ(o.level, 2);
  EXPECT_EQ(o.inner.points, 7);
  EXPECT_EQ(o.inner.name, "b");
  EXPECT_EQ(o.inner.rate_hz, 10);

  Outer bad;
  errors = parse_params(YAML::Load("level: 1\npoints: 0\n"), "outer", bad);
  ASSERT_EQ(errors.size(), 1u);
  EXPECT_EQ(errors[0].message, "outer.points (0) must be in 1..1000");
  EXPECT_EQ(errors[0].line, 2);
  errors = parse_params(YAML::Load("colour: red\n"), "outer", bad);
  ASSERT_EQ(errors.size(), 1u);
  EXPECT_EQ(errors[0].message,
            "outer.colour (red) must be one of the known parameters: enabled, level, name, "
            "points, preset, rate_hz");
}

TEST(Params, AnEnumIsReadAndPrintedByItsNames) {
  Outer o;
  EXPECT_TRUE(parse_params(YAML::Load("preset: fast\n"), "outer", o).empty());
  EXPECT_EQ(o.preset, Speed::kFast);
  const auto errors = parse_params(YAML::Load("preset: warp\n"), "outer", o);
  ASSERT_EQ(errors.size(), 1u);
  EXPECT_EQ(errors[0].message, "outer.preset (warp) must be slow or fast");
  ParamPrinter p;
  o.visit(p);
  EXPECT_EQ(p.str().substr(0, p.str().find('\n')),
            "  preset: fast                      # slow or fast");
}

TEST(Params, APresetSetsTheDefaultsAndTheFileStillWins) {
  Outer o;
  EXPECT_TRUE(parse_params(YAML::Load("preset: fast\n"), "outer", o).empty());
  EXPECT_EQ(o.inner.rate_hz, 50);
  Outer p;
  EXPECT_TRUE(parse_params(YAML::Load("preset: fast\nrate_hz: 20\n"), "outer", p).empty());
  EXPECT_EQ(p.inner.rate_hz, 20);
  EXPECT_EQ(p.preset, Speed::kFast);
}

// Two core structs in one map may not both declare a key: one would silently take the other's.
struct Twice {
  Example a, b;
  template <class V>
  void visit(V& v) {
    v(config::flat, a);
    v(config::flat, b);
  }
  std::vector<std::string> validate() const { return {}; }
};

TEST(Params, AKeyDeclaredTwiceIsAProgrammingError) {
  Twice t;
  EXPECT_THROW(parse_params(YAML::Load("points: 3\n"), "twice", t), std::logic_error);
}

}  // namespace
}  // namespace gpmppi::runtime
