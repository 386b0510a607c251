#pragma once
// The participant options of a command that joins a running system from its own process (topic,
// record, play, bench realtime): data-sharing on, since the system runs in other processes.

#include <string>

#include "runtime/runtime.hpp"

namespace gpmppi::tools {

inline runtime::RuntimeOptions observer_options(int domain, const std::string& transport,
                                                const std::string& name) {
  runtime::RuntimeOptions o;
  o.domain_id = domain;
  o.transport = runtime::parse_transport(transport);
  o.data_sharing = true;
  o.name = "gpmppi/" + name;
  return o;
}

}  // namespace gpmppi::tools
