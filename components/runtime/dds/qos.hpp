#pragma once
// Named QoS profiles (docs/design.md, Topics). Every writer and reader takes its QoS from one of
// these.

#include <fastdds/dds/publisher/qos/DataWriterQos.hpp>
#include <fastdds/dds/subscriber/qos/DataReaderQos.hpp>
#include <string>

namespace gpmppi::runtime {

enum class QosProfile {
  kStream,   ///< points, odom, clock, costmap, subgoal, surface, plan: reliable, volatile, last 4
  kLatched,  ///< goal: reliable, transient-local, last 1, so a late joiner gets it
  kCommand,  ///< cmd_vel: reliable, volatile, last 1 (a default ROS 2 subscriber matches it)
  /// A robot's sensors at the stack's edge: best effort, volatile, last 5 (ROS 2's sensor-data
  /// profile), so that a reader matches best-effort and reliable publishers alike.
  kSensorData,
};

/// History depth of a profile.
int depth(QosProfile profile);

/// Writer QoS with a bounded loan pool: depth + loans in flight, never the KEEP_ALL default of
/// 5,000.
eprosima::fastdds::dds::DataWriterQos writer_qos(QosProfile profile, bool data_sharing);
/// history > 0 keeps that many samples instead of the profile's depth (a recorder must not lose
/// what a slow take lets pile up).
eprosima::fastdds::dds::DataReaderQos reader_qos(QosProfile profile, bool data_sharing,
                                                 int history = 0);

/// The line printed when Fast DDS finds a peer's QoS incompatible with a reader's or writer's on
/// topic (policy: the last policy Fast DDS found at odds), so that a mismatch is named, not silent.
std::string incompatible_qos_message(const std::string& topic, bool reader,
                                     eprosima::fastdds::dds::QosPolicyId_t policy);

}  // namespace gpmppi::runtime
