#pragma once
// The participant options of a command that joins a running system from its own process (topic,
// record, play, bench realtime): data-sharing on, since the system runs in other processes.
// Under DDS-Security (docs/security.md) the identity comes from ROS 2's variables:
// ROS_SECURITY_ENABLE=true, ROS_SECURITY_KEYSTORE, and ROS_SECURITY_ENCLAVE_OVERRIDE (else the
// command's own enclave: /gpmppi/observer, or /gpmppi/player for play).

#include <cstdlib>
#include <string>

#include "runtime/dds/runtime.hpp"
#include "runtime/launch/keystore.hpp"

namespace gpmppi::tools {

inline runtime::RuntimeOptions observer_options(
    int domain, const std::string& transport, const std::string& name,
    const std::string& enclave = runtime::kObserverEnclave) {
  runtime::RuntimeOptions o;
  o.domain_id = domain;
  o.transport = runtime::parse_transport(transport);
  o.data_sharing = true;
  o.name = "gpmppi/" + name;
  const auto env = [](const char* n) {
    const char* v = std::getenv(n);
    return std::string(v == nullptr ? "" : v);
  };
  if (env("ROS_SECURITY_ENABLE") == "true" && !env("ROS_SECURITY_KEYSTORE").empty()) {
    const std::string override_enclave = env("ROS_SECURITY_ENCLAVE_OVERRIDE");
    o.security = {env("ROS_SECURITY_KEYSTORE"),
                  override_enclave.empty() ? enclave : override_enclave};
  }
  return o;
}

}  // namespace gpmppi::tools
