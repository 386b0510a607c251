// The keystore's identity certificate is checked before a launch starts (docs/security.md):
// certificates made here with OpenSSL, each wrong in one way.
#include <gtest/gtest.h>
#include <openssl/evp.h>
#include <openssl/pem.h>
#include <openssl/x509.h>

#include <cstdio>
#include <filesystem>
#include <fstream>

#include "runtime/dds/security.hpp"
#include "test_dir.hpp"

namespace gpmppi::runtime {
namespace {

namespace fs = std::filesystem;

EVP_PKEY* make_key() { return EVP_EC_gen("prime256v1"); }

// A certificate for key, valid from now + from_s to now + to_s, signed by signer.
X509* make_cert(EVP_PKEY* key, EVP_PKEY* signer, long from_s, long to_s) {
  X509* x = X509_new();
  ASN1_INTEGER_set(X509_get_serialNumber(x), 1);
  X509_gmtime_adj(X509_getm_notBefore(x), from_s);
  X509_gmtime_adj(X509_getm_notAfter(x), to_s);
  X509_set_pubkey(x, key);
  X509_NAME_add_entry_by_txt(X509_get_subject_name(x), "CN", MBSTRING_ASC,
                             reinterpret_cast<const unsigned char*>("test"), -1, -1, 0);
  X509_set_issuer_name(x, X509_get_subject_name(x));
  X509_sign(x, signer, EVP_sha256());
  return x;
}

void write_pem(const fs::path& path, X509* x) {
  std::FILE* f = std::fopen(path.c_str(), "w");
  PEM_write_X509(f, x);
  std::fclose(f);
  X509_free(x);
}

class Certificate : public ::testing::Test {
 protected:
  void SetUp() override {
    dir_ = testing::test_dir("gpmppi_certificate");
    security_ = {dir_.string(), "/gpmppi/nav"};
    enclave_ = dir_ / "enclaves" / "gpmppi" / "nav";
    fs::create_directories(enclave_);
    ca_key_ = make_key();
    key_ = make_key();
    write_pem(enclave_ / "identity_ca.cert.pem", make_cert(ca_key_, ca_key_, -3600, 86400));
  }
  void TearDown() override {
    EVP_PKEY_free(ca_key_);
    EVP_PKEY_free(key_);
    fs::remove_all(dir_);
  }
  std::string problem_with(X509* cert) {
    write_pem(enclave_ / "cert.pem", cert);
    return certificate_problem(security_);
  }
  fs::path dir_, enclave_;
  Security security_;
  EVP_PKEY *ca_key_ = nullptr, *key_ = nullptr;
};

TEST_F(Certificate, AGoodOneHasNoProblem) {
  EXPECT_EQ(problem_with(make_cert(key_, ca_key_, -60, 3600)), "");
}

TEST_F(Certificate, EachProblemIsNamedWithItsFile) {
  const std::string cert = (enclave_ / "cert.pem").string();
  EXPECT_EQ(problem_with(make_cert(key_, ca_key_, -7200, -3600)).rfind(cert + " expired on ", 0),
            0u);
  EXPECT_EQ(
      problem_with(make_cert(key_, ca_key_, 3600, 7200)).rfind(cert + " is not valid before ", 0),
      0u);
  EVP_PKEY* stranger = make_key();
  EXPECT_EQ(problem_with(make_cert(key_, stranger, -60, 3600)),
            cert + " is not signed by " + (enclave_ / "identity_ca.cert.pem").string());
  EVP_PKEY_free(stranger);
  std::ofstream(enclave_ / "cert.pem") << "garbage\n";
  EXPECT_EQ(certificate_problem(security_), cert + " is no PEM certificate");
}

}  // namespace
}  // namespace gpmppi::runtime
