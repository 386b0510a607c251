#include "runtime/dds/security.hpp"

#include <openssl/pem.h>
#include <openssl/x509.h>

#include <cstdio>
#include <ctime>
#include <fastdds/dds/domain/qos/DomainParticipantQos.hpp>
#include <filesystem>
#include <memory>
#include <stdexcept>

namespace gpmppi::runtime {

namespace fs = std::filesystem;

std::string enclave_dir(const Security& security) {
  return (fs::path(security.keystore) / "enclaves" / fs::path(security.enclave).relative_path())
      .string();
}

const std::vector<std::string>& enclave_files() {
  static const std::vector<std::string> files{
      "identity_ca.cert.pem",    "cert.pem",       "key.pem",
      "permissions_ca.cert.pem", "governance.p7s", "permissions.p7s"};
  return files;
}

std::string missing_enclave_file(const Security& security) {
  const std::string dir = enclave_dir(security);
  for (const std::string& f : enclave_files()) {
    if (!fs::exists(fs::path(dir) / f)) {
      return "keystore " + security.keystore + ": enclave " + security.enclave + " has no " + f +
             " (make it with: gpmppi security init " + security.keystore + " --launch <file>)";
    }
  }
  return "";
}

namespace {

struct X509Deleter {
  void operator()(X509* x) const { X509_free(x); }
};
using X509Ptr = std::unique_ptr<X509, X509Deleter>;

X509Ptr read_certificate(const fs::path& path) {
  std::FILE* f = std::fopen(path.c_str(), "r");
  if (f == nullptr) return nullptr;
  X509Ptr cert(PEM_read_X509(f, nullptr, nullptr, nullptr));
  std::fclose(f);
  return cert;
}

std::string time_text(const ASN1_TIME* t) {
  std::tm tm{};
  if (ASN1_TIME_to_tm(t, &tm) != 1) return "?";
  char text[32];
  std::strftime(text, sizeof text, "%Y-%m-%d %H:%M:%S UTC", &tm);
  return text;
}

}  // namespace

std::string certificate_problem(const Security& security) {
  const fs::path dir = enclave_dir(security);
  const fs::path cert_path = dir / "cert.pem", ca_path = dir / "identity_ca.cert.pem";
  const X509Ptr cert = read_certificate(cert_path), ca = read_certificate(ca_path);
  if (!cert) return cert_path.string() + " is no PEM certificate";
  if (!ca) return ca_path.string() + " is no PEM certificate";
  if (X509_cmp_current_time(X509_get0_notAfter(cert.get())) < 0) {
    return cert_path.string() + " expired on " + time_text(X509_get0_notAfter(cert.get()));
  }
  if (X509_cmp_current_time(X509_get0_notBefore(cert.get())) > 0) {
    return cert_path.string() + " is not valid before " +
           time_text(X509_get0_notBefore(cert.get()));
  }
  if (X509_verify(cert.get(), X509_get0_pubkey(ca.get())) != 1) {
    return cert_path.string() + " is not signed by " + ca_path.string();
  }
  return "";
}

void apply_security(const Security& security, eprosima::fastdds::dds::DomainParticipantQos& qos) {
  if (const std::string missing = missing_enclave_file(security); !missing.empty()) {
    throw std::runtime_error(missing);
  }
  const std::string dir = enclave_dir(security);
  auto file = [&](const std::string& name) {
    return "file://" + fs::absolute(fs::path(dir) / name).string();
  };
  auto& p = qos.properties().properties();
  p.emplace_back("dds.sec.auth.plugin", "builtin.PKI-DH");
  p.emplace_back("dds.sec.auth.builtin.PKI-DH.identity_ca", file("identity_ca.cert.pem"));
  p.emplace_back("dds.sec.auth.builtin.PKI-DH.identity_certificate", file("cert.pem"));
  p.emplace_back("dds.sec.auth.builtin.PKI-DH.private_key", file("key.pem"));
  p.emplace_back("dds.sec.access.plugin", "builtin.Access-Permissions");
  p.emplace_back("dds.sec.access.builtin.Access-Permissions.permissions_ca",
                 file("permissions_ca.cert.pem"));
  p.emplace_back("dds.sec.access.builtin.Access-Permissions.governance", file("governance.p7s"));
  p.emplace_back("dds.sec.access.builtin.Access-Permissions.permissions", file("permissions.p7s"));
  p.emplace_back("dds.sec.crypto.plugin", "builtin.AES-GCM-GMAC");
}

}  // namespace gpmppi::runtime
