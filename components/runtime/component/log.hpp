#pragma once
// A component's log on stderr, every line "<component>: …": what happens once (a state change,
// a summary) said as it is, and repeated complaints (refused inputs, dropped clouds) counted by
// kind and printed at most once a period with their count, so a bad stream cannot flood the log.

#include <chrono>
#include <cstdarg>
#include <cstdint>
#include <cstdio>
#include <map>
#include <string>

namespace gpmppi::runtime {

class Log {
 public:
  explicit Log(std::string component,
               std::chrono::steady_clock::duration period = std::chrono::seconds(1))
      : component_(std::move(component)), period_(period) {}

  /// Prints "<component>: " and the printf-formatted rest, and a newline.
  __attribute__((format(printf, 2, 3))) void say(const char* format, ...) const {
    char text[1024];  // one write, so that lines of several threads do not interleave
    std::va_list args;
    va_start(args, format);
    std::vsnprintf(text, sizeof text, format, args);
    va_end(args);
    std::fprintf(stderr, "%s: %s\n", component_.c_str(), text);
  }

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
