#pragma once
// `gpmppi security init` (docs/security.md), and the keystore it makes for others (bench dds).

#include <string>
#include <vector>

#include "runtime/launch/keystore.hpp"

namespace gpmppi::tools {

/// Makes (or completes) a keystore: its CA unless it has one, the signed governance, and for
/// each grant an identity and signed permissions in its enclave's folder. Throws
/// std::runtime_error with openssl's words when a step fails.
void make_keystore(const std::string& keystore, const std::vector<runtime::Grant>& grants,
                   bool verbose);

}  // namespace gpmppi::tools
