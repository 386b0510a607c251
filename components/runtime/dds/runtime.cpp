#include "runtime/dds/runtime.hpp"

#include <fastdds/rtps/transport/UDPv4TransportDescriptor.h>
#include <fastdds/rtps/transport/shared_mem/SharedMemTransportDescriptor.h>
#include <fastrtps/utils/IPLocator.h>

#include <condition_variable>
#include <fastdds/dds/domain/DomainParticipant.hpp>
#include <fastdds/dds/domain/DomainParticipantFactory.hpp>
#include <fastdds/dds/domain/DomainParticipantListener.hpp>
#include <fastdds/dds/publisher/Publisher.hpp>
#include <fastdds/dds/subscriber/Subscriber.hpp>
#include <fastdds/dds/topic/Topic.hpp>
#include <fastdds/dds/topic/TypeSupport.hpp>
#include <stdexcept>

#include "config/enum_names.hpp"
#include "runtime/dds/ros2_discovery.hpp"

namespace gpmppi::runtime {

namespace dds = eprosima::fastdds::dds;
namespace rtps = eprosima::fastdds::rtps;
using eprosima::fastrtps::rtps::IPLocator;
using eprosima::fastrtps::rtps::Locator_t;

namespace detail {
std::atomic<std::uint64_t> serialized{0};
std::atomic<std::uint64_t> deserialized{0};
}  // namespace detail

SerializationCounts serialization_counts() {
  return {detail::serialized.load(), detail::deserialized.load()};
}

namespace {
const config::EnumNames<Transport>& transport_names() {
  static const config::EnumNames<Transport> names{"transport",
                                                  {"ros2", "loopback", "loopback-udp", "udp"}};
  return names;
}
}  // namespace

Transport parse_transport(const std::string& name) { return transport_names().parse(name); }

const char* to_string(Transport transport) { return transport_names()(transport).c_str(); }

namespace {

constexpr std::uint32_t kSocketBuffer = 4u << 20;    // large samples over UDP need deep buffers
constexpr std::uint32_t kShmSegment = 16u << 20;     // holds several 4 MiB samples in flight
constexpr std::uint32_t kMaxLocalParticipants = 32;  // unicast discovery probes this many ports

Locator_t loopback_locator() {
  Locator_t locator;
  locator.kind = LOCATOR_KIND_UDPv4;
  IPLocator::setIPv4(locator, 127, 0, 0, 1);
  locator.port = 0;  // filled in by Fast DDS from the domain and participant id
  return locator;
}

void configure_loopback(dds::DomainParticipantQos& qos, bool with_shm) {
  auto& transport = qos.transport();
  transport.use_builtin_transports = false;
  transport.user_transports.clear();
  if (with_shm) {
    auto shm = std::make_shared<rtps::SharedMemTransportDescriptor>();
    shm->segment_size(kShmSegment);
    shm->max_message_size(kShmSegment / 4);
    transport.user_transports.push_back(shm);
  }
  auto udp = std::make_shared<rtps::UDPv4TransportDescriptor>();
  udp->interfaceWhiteList = {"127.0.0.1"};
  udp->sendBufferSize = kSocketBuffer;
  udp->receiveBufferSize = kSocketBuffer;
  udp->maxInitialPeersRange = kMaxLocalParticipants;
  transport.user_transports.push_back(udp);
  transport.send_socket_buffer_size = kSocketBuffer;
  transport.listen_socket_buffer_size = kSocketBuffer;

  // Unicast discovery on loopback only: giving a metatraffic unicast locator leaves the multicast
  // list empty, so nothing is ever sent to a multicast group.
  auto& builtin = qos.wire_protocol().builtin;
  builtin.metatrafficUnicastLocatorList.clear();
  builtin.metatrafficMulticastLocatorList.clear();
  builtin.metatrafficUnicastLocatorList.push_back(loopback_locator());
  builtin.initialPeersList.clear();
  builtin.initialPeersList.push_back(loopback_locator());
  builtin.avoid_builtin_multicast = true;
  builtin.discovery_config.leaseDuration_announcementperiod = {1, 0};
}

// ROS 2 Jazzy's rmw_fastrtps for each range, except that LOCALHOST without static peers keeps
// every socket on 127.0.0.1 (configure_loopback), and OFF does too, with nobody to announce to.
void configure_ros2(dds::DomainParticipantQos& qos, const Ros2Discovery& discovery) {
  const std::vector<std::string> peers = peer_addresses(discovery);
  auto& builtin = qos.wire_protocol().builtin;
  auto add_peer = [&](const std::string& address) {
    Locator_t locator;
    IPLocator::setIPv4(locator, address);
    builtin.initialPeersList.push_back(locator);
  };
  switch (discovery.range) {
    case DiscoveryRange::kOff:
      configure_loopback(qos, true);
      builtin.initialPeersList.clear();
      break;
    case DiscoveryRange::kLocalhost:
      configure_loopback(qos, true);
      if (peers.empty()) break;
      // Peers on other hosts: listen on every interface, announce to this host and to them by
      // unicast, never by multicast.
      static_cast<rtps::UDPv4TransportDescriptor&>(*qos.transport().user_transports.back())
          .interfaceWhiteList.clear();
      builtin.metatrafficUnicastLocatorList.clear();
      builtin.metatrafficUnicastLocatorList.push_back(Locator_t{});
      for (const auto& p : peers) add_peer(p);
      break;
    case DiscoveryRange::kSubnet:
      if (peers.empty()) break;
      // Initial peers replace the multicast announcement unless it is listed too.
      for (const auto& p : peers) add_peer(p);
      add_peer("239.255.0.1");
      break;
    case DiscoveryRange::kSystemDefault:
      break;
  }
}

}  // namespace

Runtime::Runtime(RuntimeOptions options) : options_(std::move(options)) {
  if (options_.domain_id < 0 || options_.domain_id > 232) {
    throw std::invalid_argument("domain_id (" + std::to_string(options_.domain_id) +
                                ") must be in 0..232");
  }
  auto* factory = dds::DomainParticipantFactory::get_instance();
  // Load the user's XML profiles (if any) before reading the defaults: copying the defaults first
  // would ignore them.
  factory->load_profiles();
  dds::DomainParticipantQos qos = factory->get_default_participant_qos();
  qos.name(options_.name);
  // ROS 2 reads the enclave from user_data (key=value; pairs); without it rmw drops our
  // participant.
  std::string user_data =
      "enclave=" + (options_.security.enabled() ? options_.security.enclave : "/") + ";";
  if (!options_.stack.empty()) user_data += "gpmppi_stack=" + options_.stack + ";";
  qos.user_data().data_vec(
      std::vector<eprosima::fastrtps::rtps::octet>(user_data.begin(), user_data.end()));
  qos.wire_protocol().builtin.typelookup_config.use_client = false;
  qos.wire_protocol().builtin.typelookup_config.use_server = false;
  switch (options_.transport) {
    case Transport::kRos2:
      configure_ros2(qos, read_ros2_discovery());
      break;
    case Transport::kLoopback:
      configure_loopback(qos, true);
      break;
    case Transport::kLoopbackUdp:
      configure_loopback(qos, false);
      break;
    case Transport::kUdp:
      break;
  }
  if (options_.security.enabled()) apply_security(options_.security, qos);
  participant_ = factory->create_participant(options_.domain_id, qos, options_.listener,
                                             dds::StatusMask::none());
  if (participant_ == nullptr) {
    throw std::runtime_error(
        "cannot create a DDS participant on domain " + std::to_string(options_.domain_id) +
        (options_.security.enabled()
             ? " with enclave " + options_.security.enclave + " of keystore " +
                   options_.security.keystore + " (its certificate or signed files do not verify)"
             : ""));
  }
  publisher_ = participant_->create_publisher(dds::PUBLISHER_QOS_DEFAULT);
  subscriber_ = participant_->create_subscriber(dds::SUBSCRIBER_QOS_DEFAULT);
  if (publisher_ == nullptr || subscriber_ == nullptr) {
    // The destructor does not run for a constructor that throws: the participant goes here.
    participant_->delete_contained_entities();
    factory->delete_participant(participant_);
    participant_ = nullptr;
    throw std::runtime_error("cannot create a DDS publisher or subscriber");
  }
}

std::string stack_of(const std::vector<unsigned char>& user_data) {
  const std::string text(user_data.begin(), user_data.end());
  const std::string key = "gpmppi_stack=";
  const auto at = text.find(key);
  if (at == std::string::npos || (at > 0 && text[at - 1] != ';')) return "";
  const auto end = text.find(';', at);
  return text.substr(at + key.size(), end == std::string::npos ? end : end - at - key.size());
}

namespace {

struct StackProbe : dds::DomainParticipantListener {
  void on_participant_discovery(
      dds::DomainParticipant*, eprosima::fastrtps::rtps::ParticipantDiscoveryInfo&& info) override {
    using S = eprosima::fastrtps::rtps::ParticipantDiscoveryInfo;
    if (info.status != S::DISCOVERED_PARTICIPANT) return;
    const std::string s = stack_of(info.info.m_userData.data_vec());
    if (s.empty()) return;
    std::lock_guard lock(mutex);
    if (found.empty()) found = s;
    cv.notify_all();
  }
  std::mutex mutex;
  std::condition_variable cv;
  std::string found;
};

}  // namespace

std::string find_running_stack(const RuntimeOptions& probe,
                               std::chrono::milliseconds participant_wait) {
  StackProbe listener;
  RuntimeOptions o = probe;
  o.listener = &listener;
  Runtime runtime(o);
  std::string found;
  {
    std::unique_lock lock(listener.mutex);
    listener.cv.wait_for(lock, participant_wait, [&] { return !listener.found.empty(); });
    found = listener.found;
  }
  runtime.participant().set_listener(nullptr);
  return found;
}

Runtime::Runtime(Census) {}

Runtime::~Runtime() {
  if (participant_ == nullptr) return;
  participant_->delete_contained_entities();
  dds::DomainParticipantFactory::get_instance()->delete_participant(participant_);
}

dds::Topic& Runtime::topic(const std::string& name, const dds::TypeSupport& type) {
  std::lock_guard lock(mutex_);
  if (auto it = topics_.find(name); it != topics_.end()) {
    // One name, one type (DDS allows no other): a second type would read the first's bytes.
    if (it->second->get_type_name() != type.get_type_name()) {
      throw std::runtime_error("topic " + name + " carries " + it->second->get_type_name() +
                               " in this process, not " + type.get_type_name());
    }
    return *it->second;
  }
  dds::TypeSupport copy = type;
  if (participant_->find_type(copy.get_type_name()).empty() &&
      copy.register_type(participant_) != eprosima::fastrtps::types::ReturnCode_t::RETCODE_OK) {
    throw std::runtime_error("cannot register type " + copy.get_type_name());
  }
  dds::Topic* topic =
      participant_->create_topic(name, copy.get_type_name(), dds::TOPIC_QOS_DEFAULT);
  if (topic == nullptr) throw std::runtime_error("cannot create topic " + name);
  topics_.emplace(name, topic);
  return *topic;
}

std::string Runtime::why_refused() const {
  if (!options_.security.enabled()) return "";
  return " (not granted to enclave " + options_.security.enclave +
         " by its permissions? docs/security.md)";
}

void Runtime::note_endpoint(Endpoint::Kind kind, const std::string& topic) {
  std::lock_guard lock(mutex_);
  endpoints_.push_back({kind, topic});
}

std::vector<Endpoint> Runtime::endpoints() const {
  std::lock_guard lock(mutex_);
  return endpoints_;
}

}  // namespace gpmppi::runtime
