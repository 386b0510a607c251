#pragma once
// The keystore's documents for a set of launch files (docs/security.md): each process's enclave,
// what it may publish and subscribe to, and the governance and permissions `gpmppi security init`
// signs.

#include <string>
#include <vector>

namespace gpmppi::runtime {

struct LaunchFile;
class Registry;

/// The enclave name of a launch file's process entry.
std::string enclave_of_process(const std::string& process);

// The enclaves of what is not a launch file's process entry.
inline constexpr const char* kComposedEnclave = "/gpmppi/composed";  ///< a --composed launch
inline constexpr const char* kLauncherEnclave = "/gpmppi/launcher";  ///< its stack probe
inline constexpr const char* kTeleopEnclave = "/gpmppi/teleop";      ///< a joystick, an e-stop
inline constexpr const char* kObserverEnclave = "/gpmppi/observer";  ///< topic, record: read only
inline constexpr const char* kPlayerEnclave = "/gpmppi/player";      ///< play: the stack's inputs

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
