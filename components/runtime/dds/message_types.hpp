#pragma once
// Maps each message type to its generated PubSubType and wraps it to count (de)serializations.
// Includes every generated header: include it only from .cpp files.

#include <cstring>
#include <fastdds/dds/topic/TypeSupport.hpp>
#include <stdexcept>
#include <string>
#include <type_traits>

#include "builtin_interfaces/msg/TimePubSubTypes.h"
#include "geometry_msgs/msg/PoseStampedPubSubTypes.h"
#include "geometry_msgs/msg/TwistPubSubTypes.h"
#include "geometry_msgs/msg/TwistStampedPubSubTypes.h"
#include "gpmppi_bench/msg/BlobPubSubTypes.h"
#include "gpmppi_msgs/msg/ClockPubSubTypes.h"
#include "gpmppi_msgs/msg/CostmapPubSubTypes.h"
#include "gpmppi_msgs/msg/DiagnosticsPubSubTypes.h"
#include "gpmppi_msgs/msg/EpisodePubSubTypes.h"
#include "gpmppi_msgs/msg/GoalPubSubTypes.h"
#include "gpmppi_msgs/msg/OdometryPubSubTypes.h"
#include "gpmppi_msgs/msg/PlanPubSubTypes.h"
#include "gpmppi_msgs/msg/PointCloudPubSubTypes.h"
#include "gpmppi_msgs/msg/SubgoalPubSubTypes.h"
#include "gpmppi_msgs/msg/SurfacePubSubTypes.h"
#include "nav_msgs/msg/OccupancyGridPubSubTypes.h"
#include "nav_msgs/msg/OdometryPubSubTypes.h"
#include "nav_msgs/msg/PathPubSubTypes.h"
#include "rosgraph_msgs/msg/ClockPubSubTypes.h"
#include "runtime/dds/runtime.hpp"
#include "sensor_msgs/msg/PointCloud2PubSubTypes.h"
#include "std_msgs/msg/BoolPubSubTypes.h"
#include "tf2_msgs/msg/TFMessagePubSubTypes.h"
#include "visualization_msgs/msg/MarkerArrayPubSubTypes.h"

namespace gpmppi::runtime {

template <class T>
struct PubSubTypeOf;

// X(message type, generated PubSubType, plain)
#define GPMPPI_MESSAGE_TYPES(X)                                                                  \
  X(gpmppi_msgs::msg::PointCloud, gpmppi_msgs::msg::PointCloudPubSubType, true)                  \
  X(gpmppi_msgs::msg::Odometry, gpmppi_msgs::msg::OdometryPubSubType, true)                      \
  X(gpmppi_msgs::msg::Episode, gpmppi_msgs::msg::EpisodePubSubType, true)                        \
  X(gpmppi_msgs::msg::Goal, gpmppi_msgs::msg::GoalPubSubType, true)                              \
  X(gpmppi_msgs::msg::Costmap, gpmppi_msgs::msg::CostmapPubSubType, true)                        \
  X(gpmppi_msgs::msg::Subgoal, gpmppi_msgs::msg::SubgoalPubSubType, true)                        \
  X(gpmppi_msgs::msg::Plan, gpmppi_msgs::msg::PlanPubSubType, true)                              \
  X(gpmppi_msgs::msg::Surface, gpmppi_msgs::msg::SurfacePubSubType, true)                        \
  X(gpmppi_msgs::msg::Clock, gpmppi_msgs::msg::ClockPubSubType, true)                            \
  X(gpmppi_msgs::msg::Diagnostics, gpmppi_msgs::msg::DiagnosticsPubSubType, true)                \
  X(geometry_msgs::msg::Twist, geometry_msgs::msg::TwistPubSubType, true)                        \
  X(gpmppi_bench::msg::Blob4K, gpmppi_bench::msg::Blob4KPubSubType, true)                        \
  X(gpmppi_bench::msg::Blob64K, gpmppi_bench::msg::Blob64KPubSubType, true)                      \
  X(gpmppi_bench::msg::Blob1M, gpmppi_bench::msg::Blob1MPubSubType, true)                        \
  X(gpmppi_bench::msg::Blob4M, gpmppi_bench::msg::Blob4MPubSubType, true)                        \
  X(geometry_msgs::msg::PoseStamped, geometry_msgs::msg::PoseStampedPubSubType, false)           \
  X(sensor_msgs::msg::PointCloud2, sensor_msgs::msg::PointCloud2PubSubType, false)               \
  X(nav_msgs::msg::Odometry, nav_msgs::msg::OdometryPubSubType, false)                           \
  X(nav_msgs::msg::OccupancyGrid, nav_msgs::msg::OccupancyGridPubSubType, false)                 \
  X(nav_msgs::msg::Path, nav_msgs::msg::PathPubSubType, false)                                   \
  X(rosgraph_msgs::msg::Clock, rosgraph_msgs::msg::ClockPubSubType, false)                       \
  X(geometry_msgs::msg::TwistStamped, geometry_msgs::msg::TwistStampedPubSubType, false)         \
  X(tf2_msgs::msg::TFMessage, tf2_msgs::msg::TFMessagePubSubType, false)                         \
  X(visualization_msgs::msg::MarkerArray, visualization_msgs::msg::MarkerArrayPubSubType, false) \
  X(std_msgs::msg::Bool, std_msgs::msg::BoolPubSubType, false)

#define GPMPPI_PUBSUB_TRAIT(type, pubsub, plain) \
  template <>                                    \
  struct PubSubTypeOf<type> {                    \
    using Type = pubsub;                         \
    static constexpr bool kPlain = plain;        \
  };
GPMPPI_MESSAGE_TYPES(GPMPPI_PUBSUB_TRAIT)
#undef GPMPPI_PUBSUB_TRAIT

/// True for types that travel as raw memory (loans, zero-copy).
template <class T>
inline constexpr bool kIsPlain = PubSubTypeOf<T>::kPlain;

/// The generated type support, counting every (de)serialization.
template <class T>
class CountingPubSubType : public PubSubTypeOf<T>::Type {
 public:
  using Base = typename PubSubTypeOf<T>::Type;
  bool serialize(void* data, eprosima::fastrtps::rtps::SerializedPayload_t* payload) override {
    detail::serialized.fetch_add(1, std::memory_order_relaxed);
    return Base::serialize(data, payload);
  }
  bool deserialize(eprosima::fastrtps::rtps::SerializedPayload_t* payload, void* data) override {
    detail::deserialized.fetch_add(1, std::memory_order_relaxed);
    return Base::deserialize(payload, data);
  }
};

/// A TypeSupport for T. For a plain type, refuses (std::logic_error) a C++ layout that differs from
/// its CDR layout: fastddsgen 2.3's is_plain() ignores padding, and such a type would corrupt
/// memory.
template <class T>
eprosima::fastdds::dds::TypeSupport make_type_support() {
  if constexpr (kIsPlain<T>) {
    static_assert(std::is_standard_layout_v<T>);
    static_assert(alignof(T) <= 8);
    if (sizeof(T) != T::getMaxCdrSerializedSize()) {
      throw std::logic_error("message type " + std::string(typeid(T).name()) + " has " +
                             std::to_string(sizeof(T)) + " bytes in C++ but " +
                             std::to_string(T::getMaxCdrSerializedSize()) +
                             " in CDR: add explicit padding to its IDL");
    }
  }
  return eprosima::fastdds::dds::TypeSupport(new CountingPubSubType<T>());
}

/// Serializes m as the wire has it (CDR with its encapsulation header) into payload, which grows
/// as needed and can be reused message to message. False when serialization fails.
template <class T>
bool to_cdr(const T& m, eprosima::fastrtps::rtps::SerializedPayload_t& payload) {
  // One per thread: constructing the type support allocates, and the recorder calls this for
  // every message.
  thread_local typename PubSubTypeOf<T>::Type pubsub;
  const std::uint32_t need = pubsub.getSerializedSizeProvider(const_cast<T*>(&m))();
  if (payload.max_size < need) payload.reserve(need);
  // CDR's alignment padding is skipped, not written: zeroed, the same message gives the same
  // bytes whatever the buffer held before (a recording is reproducible byte for byte).
  std::memset(payload.data, 0, need);
  payload.length = 0;
  payload.pos = 0;
  return pubsub.serialize(const_cast<T*>(&m), &payload);
}

/// Deserializes CDR bytes (as to_cdr writes them) into out, through payload (reused, grows).
template <class T>
bool from_cdr(const void* data, std::size_t size, T& out,
              eprosima::fastrtps::rtps::SerializedPayload_t& payload) {
  if (payload.max_size < size) payload.reserve(static_cast<std::uint32_t>(size));
  std::memcpy(payload.data, data, size);
  payload.length = static_cast<std::uint32_t>(size);
  payload.pos = 0;
  thread_local typename PubSubTypeOf<T>::Type pubsub;  // as in to_cdr
  return pubsub.deserialize(&payload, &out);
}

}  // namespace gpmppi::runtime
