#pragma once
// DDS-Security (docs/security.md): the keystore's layout, the governance and permissions documents
// `gpmppi security init` signs, and the properties that turn the plugins on for a participant.
// The layout is sros2's, so that a ROS 2 node given ROS_SECURITY_KEYSTORE and an enclave of ours
// joins the stack.

#include <string>
#include <vector>

namespace eprosima::fastdds::dds {
class DomainParticipantQos;
}  // namespace eprosima::fastdds::dds

namespace gpmppi::runtime {

struct LaunchFile;
class Registry;

/// A participant's identity: the keystore and its enclave in it ("/gpmppi/planner"). An empty
/// keystore: no security.
struct Security {
  std::string keystore;
  std::string enclave;
  bool enabled() const { return !keystore.empty(); }
};

/// The folder of an enclave: <keystore>/enclaves/gpmppi/planner for "/gpmppi/planner".
std::string enclave_dir(const Security& security);

/// The enclave name of a launch file's process entry.
std::string enclave_of_process(const std::string& process);

// The enclaves of what is not a launch file's process entry.
inline constexpr const char* kComposedEnclave = "/gpmppi/composed";  ///< a --composed launch
inline constexpr const char* kLauncherEnclave = "/gpmppi/launcher";  ///< its stack probe
inline constexpr const char* kTeleopEnclave = "/gpmppi/teleop";      ///< a joystick, an e-stop
inline constexpr const char* kObserverEnclave = "/gpmppi/observer";  ///< topic, record: read only
inline constexpr const char* kPlayerEnclave = "/gpmppi/player";      ///< play: the stack's inputs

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

/// What an enclave may do: DDS topic names or fnmatch patterns.
struct Grant {
  std::string enclave;
  std::vector<std::string> publish;
  std::vector<std::string> subscribe;
};

/// The grants of every enclave of these launch files: a process entry's are its components'
/// endpoints under their remaps; /gpmppi/composed has all of them; the launcher none; teleop may
/// publish rt/cmd_vel, rt/cmd_vel_teleop and rt/e_stop; observer may subscribe to any topic;
/// player may publish the stack's inputs (points, odometry, goal, clock) and read rt/cmd_vel.
/// Enclaves named by several entries get the union.
std::vector<Grant> grants_of(const std::vector<LaunchFile>& files, const Registry& registry);

/// The governance every participant of a keystore shares: no unauthenticated participant joins,
/// discovery and liveliness are encrypted, and on every topic reading and writing need a grant
/// and data and metadata are encrypted.
std::string governance_xml();

/// The permissions of one enclave: its subject "CN=<enclave>", the given domains, valid from
/// not_before to not_after ("YYYY-MM-DDTHH:MM:SS"), everything not granted denied.
std::string permissions_xml(const Grant& grant, int min_domain, int max_domain,
                            const std::string& not_before, const std::string& not_after);

}  // namespace gpmppi::runtime
