#pragma once
// The process's one DDS participant, with the publisher, subscriber and topics all components
// share.

#include <atomic>
#include <chrono>
#include <cstdint>
#include <map>
#include <memory>
#include <mutex>
#include <string>
#include <thread>
#include <vector>

#include "runtime/dds/security.hpp"

namespace eprosima::fastdds::dds {
class DomainParticipant;
class DomainParticipantListener;
class Publisher;
class Subscriber;
class Topic;
class TypeSupport;
}  // namespace eprosima::fastdds::dds

namespace gpmppi::runtime {

/// A topic a reader or writer is made on (Runtime::endpoints): what the DDS-Security permissions
/// of its process grant (docs/security.md). topic is a DDS topic name, or, in a grant, an fnmatch
/// pattern of names ("rt/*"), as permissions files take them.
struct Endpoint {
  enum Kind { kPublish, kSubscribe } kind;
  std::string topic;
};
/// Polls pred every 5 ms until it holds (true) or timeout has passed (false): a match, an
/// acknowledgement, which DDS reports only as a status to read.
template <class Pred>
bool poll_until(Pred pred, std::chrono::milliseconds timeout) {
  const auto end = std::chrono::steady_clock::now() + timeout;
  while (!pred()) {
    if (std::chrono::steady_clock::now() > end) return false;
    std::this_thread::sleep_for(std::chrono::milliseconds(5));
  }
  return true;
}

/// Which network a participant uses.
enum class Transport {
  kRos2,      ///< as a ROS 2 node: ROS_AUTOMATIC_DISCOVERY_RANGE and friends (ros2_discovery.hpp)
  kLoopback,  ///< shared memory + UDP on 127.0.0.1 only, unicast discovery (tests, one host)
  kLoopbackUdp,  ///< UDP on 127.0.0.1 only, no shared-memory transport (benchmarks)
  kUdp,          ///< Fast DDS's built-in transports on every interface (several hosts)
};

/// Parses "ros2", "loopback", "loopback-udp" or "udp"; throws std::invalid_argument otherwise.
Transport parse_transport(const std::string& name);
const char* to_string(Transport transport);

struct RuntimeOptions {
  int domain_id = 0;  ///< DDS domain, 0..232
  Transport transport = Transport::kLoopback;
  /// Data-sharing delivery (shared segments, no serialization) for writers and readers. Off when
  /// all peers live in this process: Fast DDS 2.9 then delivers intra-process without a copy, while
  /// data-sharing on would copy. On when peers live in other processes on this host.
  bool data_sharing = false;
  std::string name = "gpmppi";  ///< participant name, shown by discovery tools
  /// For a process of a launched stack: who launched it ("host pid N"), sent in the participant's
  /// user_data as gpmppi_stack=…; so that a second launch on the domain can name it. Empty for
  /// tools (record, play, topic).
  std::string stack;
  /// DDS-Security: off unless a keystore is given. Data-sharing is then off too (Fast DDS does not
  /// share protected data); intra-process delivery stays zero-copy (docs/security.md).
  Security security;
  /// Set on the participant as it is created, so that it misses no discovery (StatusMask::none:
  /// the participant's own events only).
  eprosima::fastdds::dds::DomainParticipantListener* listener = nullptr;
};

/// The gpmppi_stack value of a participant's user_data, or "" (not a stack's process).
std::string stack_of(const std::vector<unsigned char>& user_data);

/// Listens on domain for participant_wait and returns the stack value of the first participant
/// that belongs to a running stack, or "" when none answered.
std::string find_running_stack(const RuntimeOptions& probe,
                               std::chrono::milliseconds participant_wait);

/// Counts of (de)serializations done by gpmppi's type supports in this process. A zero-copy path
/// leaves both at zero; tests read them to prove it.
struct SerializationCounts {
  std::uint64_t serialized = 0;
  std::uint64_t deserialized = 0;
};
SerializationCounts serialization_counts();

namespace detail {
extern std::atomic<std::uint64_t> serialized;
extern std::atomic<std::uint64_t> deserialized;
}  // namespace detail

/// Owns one DomainParticipant. Construct one per process; throws std::runtime_error on failure.
class Runtime {
 public:
  explicit Runtime(RuntimeOptions options);
  /// A runtime without a participant, on which readers and writers are only counted: what a
  /// component built on it makes is its endpoints (docs/design.md, Components).
  struct Census {};
  explicit Runtime(Census);
  bool census() const { return participant_ == nullptr; }
  ~Runtime();
  Runtime(const Runtime&) = delete;
  Runtime& operator=(const Runtime&) = delete;

  const RuntimeOptions& options() const { return options_; }
  eprosima::fastdds::dds::DomainParticipant& participant() { return *participant_; }
  eprosima::fastdds::dds::Publisher& publisher() { return *publisher_; }
  eprosima::fastdds::dds::Subscriber& subscriber() { return *subscriber_; }

  /// The topic of that name, created (and its type registered) on first use.
  eprosima::fastdds::dds::Topic& topic(const std::string& name,
                                       const eprosima::fastdds::dds::TypeSupport& type);

  /// Why a reader or writer may have been refused, for its error message: "" without security.
  std::string why_refused() const;
  /// Called by every Reader and Writer made on this runtime; endpoints() lists them, in order.
  void note_endpoint(Endpoint::Kind kind, const std::string& topic);
  std::vector<Endpoint> endpoints() const;

 private:
  RuntimeOptions options_;
  eprosima::fastdds::dds::DomainParticipant* participant_ = nullptr;
  eprosima::fastdds::dds::Publisher* publisher_ = nullptr;
  eprosima::fastdds::dds::Subscriber* subscriber_ = nullptr;
  mutable std::mutex mutex_;
  std::map<std::string, eprosima::fastdds::dds::Topic*> topics_;
  std::vector<Endpoint> endpoints_;
};

}  // namespace gpmppi::runtime
