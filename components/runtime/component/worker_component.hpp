#pragma once
// The one shape of a component that works on a thread of its own, in realtime or lockstep
// (docs/design.md, Components): the derived class builds its readers and writers, and keeps its
// loop in run(); this base starts and stops the thread, and paces its diagnostics.

#include <optional>
#include <string>
#include <utility>

#include "runtime/component/component.hpp"
#include "runtime/component/diagnostics.hpp"
#include "runtime/component/log.hpp"
#include "runtime/component/schedule.hpp"
#include "runtime/component/worker.hpp"

namespace gpmppi::runtime {

class WorkerComponent : public Component {
 public:
  /// Runs run() on the worker thread.
  void start() final {
    started_ = true;
    worker_.start([this] { run(); });
  }
  /// Cancels the loop's waits, joins the thread, then calls stopped() if it had started (a census
  /// builds components it never starts); safe to call twice.
  void stop() final {
    worker_.stop();
    if (started_) stopped();
  }

 protected:
  explicit WorkerComponent(const Context& context) : mode_(context.mode) {}
  /// A component that reports on rt/gpmppi/diagnostics under its name: report() paces it.
  WorkerComponent(const Context& context, std::string reports_as)
      : mode_(context.mode), report_(std::in_place, context.runtime, std::move(reports_as)) {}
  Report& report() { return *report_; }
  /// The loop: returns once a wait of worker_ returns false (stop()).
  virtual void run() = 0;
  /// What the component writes or closes once its thread has ended (every stop() after start()).
  virtual void stopped() {}
  bool lockstep() const { return mode_ == Mode::kLockstep; }
  /// Realtime pacing: moves next on by period and waits for it, calling drain() at each wake-up
  /// and once at next. Periods missed (the process stopped or starved) are dropped, not caught
  /// up, and said on log ("<n> <unit> late"). False when stop() ended the wait.
  template <class Drain>
  bool pace(Wakeup::Clock::time_point& next, Wakeup::Clock::duration period, const Log& log,
            const char* unit, Drain&& drain) {
    if (const auto dropped = advance(next, period, Wakeup::Clock::now())) {
      log.say("%llu %s late (stopped or starved); dropped, not caught up",
              static_cast<unsigned long long>(dropped), unit);
    }
    while (Wakeup::Clock::now() < next) {
      if (!worker_.wait_until(next)) return false;
      drain();
    }
    drain();
    return true;
  }

  // Owned by a ComponentPtr, which stops the thread before any member goes.
  const Mode mode_;
  Worker worker_;

 private:
  bool started_ = false;
  std::optional<Report> report_;
};

}  // namespace gpmppi::runtime
