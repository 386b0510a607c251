#pragma once
// Typed DataWriter. Plain types are published through loans: the sample is filled in the writer's
// own pool and handed to DDS without a copy or serialization.

#include <atomic>
#include <chrono>
#include <cstdio>
#include <cstring>
#include <fastdds/dds/core/status/PublicationMatchedStatus.hpp>
#include <fastdds/dds/publisher/DataWriter.hpp>
#include <fastdds/dds/publisher/DataWriterListener.hpp>
#include <fastdds/dds/publisher/Publisher.hpp>
#include <fastdds/dds/topic/Topic.hpp>
#include <memory>
#include <mutex>
#include <optional>
#include <stdexcept>
#include <string>
#include <thread>
#include <vector>

#include "runtime/dds/clear_loan.hpp"
#include "runtime/dds/message_types.hpp"
#include "runtime/dds/runtime.hpp"
#include "runtime/dds/topics.hpp"

namespace gpmppi::runtime {

template <class T>
class Writer {
 public:
  /// Throws std::runtime_error when the writer cannot be created.
  Writer(Runtime& runtime, const TopicSpec<T>& topic)
      : runtime_(runtime), name_(std::string(topic.name)), listener_(name_) {
    runtime.note_endpoint(Endpoint::kPublish, name_);
    if (runtime.census()) return;
    auto& dds_topic = runtime.topic(std::string(topic.name), make_type_support<T>());
    writer_ = runtime.publisher().create_datawriter(
        &dds_topic, writer_qos(topic.qos, runtime.options().data_sharing), &listener_);
    if (writer_ == nullptr) {
      throw std::runtime_error("cannot create a writer on " + std::string(topic.name) +
                               runtime.why_refused());
    }
  }
  ~Writer() {
    if (writer_ == nullptr) return;  // a census's
    writer_->set_listener(nullptr);
    runtime_.publisher().delete_datawriter(writer_);
    for (auto* w : retired_) runtime_.publisher().delete_datawriter(w);
  }
  Writer(const Writer&) = delete;
  Writer& operator=(const Writer&) = delete;

  /// Loans a sample, lets fill(T&) write it in place, and publishes it. The loan starts zeroed:
  /// what fill leaves alone (the unused tail of a bounded array) is zero on the wire, not what an
  /// earlier sample left in that memory, so the same fills give the same bytes whichever loan
  /// they get (a recording replays bit for bit). When Fast DDS refuses the loan, the sample is
  /// filled in a buffer of this writer's and published as a copy, and the refusal is counted and
  /// logged at most once a second. A copy needs a slot of the same pool: when the copy fails
  /// too, kRemakeAfter times running, the pool is stuck and the writer is made again (the new one
  /// has a fresh pool; readers match it in milliseconds). Split realtime runs saw Fast DDS 2.9
  /// refuse every loan and copy of the sim's odometry from the first tick on, and the robot
  /// never moved. Returns false when the sample is not published.
  template <class Fill>
  bool publish(Fill&& fill) {
    static_assert(kIsPlain<T>, "publish() loans; use write() for types that are not plain");
    void* memory = nullptr;
    const auto loaned = writer_->loan_sample(memory);
    if (loaned != eprosima::fastrtps::types::ReturnCode_t::RETCODE_OK) {
      if (!copy_) copy_ = std::make_unique<T>();
      clear_loan(copy_.get(), sizeof(T));
      fill(*copy_);
      ++refused_loans_;
      const bool sent = writer_->write(copy_.get());
      failed_in_row_ = sent ? 0 : failed_in_row_ + 1;
      const auto now = std::chrono::steady_clock::now();
      if (now - refusal_logged_ > std::chrono::seconds(1)) {
        std::fprintf(stderr,
                     "writer %s: loan refused (return code %d, %llu so far, after %llu samples "
                     "to %d readers); %s\n",
                     name_.c_str(), static_cast<int>(loaned()),
                     static_cast<unsigned long long>(refused_loans_),
                     static_cast<unsigned long long>(published_), matched_readers(),
                     sent ? "sent a copy" : "the copy failed too");
        refusal_logged_ = now;
      }
      if (failed_in_row_ >= kRemakeAfter) remake();
      published_ += sent;
      return sent;
    }
    failed_in_row_ = 0;
    ++published_;
    clear_loan(memory, sizeof(T));
    T& sample = *static_cast<T*>(memory);
    fill(sample);
    last_loan_ = memory;
    if (!writer_->write(memory)) {
      writer_->discard_loan(memory);
      return false;
    }
    return true;
  }

  /// Publishes a copy of sample (serialized unless data-sharing or intra-process delivery skip it).
  bool write(const T& sample) { return writer_->write(const_cast<T*>(&sample)); }

  /// The address of the last loan published (for zero-copy tests).
  const void* last_loan() const { return last_loan_; }
  /// Readers found with incompatible QoS so far (each also printed).
  std::uint64_t incompatible_readers() const { return listener_.incompatible.load(); }
  /// How many samples went out as copies because Fast DDS refused the loan.
  std::uint64_t refused_loans() const { return refused_loans_; }

  int matched_readers() const {
    std::lock_guard lock(remake_mutex_);
    eprosima::fastdds::dds::PublicationMatchedStatus status;
    writer_->get_publication_matched_status(status);
    return status.current_count;
  }
  /// How many times the writer was made again because its pool was stuck.
  std::uint64_t remade() const { return remade_; }

  /// Waits until at least n readers are matched; false on time-out.
  bool wait_for_readers(int n, std::chrono::milliseconds timeout) const {
    return poll_until([&] { return matched_readers() >= n; }, timeout);
  }

  /// Waits until every matched reader has acknowledged what was written; false on time-out.
  bool wait_for_acknowledgments(std::chrono::milliseconds timeout) {
    return writer_->wait_for_acknowledgments(
               eprosima::fastrtps::Duration_t(static_cast<double>(timeout.count()) / 1000.0)) ==
           eprosima::fastrtps::types::ReturnCode_t::RETCODE_OK;
  }

  eprosima::fastdds::dds::DataWriter& dds() { return *writer_; }

 private:
  // Names a reader found incompatible, once per reader, from a DDS thread.
  struct Listener : eprosima::fastdds::dds::DataWriterListener {
    explicit Listener(const std::string& name) : topic(name) {}
    void on_offered_incompatible_qos(
        eprosima::fastdds::dds::DataWriter*,
        const eprosima::fastdds::dds::OfferedIncompatibleQosStatus& status) override {
      std::fprintf(stderr, "%s\n",
                   incompatible_qos_message(topic, false, status.last_policy_id).c_str());
      incompatible.store(static_cast<std::uint64_t>(status.total_count));
    }
    const std::string& topic;
    std::atomic<std::uint64_t> incompatible{0};
  };

  static constexpr int kRemakeAfter = 3;

  // Deletes the writer and makes it again with the same topic, QoS and listener.
  void remake() {
    std::lock_guard lock(remake_mutex_);
    auto* topic = writer_->get_topic();
    const auto qos = writer_->get_qos();
    writer_->set_listener(nullptr);
    // A writer with loans out cannot be deleted yet: it goes with this Writer.
    if (runtime_.publisher().delete_datawriter(writer_) !=
        eprosima::fastrtps::types::ReturnCode_t::RETCODE_OK) {
      retired_.push_back(writer_);
    }
    writer_ = runtime_.publisher().create_datawriter(topic, qos, &listener_);
    if (writer_ == nullptr)
      throw std::runtime_error("cannot make the writer on " + name_ + " again");
    failed_in_row_ = 0;
    ++remade_;
    std::fprintf(stderr,
                 "writer %s: its pool was stuck (%d samples refused running); made it again\n",
                 name_.c_str(), kRemakeAfter);
  }

  Runtime& runtime_;
  mutable std::mutex remake_mutex_;  // matched_readers() runs on other threads than publish()
  eprosima::fastdds::dds::DataWriter* writer_ = nullptr;
  std::string name_;
  Listener listener_;
  const void* last_loan_ = nullptr;
  std::unique_ptr<T> copy_;  // the sample when no loan is given
  std::uint64_t refused_loans_ = 0;
  int failed_in_row_ = 0;
  std::uint64_t published_ = 0;  // samples handed to write(), for the refusal's log line
  std::uint64_t remade_ = 0;
  std::vector<eprosima::fastdds::dds::DataWriter*> retired_;
  std::chrono::steady_clock::time_point refusal_logged_{};
};

/// A writer its component makes later, on its own thread (the lockstep start, docs/design.md),
/// declared where the component is built, so that a census counts it there. used: false for a
/// writer the component's params leave out.
template <class T>
class LaterWriter {
 public:
  LaterWriter(Runtime& runtime, const TopicSpec<T>& topic, bool used = true)
      : runtime_(runtime), topic_(topic) {
    if (used && runtime.census())
      runtime.note_endpoint(Endpoint::kPublish, std::string(topic.name));
  }
  Writer<T>& make() { return writer_.emplace(runtime_, topic_); }
  explicit operator bool() const { return writer_.has_value(); }
  Writer<T>* operator->() { return &*writer_; }

 private:
  Runtime& runtime_;
  TopicSpec<T> topic_;
  std::optional<Writer<T>> writer_;
};

}  // namespace gpmppi::runtime
