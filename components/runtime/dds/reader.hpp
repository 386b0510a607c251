#pragma once
// Typed DataReader. Samples are taken as loans: for plain types the handler sees the writer's own
// memory (intra-process) or the writer's shared segment (data-sharing), never a copy. The DDS
// callback only signals; the component's thread takes.

#include <atomic>
#include <chrono>
#include <cstdint>
#include <cstdio>
#include <cstring>
#include <fastdds/dds/core/LoanableSequence.hpp>
#include <fastdds/dds/core/status/SubscriptionMatchedStatus.hpp>
#include <fastdds/dds/subscriber/DataReader.hpp>
#include <fastdds/dds/subscriber/DataReaderListener.hpp>
#include <fastdds/dds/subscriber/SampleInfo.hpp>
#include <fastdds/dds/subscriber/Subscriber.hpp>
#include <fastdds/dds/topic/Topic.hpp>
#include <functional>
#include <new>
#include <stdexcept>
#include <string>
#include <thread>

#include "runtime/dds/message_types.hpp"
#include "runtime/dds/runtime.hpp"
#include "runtime/dds/topics.hpp"

namespace gpmppi::runtime {

/// What the handler learns about a sample besides its contents.
struct SampleMeta {
  std::int64_t source_timestamp_ns = 0;     ///< writer's wall clock at write()
  eprosima::fastrtps::rtps::GUID_t writer;  ///< the writer that published it
};

template <class T>
class Reader {
 public:
  /// on_data, if set, is called from a DDS thread when samples arrive: it must only signal (notify
  /// a condition variable), never compute or throw. history > 0 keeps that many samples instead of
  /// the topic profile's depth. Throws std::runtime_error on failure.
  Reader(Runtime& runtime, const TopicSpec<T>& topic, std::function<void()> on_data = {},
         int history = 0)
      : runtime_(runtime), listener_(std::move(on_data), std::string(topic.name)) {
    runtime.note_endpoint(Endpoint::kSubscribe, std::string(topic.name));
    if (runtime.census()) return;
    auto& dds_topic = runtime.topic(std::string(topic.name), make_type_support<T>());
    reader_ = runtime.subscriber().create_datareader(
        &dds_topic, reader_qos(topic.qos, runtime.options().data_sharing, history), &listener_);
    if (reader_ == nullptr) {
      throw std::runtime_error("cannot create a reader on " + std::string(topic.name) +
                               runtime.why_refused());
    }
  }
  ~Reader() {
    if (reader_ == nullptr) return;  // a census's
    reader_->set_listener(nullptr);
    runtime_.subscriber().delete_datareader(reader_);
  }
  Reader(const Reader&) = delete;
  Reader& operator=(const Reader&) = delete;

  /// Takes every available sample, oldest first, calling handle(const T&, const SampleMeta&) on
  /// each while it is loaned; the loan is returned when handle returns. Returns the number handled.
  template <class Handle>
  int take(Handle&& handle) {
    int handled = 0;
    for (;;) {
      eprosima::fastdds::dds::LoanableSequence<T> data;
      eprosima::fastdds::dds::SampleInfoSeq infos;
      if (reader_->take(data, infos, 1) != eprosima::fastrtps::types::ReturnCode_t::RETCODE_OK) {
        break;
      }
      const LoanReturn loan{reader_, data, infos};
      for (eprosima::fastdds::dds::LoanableCollection::size_type i = 0; i < data.length(); ++i) {
        if (!infos[i].valid_data) continue;
        SampleMeta meta{infos[i].source_timestamp.to_ns(), infos[i].sample_identity.writer_guid()};
        call_aligned(data[i], meta, handle);
        ++handled;
      }
    }
    received_.fetch_add(static_cast<std::uint64_t>(handled), std::memory_order_relaxed);
    return handled;
  }

  /// Takes everything available and hands only the newest sample to handle. Returns false when
  /// nothing was available; counts the older samples skipped in skipped().
  template <class Handle>
  bool take_latest(Handle&& handle) {
    eprosima::fastdds::dds::LoanableSequence<T> data;
    eprosima::fastdds::dds::SampleInfoSeq infos;
    if (reader_->take(data, infos) != eprosima::fastrtps::types::ReturnCode_t::RETCODE_OK) {
      return false;
    }
    const LoanReturn loan{reader_, data, infos};
    bool handled = false;
    for (auto i = data.length(); i-- > 0;) {
      if (!infos[i].valid_data) continue;
      if (!handled) {
        SampleMeta meta{infos[i].source_timestamp.to_ns(), infos[i].sample_identity.writer_guid()};
        call_aligned(data[i], meta, handle);
        handled = true;
        received_.fetch_add(1, std::memory_order_relaxed);
      } else {
        skipped_.fetch_add(1, std::memory_order_relaxed);
      }
    }
    return handled;
  }

  std::uint64_t skipped() const { return skipped_.load(); }
  /// Samples handed to a handler so far.
  std::uint64_t received() const { return received_.load(); }
  /// The topic's type as DDS names it (sensor_msgs::msg::dds_::PointCloud2_).
  std::string type_name() const { return reader_->type().get_type_name(); }
  std::uint64_t lost() const { return listener_.lost.load(); }
  /// Writers found with incompatible QoS so far (each also printed).
  std::uint64_t incompatible_writers() const { return listener_.incompatible.load(); }

  int matched_writers() const {
    eprosima::fastdds::dds::SubscriptionMatchedStatus status;
    reader_->get_subscription_matched_status(status);
    return status.current_count;
  }

  /// Waits until at least n writers are matched; false on time-out.
  bool wait_for_writers(int n, std::chrono::milliseconds timeout) const {
    return poll_until([&] { return matched_writers() >= n; }, timeout);
  }

  eprosima::fastdds::dds::DataReader& dds() { return *reader_; }

 private:
  // Returns a take's loan however the handler leaves, an exception included: a loan kept failed
  // Fast DDS's pool assertion when the reader was deleted.
  struct LoanReturn {
    eprosima::fastdds::dds::DataReader* reader;
    eprosima::fastdds::dds::LoanableSequence<T>& data;
    eprosima::fastdds::dds::SampleInfoSeq& infos;
    ~LoanReturn() { reader->return_loan(data, infos); }
  };

  struct Listener : eprosima::fastdds::dds::DataReaderListener {
    Listener(std::function<void()> f, std::string name)
        : on_data(std::move(f)), topic(std::move(name)) {}
    void on_data_available(eprosima::fastdds::dds::DataReader*) override {
      if (on_data) on_data();
    }
    void on_sample_lost(eprosima::fastdds::dds::DataReader*,
                        const eprosima::fastdds::dds::SampleLostStatus& status) override {
      lost.store(static_cast<std::uint64_t>(status.total_count));
    }
    // Once per writer found incompatible, from a DDS thread.
    void on_requested_incompatible_qos(
        eprosima::fastdds::dds::DataReader*,
        const eprosima::fastdds::dds::RequestedIncompatibleQosStatus& status) override {
      std::fprintf(stderr, "%s\n",
                   incompatible_qos_message(topic, true, status.last_policy_id).c_str());
      incompatible.store(static_cast<std::uint64_t>(status.total_count));
    }
    std::atomic<std::uint64_t> incompatible{0};
    std::function<void()> on_data;
    std::string topic;
    std::atomic<std::uint64_t> lost{0};
  };

  // Our own types are 4-byte aligned and always used in place. A ROS type with doubles (Twist) may
  // sit at 4 mod 8 in a data-sharing segment: copy those few bytes to aligned storage first.
  template <class Handle>
  static void call_aligned(const T& sample, const SampleMeta& meta, Handle& handle) {
    if constexpr (kIsPlain<T> && alignof(T) > 4) {
      if (reinterpret_cast<std::uintptr_t>(&sample) % alignof(T) != 0) {
        alignas(T) unsigned char storage[sizeof(T)];
        std::memcpy(storage, static_cast<const void*>(&sample), sizeof(T));
        handle(*std::launder(reinterpret_cast<const T*>(storage)), meta);
        return;
      }
    }
    handle(sample, meta);
  }

  Runtime& runtime_;
  Listener listener_;
  eprosima::fastdds::dds::DataReader* reader_ = nullptr;
  std::atomic<std::uint64_t> skipped_{0}, received_{0};
};

}  // namespace gpmppi::runtime
