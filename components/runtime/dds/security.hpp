#pragma once
// DDS-Security (docs/security.md): an enclave's files in the keystore, its certificate check, and
// the properties that turn the plugins on for a participant.
// The layout is sros2's, so that a ROS 2 node given ROS_SECURITY_KEYSTORE and an enclave of ours
// joins the stack.

#include <string>
#include <vector>

namespace eprosima::fastdds::dds {
class DomainParticipantQos;
}  // namespace eprosima::fastdds::dds

namespace gpmppi::runtime {

/// A participant's identity: the keystore and its enclave in it ("/gpmppi/planner"). An empty
/// keystore: no security.
struct Security {
  std::string keystore;
  std::string enclave;
  bool enabled() const { return !keystore.empty(); }
};

/// The folder of an enclave: <keystore>/enclaves/gpmppi/planner for "/gpmppi/planner".
std::string enclave_dir(const Security& security);

/// The files an enclave's folder must hold, as rmw_fastrtps reads them.
const std::vector<std::string>& enclave_files();

/// The first file of enclave_files() the enclave's folder lacks, with the command that makes
/// it, or "" when it has them all.
std::string missing_enclave_file(const Security& security);

/// What is wrong with the enclave's identity certificate (cert.pem), checked against the
/// current time and its identity_ca.cert.pem, or "": not PEM, expired, not yet valid, or not
/// signed by that CA. Fast DDS finds each of these only when the participant is made.
std::string certificate_problem(const Security& security);

/// Sets the authentication (PKI-DH), access-control and crypto (AES-GCM) plugins and the
/// enclave's files on qos. Throws std::runtime_error with missing_enclave_file().
void apply_security(const Security& security, eprosima::fastdds::dds::DomainParticipantQos& qos);

}  // namespace gpmppi::runtime
