#pragma once
// A component's repeated complaints (refused inputs, dropped clouds): each kind counted, and
// printed at most once a period with its count, so a bad stream cannot flood the log.

#include <chrono>
#include <cstdint>
#include <cstdio>
#include <map>
#include <string>

namespace gpmppi::runtime {

class RateLimitedLog {
 public:
  explicit RateLimitedLog(std::string component,
                          std::chrono::steady_clock::duration period = std::chrono::seconds(1))
      : component_(std::move(component)), period_(period) {}

  /// Counts one event of kind and, when that kind was last printed over a period ago (or never),
  /// prints "<component>: <text> (<count> so far)<tail>". Returns the kind's count.
  std::uint64_t operator()(const std::string& kind, const std::string& text,
                           const std::string& tail = "") {
    ++total_;
    Kind& k = kinds_[kind];
    ++k.count;
    const auto now = std::chrono::steady_clock::now();
    if (k.count == 1 || now - k.printed >= period_) {
      std::fprintf(stderr, "%s: %s (%llu so far)%s\n", component_.c_str(), text.c_str(),
                   static_cast<unsigned long long>(k.count), tail.c_str());
      k.printed = now;
    }
    return k.count;
  }
  /// Events of every kind so far.
  std::uint64_t total() const { return total_; }

 private:
  struct Kind {
    std::uint64_t count = 0;
    std::chrono::steady_clock::time_point printed{};
  };
  std::string component_;
  std::chrono::steady_clock::duration period_;
  std::map<std::string, Kind> kinds_;
  std::uint64_t total_ = 0;
};

}  // namespace gpmppi::runtime
