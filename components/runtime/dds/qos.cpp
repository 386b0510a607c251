#include "runtime/dds/qos.hpp"

#include <map>

namespace gpmppi::runtime {

namespace dds = eprosima::fastdds::dds;

namespace {
// Loans a writer may hold at once beyond its history (one being filled, one being sent).
constexpr int kExtraLoans = 2;

template <class Qos>
void common(Qos& qos, QosProfile profile, bool data_sharing) {
  qos.reliability().kind = profile == QosProfile::kSensorData ? dds::BEST_EFFORT_RELIABILITY_QOS
                                                              : dds::RELIABLE_RELIABILITY_QOS;
  qos.durability().kind = profile == QosProfile::kLatched ? dds::TRANSIENT_LOCAL_DURABILITY_QOS
                                                          : dds::VOLATILE_DURABILITY_QOS;
  qos.history().kind = dds::KEEP_LAST_HISTORY_QOS;
  qos.history().depth = depth(profile);
  qos.resource_limits().max_instances = 1;
  if (data_sharing) {
    qos.data_sharing().automatic();
  } else {
    qos.data_sharing().off();
  }
}
}  // namespace

int depth(QosProfile profile) {
  switch (profile) {
    case QosProfile::kStream:
      return 4;
    case QosProfile::kLatched:
      return 1;
    case QosProfile::kCommand:
      return 1;
    case QosProfile::kSensorData:
      return 5;
  }
  return 1;
}

dds::DataWriterQos writer_qos(QosProfile profile, bool data_sharing) {
  dds::DataWriterQos qos = dds::DATAWRITER_QOS_DEFAULT;
  common(qos, profile, data_sharing);
  const int d = depth(profile);
  qos.resource_limits().max_samples = d + kExtraLoans;
  qos.resource_limits().max_samples_per_instance = d + kExtraLoans;
  qos.resource_limits().allocated_samples = d + kExtraLoans;
  qos.resource_limits().extra_samples = kExtraLoans;
  qos.reliable_writer_qos().times.heartbeatPeriod = {0, 100'000'000};
  // Writers keep their last samples (transient-local; a volatile reader still gets only what
  // comes after it matched). A volatile writer drops each sample once all readers acknowledged
  // it, which can be out of its history's order while a reader is matching; Fast DDS 2.9's
  // data-sharing pool frees slots only in that order, so it ran dry and refused every loan from
  // about the 8th sample (13 of 40 split realtime launches; none of 40 since). Commands stay
  // volatile: a late transient-local reader must never be handed an old command.
  if (profile != QosProfile::kCommand) qos.durability().kind = dds::TRANSIENT_LOCAL_DURABILITY_QOS;
  return qos;
}

dds::DataReaderQos reader_qos(QosProfile profile, bool data_sharing, int history) {
  dds::DataReaderQos qos = dds::DATAREADER_QOS_DEFAULT;
  common(qos, profile, data_sharing);
  qos.history().depth = history > 0 ? history : depth(profile);
  // No bound on the reader's caches (0: unlimited); the history still keeps only its depth. Fast
  // DDS 2.9 loses a cache whenever keep-last drops an arriving sample older than all it holds
  // (two writers out of step), so a bounded reader ran out; a data-sharing reader then refuses
  // the next sample and its listener thread reads that sample again forever: the reader receives
  // nothing more, a core spins, and deleting the reader hangs (docs/design.md, QoS).
  qos.resource_limits().max_samples = 0;
  qos.resource_limits().max_samples_per_instance = 0;
  qos.resource_limits().allocated_samples = depth(profile);  // a deeper history grows on use
  return qos;
}

std::string incompatible_qos_message(const std::string& topic, bool reader,
                                     dds::QosPolicyId_t policy) {
  static const std::map<dds::QosPolicyId_t, std::string> kNames{
      {dds::DURABILITY_QOS_POLICY_ID,
       "durability (a transient-local reader needs a transient-local writer)"},
      {dds::RELIABILITY_QOS_POLICY_ID, "reliability (a reliable reader needs a reliable writer)"},
      {dds::DEADLINE_QOS_POLICY_ID, "deadline"},
      {dds::LIVELINESS_QOS_POLICY_ID, "liveliness"},
      {dds::OWNERSHIP_QOS_POLICY_ID, "ownership"},
      {dds::DATAREPRESENTATION_QOS_POLICY_ID, "data representation (XCDR1 and XCDR2)"}};
  const auto it = kNames.find(policy);
  const std::string name =
      it != kNames.end() ? it->second : "policy " + std::to_string(static_cast<int>(policy));
  return std::string("gpmppi: the ") + (reader ? "reader" : "writer") + " on " + topic +
         " cannot match a " + (reader ? "writer" : "reader") + ": incompatible QoS, " + name;
}

}  // namespace gpmppi::runtime
