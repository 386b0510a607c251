#include "commands/topic_command.hpp"

#include <algorithm>
#include <cmath>
#include <condition_variable>
#include <cstdio>
#include <deque>
#include <fastdds/dds/domain/DomainParticipant.hpp>
#include <fastdds/dds/domain/DomainParticipantListener.hpp>
#include <iostream>
#include <map>
#include <mutex>
#include <numeric>
#include <sstream>

#include "command.hpp"
#include "message_text.hpp"
#include "observer_runtime.hpp"
#include "runtime/component/worker.hpp"
#include "runtime/dds/reader.hpp"
#include "signals.hpp"

namespace gpmppi::tools {

namespace rt = gpmppi::runtime;
namespace dds = eprosima::fastdds::dds;
using Clock = std::chrono::steady_clock;

namespace {

// Accepts "rt/gpmppi/points", "/gpmppi/points" and "gpmppi/points".
std::string dds_topic_name(std::string name) {
  if (name.rfind("rt/", 0) == 0) return name;
  if (!name.empty() && name[0] == '/') name.erase(0, 1);
  return "rt/" + name;
}

// Calls f(spec) for the stack's topic of that name; false when there is none.
template <class F>
bool with_topic(const std::string& name, F&& f) {
  bool found = false;
  rt::for_each_topic([&](const auto& spec) {
    if (spec.name == name) {
      found = true;
      f(spec);
    }
  });
  return found;
}

int unknown_topic(const std::string& name) {
  std::cerr << "gpmppi topic: topic (" << name << ") must be one of:";
  rt::for_each_topic([](const auto& spec) { std::cerr << " " << spec.name; });
  std::cerr << "\n";
  return 2;
}

struct Discovery : dds::DomainParticipantListener {
  // An endpoint's QoS as matching reads it: reliability, then durability (a reader that asks for
  // either gets nothing from a writer that does not offer it).
  struct Offer {
    bool reliable = false, durable = false;
  };
  struct Entry {
    std::string type;
    std::map<std::string, Offer> writers, readers;  // by GUID
    /// Why a reader here matches no writer, or "".
    std::string mismatch() const {
      for (const auto& [r, want] : readers) {
        bool matched = writers.empty();
        bool reliable_missing = false, durable_missing = false;
        for (const auto& [w, offer] : writers) {
          const bool reliable_ok = offer.reliable || !want.reliable;
          const bool durable_ok = offer.durable || !want.durable;
          reliable_missing |= !reliable_ok;
          durable_missing |= !durable_ok;
          matched |= reliable_ok && durable_ok;
        }
        if (!matched) {
          return reliable_missing ? "a reliable reader, best-effort writers"
                                  : "a transient-local reader, volatile writers";
        }
      }
      return "";
    }
  };
  void on_publisher_discovery(dds::DomainParticipant*,
                              eprosima::fastrtps::rtps::WriterDiscoveryInfo&& info) override {
    using S = eprosima::fastrtps::rtps::WriterDiscoveryInfo;
    seen(info.info, &Entry::writers, info.status == S::DISCOVERED_WRITER,
         info.status == S::REMOVED_WRITER);
  }
  void on_subscriber_discovery(dds::DomainParticipant*,
                               eprosima::fastrtps::rtps::ReaderDiscoveryInfo&& info) override {
    using S = eprosima::fastrtps::rtps::ReaderDiscoveryInfo;
    seen(info.info, &Entry::readers, info.status == S::DISCOVERED_READER,
         info.status == S::REMOVED_READER);
  }
  // A writer or reader of a topic came or went.
  template <class Proxy>
  void seen(const Proxy& endpoint, std::map<std::string, Offer> Entry::*side, bool came,
            bool went) {
    std::lock_guard lock(mutex);
    auto& e = topics[endpoint.topicName().to_string()];
    e.type = endpoint.typeName().to_string();
    std::ostringstream guid;
    guid << endpoint.guid();
    if (came) {
      (e.*side)[guid.str()] = {endpoint.m_qos.m_reliability.kind == dds::RELIABLE_RELIABILITY_QOS,
                               endpoint.m_qos.m_durability.kind != dds::VOLATILE_DURABILITY_QOS};
    }
    if (went) (e.*side).erase(guid.str());
  }
  std::mutex mutex;
  std::map<std::string, Entry> topics;
};

}  // namespace

int topic_list(const TopicOptions& options) {
  rt::Runtime runtime(observer_options(options.domain, options.transport, "topic_list"));
  Discovery discovery;
  runtime.participant().set_listener(&discovery, dds::StatusMask::none());
  shutdown_requested(rt::to_duration(options.wait));
  runtime.participant().set_listener(nullptr);
  std::lock_guard lock(discovery.mutex);
  if (discovery.topics.empty()) {
    std::cerr << "no topics seen on domain " << options.domain << " in " << options.wait << " s\n";
    return 1;
  }
  std::size_t width = 0;
  for (const auto& [name, e] : discovery.topics) width = std::max(width, name.size());
  for (const auto& [name, e] : discovery.topics) {
    const std::size_t w = e.writers.size(), r = e.readers.size();
    const std::string mismatch = e.mismatch();
    std::printf("%-*s  %s  (%zu publisher%s, %zu subscriber%s)%s\n", static_cast<int>(width),
                name.c_str(), e.type.c_str(), w, w == 1 ? "" : "s", r, r == 1 ? "" : "s",
                mismatch.empty() ? "" : ("  no QoS match: " + mismatch).c_str());
  }
  return 0;
}

namespace {

// How a read ended: the most writers matched at once, and whether a signal ended it.
struct ReadEnd {
  int writers = 0;
  bool interrupted = false;
};

// Runs a reader on the topic until a shutdown signal, the duration, or handle() returning false.
template <class Spec, class Handle>
ReadEnd read_until_done(const TopicOptions& options, const Spec& spec, const char* role,
                        Handle&& handle, std::function<void()> tick = {}) {
  using T = typename Spec::Message;
  rt::Runtime runtime(
      observer_options(options.domain, options.transport, std::string("topic_") + role));
  rt::Wakeup wakeup;
  rt::Reader<T> reader(runtime, spec, wakeup.waker());
  const auto end = deadline_after(options.duration);
  auto next_tick = Clock::now() + std::chrono::seconds(1);
  bool done = false;
  ReadEnd ended;
  while (!done && Clock::now() < end) {
    wakeup.wait_until(std::min({end, next_tick, Clock::now() + std::chrono::milliseconds(100)}));
    reader.take([&](const T& sample, const rt::SampleMeta& meta) {
      if (!done && !handle(sample, meta)) done = true;
    });
    ended.writers = std::max(ended.writers, reader.matched_writers());
    if (shutdown_requested(Clock::duration::zero())) {
      ended.interrupted = true;
      break;
    }
    if (Clock::now() >= next_tick) {
      if (tick) tick();
      next_tick += std::chrono::seconds(1);
    }
  }
  return ended;
}

}  // namespace

int topic_echo(const TopicOptions& options) {
  const std::string name = dds_topic_name(options.topic);
  int printed = 0;
  ReadEnd ended;
  const bool known = with_topic(name, [&](const auto& spec) {
    ended = read_until_done(options, spec, "echo", [&](const auto& sample, const rt::SampleMeta&) {
      std::cout << to_text(sample) << "\n---" << std::endl;
      ++printed;
      return options.count == 0 || printed < options.count;
    });
  });
  if (!known) return unknown_topic(name);
  if (printed > 0 || ended.interrupted) return 0;
  // Silence and status 0 read as "the topic is quiet"; say which of the two it was.
  std::cerr << "gpmppi topic echo: nothing on " << name << " in " << options.duration << " s: "
            << (ended.writers == 0
                    ? "no publisher matched (on a domain with DDS-Security a participant without "
                      "an identity of its CA is refused)"
                    : std::to_string(ended.writers) + " publisher(s) matched, no message")
            << "\n";
  return 1;
}

int topic_hz(const TopicOptions& options) {
  const std::string name = dds_topic_name(options.topic);
  std::deque<double> intervals;
  std::int64_t last = 0;
  std::uint64_t total = 0, reported = 0;
  auto report = [&] {
    // As ros2 topic hz: during an outage the window's old rate is not the topic's.
    if (intervals.empty() || total == reported) {
      std::cout << "no new messages" << std::endl;
      return;
    }
    reported = total;
    const double mean = std::accumulate(intervals.begin(), intervals.end(), 0.0) / intervals.size();
    double var = 0;
    for (double d : intervals) var += (d - mean) * (d - mean);
    const auto [mn, mx] = std::minmax_element(intervals.begin(), intervals.end());
    std::printf("average rate: %.3f Hz\n  min: %.4fs max: %.4fs std dev: %.5fs window: %zu\n",
                1.0 / mean, *mn, *mx, std::sqrt(var / intervals.size()), intervals.size() + 1);
    std::fflush(stdout);
  };
  const bool known = with_topic(name, [&](const auto& spec) {
    read_until_done(
        options, spec, "hz",
        [&](const auto&, const rt::SampleMeta& meta) {
          // Intervals between the writer's timestamps: what the publisher did, not when this
          // process happened to take the samples.
          const std::int64_t now = meta.source_timestamp_ns;
          if (total++ > 0) {
            intervals.push_back((now - last) * 1e-9);
            if (static_cast<int>(intervals.size()) > options.window) intervals.pop_front();
          }
          last = now;
          return true;
        },
        report);
  });
  if (!known) return unknown_topic(name);
  report();
  return 0;
}

namespace {

// A topic sub-command (list, echo, hz) with the domain options every one has, and what runs it.
Command topic_command(CLI::App& topic, const char* name, const char* description,
                      int (*run)(const TopicOptions&),
                      const std::function<void(CLI::App*, TopicOptions&)>& add_options) {
  auto o = std::make_shared<TopicOptions>();
  auto* cmd = topic.add_subcommand(name, description);
  add_domain_options(cmd, o->domain, o->transport);
  add_options(cmd, *o);
  return Command{cmd, [o, run] { return run(*o); }};
}

const bool kTopicList = register_command("topic", "list", [](CLI::App& topic) {
  return topic_command(topic, "list", "topics seen on the domain, with type and peers", topic_list,
                       [](CLI::App* cmd, TopicOptions& o) {
                         cmd->add_option("--wait", o.wait, "seconds of discovery");
                       });
});

const bool kTopicEcho = register_command("topic", "echo", [](CLI::App& topic) {
  return topic_command(
      topic, "echo", "print the messages of a topic", topic_echo,
      [](CLI::App* cmd, TopicOptions& o) {
        cmd->add_option("topic", o.topic, "topic, e.g. /gpmppi/odom or rt/cmd_vel")->required();
        cmd->add_option("--count,-n", o.count, "stop after this many messages");
        cmd->add_option("--duration", o.duration, "stop after this many seconds");
      });
});

const bool kTopicHz = register_command("topic", "hz", [](CLI::App& topic) {
  return topic_command(
      topic, "hz", "measure the rate of a topic", topic_hz, [](CLI::App* cmd, TopicOptions& o) {
        cmd->add_option("topic", o.topic, "topic, e.g. /gpmppi/points")->required();
        cmd->add_option("--window,-w", o.window, "intervals in the moving window")
            ->check(CLI::PositiveNumber);
        cmd->add_option("--duration", o.duration, "stop after this many seconds");
      });
});

}  // namespace

}  // namespace gpmppi::tools
