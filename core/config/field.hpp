#pragma once
// What a params field may hold, declared beside it in visit() (docs/conventions.md 4):
//   v("dt", dt, config::gt(0, "s"));
// check_ranges() refuses what lies outside, with the messages Violations words, and
// `gpmppi components` prints the same unit and range beside each default. A constraint between
// fields (max_range > min_range) is a rule(): its text is shown, validate() checks it.

#include <cmath>
#include <string>
#include <string_view>
#include <type_traits>
#include <utility>
#include <vector>

#include "config/violations.hpp"

namespace gpmppi::config {

struct Range {
  enum class Kind { kAny, kAbove, kAtLeast, kBetween, kChoice, kRule };
  Kind kind = Kind::kAny;
  double lo = 0, hi = 0;
  bool lo_open = false, hi_open = false;
  std::vector<std::string> names;  ///< kChoice
  std::string rule;                ///< kRule: checked by validate()
};

struct Field {
  std::string_view unit;  ///< "m", "s", "rad", "Hz", "m/s", …; "" for counts and ratios
  Range range;
  std::string_view why;  ///< shown after the range: "Costmap capacity"

  Field because(std::string_view reason) && {
    why = reason;
    return std::move(*this);
  }
  /// "> 0", "in 2..65536" (integers), "in (0.5, 1)", "fixed, hyper or full"; "" for any.
  std::string range_text(bool integer) const {
    const auto fmt = [](double x) { return format_value(x); };
    std::string out;
    switch (range.kind) {
      case Range::Kind::kAny:
        break;
      case Range::Kind::kAbove:
        out = "> " + fmt(range.lo);
        break;
      case Range::Kind::kAtLeast:
        out = ">= " + fmt(range.lo);
        break;
      case Range::Kind::kBetween:
        if (integer) {
          out = "in " + fmt(range.lo) + ".." + fmt(range.hi);
        } else {
          out = std::string("in ") + (range.lo_open ? "(" : "[") + fmt(range.lo) + ", " +
                fmt(range.hi) + (range.hi_open ? ")" : "]");
        }
        break;
      case Range::Kind::kChoice:
        out = one_of(range.names);
        break;
      case Range::Kind::kRule:
        out = range.rule;
        break;
    }
    if (!why.empty()) out += " (" + std::string(why) + ")";
    return out;
  }
  bool contains(double x) const {
    switch (range.kind) {
      case Range::Kind::kAbove:
        return x > range.lo;
      case Range::Kind::kAtLeast:
        return x >= range.lo;
      case Range::Kind::kBetween:
        return (range.lo_open ? x > range.lo : x >= range.lo) &&
               (range.hi_open ? x < range.hi : x <= range.hi);
      default:
        return true;
    }
  }
};

inline Field unit(std::string_view u) { return {u, {}, {}}; }
inline Field gt(double lo, std::string_view u = "") {
  return {u, {Range::Kind::kAbove, lo, 0, true, false, {}, {}}, {}};
}
inline Field ge(double lo, std::string_view u = "") {
  return {u, {Range::Kind::kAtLeast, lo, 0, false, false, {}, {}}, {}};
}
/// [lo, hi]; for integers written lo..hi.
inline Field in(double lo, double hi, std::string_view u = "") {
  return {u, {Range::Kind::kBetween, lo, hi, false, false, {}, {}}, {}};
}
/// (lo, hi)
inline Field in_open(double lo, double hi, std::string_view u = "") {
  return {u, {Range::Kind::kBetween, lo, hi, true, true, {}, {}}, {}};
}
/// (lo, hi]
inline Field in_above(double lo, double hi, std::string_view u = "") {
  return {u, {Range::Kind::kBetween, lo, hi, true, false, {}, {}}, {}};
}
/// [lo, hi)
inline Field in_below(double lo, double hi, std::string_view u = "") {
  return {u, {Range::Kind::kBetween, lo, hi, false, true, {}, {}}, {}};
}
/// A name out of names (a string field).
inline Field choice(std::vector<std::string> names) {
  return {{}, {Range::Kind::kChoice, 0, 0, false, false, std::move(names), {}}, {}};
}
/// A constraint validate() checks (it involves other fields): only its text lives here.
inline Field rule(std::string text, std::string_view u = "") {
  return {u, {Range::Kind::kRule, 0, 0, false, false, {}, std::move(text)}, {}};
}

/// Marks a struct whose keys are read into its parent's map: v(config::flat, episode).
struct Flat {};
inline constexpr Flat flat{};

/// Checks each field of one struct against its declared range; nested and flat structs check
/// themselves (validate() adds theirs with Violations::nested and ::flat).
class RangeCheck {
 public:
  explicit RangeCheck(Violations& v) : v_(v) {}
  void operator()(const char* key, double x, const Field& f = {}) {
    if (f.range.kind == Range::Kind::kRule) return;
    v_.require(std::isfinite(x) && f.contains(x), key, x, must(f, false));
  }
  void operator()(const char* key, int x, const Field& f = {}) {
    if (f.range.kind == Range::Kind::kRule) return;
    v_.require(f.contains(x), key, x, must(f, true));
  }
  void operator()(const char* key, const std::string& x, const Field& f = {}) {
    if (f.range.kind != Range::Kind::kChoice) return;
    bool known = false;
    for (const auto& n : f.range.names) known = known || n == x;
    v_.require(known, key, x, f.range_text(false));
  }
  void operator()(const char*, bool, const Field& = {}) {}
  /// Poses, nested and flat structs.
  template <class K, class T>
  requires(!std::is_arithmetic_v<T> && !std::is_same_v<T, std::string>) void operator()(
      const K&, const T&, const Field& = {}) {}

 private:
  static std::string must(const Field& f, bool integer) {
    const std::string text = f.range_text(integer);
    return text.empty() ? "finite" : text;
  }
  Violations& v_;
};

/// Adds to v what lies outside the ranges p's visit() declares.
template <class P>
void check_ranges(const P& p, Violations& v) {
  RangeCheck check(v);
  // visit() takes its struct by reference to fill it; RangeCheck only reads.
  const_cast<P&>(p).visit(check);
}

/// validate() of a struct with no rules between its fields: its ranges' violations under prefix.
template <class P>
std::vector<std::string> range_violations(const P& p, std::string prefix) {
  Violations v(std::move(prefix));
  check_ranges(p, v);
  return v.take();
}

}  // namespace gpmppi::config
