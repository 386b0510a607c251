#pragma once
// Typed DataWriter. Plain types are published through loans: the sample is filled in the writer's
// own pool and handed to DDS without a copy or serialization.

#include <chrono>
#include <cstring>
#include <fastdds/dds/core/status/PublicationMatchedStatus.hpp>
#include <fastdds/dds/publisher/DataWriter.hpp>
#include <fastdds/dds/publisher/Publisher.hpp>
#include <fastdds/dds/topic/Topic.hpp>
#include <stdexcept>
#include <string>
#include <thread>

#include "clear_loan.hpp"
#include "message_types.hpp"
#include "runtime.hpp"
#include "topics.hpp"

namespace gpmppi::runtime {

template <class T>
class Writer {
 public:
  /// Throws std::runtime_error when the writer cannot be created.
  Writer(Runtime& runtime, const TopicSpec<T>& topic) : runtime_(runtime) {
    auto& dds_topic = runtime.topic(std::string(topic.name), make_type_support<T>());
    writer_ = runtime.publisher().create_datawriter(
        &dds_topic, writer_qos(topic.qos, runtime.options().data_sharing));
    if (writer_ == nullptr) {
      throw std::runtime_error("cannot create a writer on " + std::string(topic.name));
    }
  }
  ~Writer() { runtime_.publisher().delete_datawriter(writer_); }
  Writer(const Writer&) = delete;
  Writer& operator=(const Writer&) = delete;

  /// Loans a sample, lets fill(T&) write it in place, and publishes it. The loan starts zeroed:
  /// what fill leaves alone (the unused tail of a bounded array) is zero on the wire, not what an
  /// earlier sample left in that memory, so the same fills give the same bytes whichever loan
  /// they get (a recording replays bit for bit). Returns false when no loan is available (all in
  /// flight) or the write fails; the sample is then not published.
  template <class Fill>
  bool publish(Fill&& fill) {
    static_assert(kIsPlain<T>, "publish() loans; use write() for types that are not plain");
    void* memory = nullptr;
    if (writer_->loan_sample(memory) != eprosima::fastrtps::types::ReturnCode_t::RETCODE_OK) {
      return false;
    }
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

  int matched_readers() const {
    eprosima::fastdds::dds::PublicationMatchedStatus status;
    writer_->get_publication_matched_status(status);
    return status.current_count;
  }

  /// Waits until at least n readers are matched; false on time-out.
  bool wait_for_readers(int n, std::chrono::milliseconds timeout) const {
    const auto end = std::chrono::steady_clock::now() + timeout;
    while (matched_readers() < n) {
      if (std::chrono::steady_clock::now() > end) return false;
      std::this_thread::sleep_for(std::chrono::milliseconds(5));
    }
    return true;
  }

  eprosima::fastdds::dds::DataWriter& dds() { return *writer_; }

 private:
  Runtime& runtime_;
  eprosima::fastdds::dds::DataWriter* writer_ = nullptr;
  const void* last_loan_ = nullptr;
};

}  // namespace gpmppi::runtime
