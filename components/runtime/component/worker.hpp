#pragma once
// A component's own thread. DDS callbacks only call wake(); the thread waits, then takes samples.

#include <atomic>
#include <chrono>
#include <condition_variable>
#include <functional>
#include <mutex>
#include <thread>

namespace gpmppi::runtime {

/// A wake-up flag that a DDS callback sets and one thread waits on.
class Wakeup {
 public:
  using Clock = std::chrono::steady_clock;

  /// Signals the waiting thread; cheap and non-blocking, safe from DDS callbacks.
  void wake() {
    {
      std::lock_guard lock(mutex_);
      pending_ = true;
    }
    cv_.notify_one();
  }
  /// A callable that calls wake(), for Reader's on_data.
  std::function<void()> waker() {
    return [this] { wake(); };
  }
  /// Waits until woken, cancelled or deadline. Returns false once cancelled.
  bool wait_until(Clock::time_point deadline) {
    std::unique_lock lock(mutex_);
    cv_.wait_until(lock, deadline, [&] { return pending_ || cancelled_; });
    pending_ = false;
    return !cancelled_;
  }
  bool wait_for(Clock::duration timeout) { return wait_until(Clock::now() + timeout); }
  /// Waits until pred() holds, looking every 10 ms; false once cancelled. For conditions DDS
  /// signals no event for, such as "every input has a writer" (the lockstep start).
  template <class Pred>
  bool wait_until_true(Pred&& pred) {
    while (!pred()) {
      if (!wait_for(std::chrono::milliseconds(10))) return false;
    }
    return true;
  }
  /// Makes every wait return false until reset().
  void cancel() {
    {
      std::lock_guard lock(mutex_);
      cancelled_ = true;
    }
    cv_.notify_all();
  }
  void reset() {
    std::lock_guard lock(mutex_);
    cancelled_ = false;
    pending_ = false;
  }
  bool cancelled() {
    std::lock_guard lock(mutex_);
    return cancelled_;
  }

 private:
  std::mutex mutex_;
  std::condition_variable cv_;
  bool pending_ = false;
  bool cancelled_ = false;
};

/// A Wakeup with the thread that waits on it.
class Worker : public Wakeup {
 public:
  Worker() = default;
  ~Worker() { stop(); }
  Worker(const Worker&) = delete;
  Worker& operator=(const Worker&) = delete;

  /// Runs body on a new thread; body returns when a wait returns false.
  void start(std::function<void()> body) {
    stop();
    reset();
    thread_ = std::thread(std::move(body));
  }
  /// Cancels the waits and joins. Safe to call twice.
  void stop() {
    cancel();
    if (thread_.joinable()) thread_.join();
  }

 private:
  std::thread thread_;
};

/// seconds as a steady-clock duration: a period, a time-out, a lockstep deadline.
inline Wakeup::Clock::duration to_duration(double seconds) {
  return std::chrono::duration_cast<Wakeup::Clock::duration>(
      std::chrono::duration<double>(seconds));
}

}  // namespace gpmppi::runtime
