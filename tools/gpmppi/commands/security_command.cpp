// `gpmppi security init DIR`: a test keystore for DDS-Security (docs/security.md). One CA signs
// every identity and the governance and permissions documents; each enclave gets the files
// rmw_fastrtps reads, in sros2's layout.
#include "commands/security_command.hpp"

#include <sys/wait.h>
#include <unistd.h>

#include <chrono>
#include <ctime>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <sstream>
#include <stdexcept>
#include <vector>

#include "command.hpp"
#include "exec_child.hpp"
#include "runtime/component/registry.hpp"
#include "runtime/dds/security.hpp"
#include "runtime/launch/keystore.hpp"
#include "runtime/launch/launch_file.hpp"

namespace gpmppi::tools {

namespace rt = gpmppi::runtime;
namespace fs = std::filesystem;

namespace {

constexpr int kValidDays = 3650;

// Runs openssl with args (no shell); throws with what it printed when it fails.
void openssl(const std::vector<std::string>& args) {
  const fs::path errors =
      fs::temp_directory_path() / ("gpmppi_openssl_" + std::to_string(getpid()));
  const pid_t pid = fork();
  if (pid == 0) {
    std::FILE* e = std::freopen(errors.c_str(), "w", stderr);
    if (e == nullptr) _exit(126);
    std::vector<std::string> all = {"openssl"};
    all.insert(all.end(), args.begin(), args.end());
    exec_child("openssl", std::move(all));
  }
  int status = 0;
  waitpid(pid, &status, 0);
  std::ifstream in(errors);
  std::stringstream said;
  said << in.rdbuf();
  fs::remove(errors);
  if (!WIFEXITED(status) || WEXITSTATUS(status) != 0) {
    std::string command = "openssl";
    for (const auto& a : args) command += " " + a;
    throw std::runtime_error(command + " failed" +
                             (WIFEXITED(status) && WEXITSTATUS(status) == 127
                                  ? " (is openssl installed? tools/setup installs it)"
                                  : ": " + said.str()));
  }
}

void write_file(const fs::path& path, const std::string& text) {
  std::ofstream out(path);
  out << text;
  if (!out) throw std::runtime_error("cannot write " + path.string());
}

std::string utc(std::chrono::system_clock::time_point t) {
  const std::time_t s = std::chrono::system_clock::to_time_t(t);
  std::tm tm{};
  gmtime_r(&s, &tm);
  char text[32];
  std::strftime(text, sizeof text, "%Y-%m-%dT%H:%M:%S", &tm);
  return text;
}

// openssl's -subj separates attributes with '/': an enclave's slashes are escaped.
std::string subject_escaped(const std::string& enclave) {
  std::string out;
  for (char c : enclave) {
    if (c == '/' || c == '\\') out += '\\';
    out += c;
  }
  return out;
}

void link(const fs::path& target, const fs::path& link_path) {
  fs::remove(link_path);
  fs::create_symlink(fs::relative(target, link_path.parent_path()), link_path);
}

struct InitOptions {
  std::string dir;
  std::vector<std::string> launch_files;
};

}  // namespace

void make_keystore(const std::string& keystore, const std::vector<rt::Grant>& grants,
                   bool verbose) {
  const fs::path root = keystore;
  const fs::path ca_key = root / "private" / "ca.key.pem";
  const fs::path ca_cert = root / "public" / "ca.cert.pem";
  const fs::path enclaves = root / "enclaves";
  {
    fs::create_directories(ca_key.parent_path());
    fs::create_directories(ca_cert.parent_path());
    fs::create_directories(enclaves);
    fs::permissions(ca_key.parent_path(), fs::perms::owner_all, fs::perm_options::replace);
    // Kept across runs, so that a run that adds enclaves leaves the others' certificates valid.
    if (!fs::exists(ca_key) || !fs::exists(ca_cert)) {
      openssl({"genpkey", "-algorithm", "EC", "-pkeyopt", "ec_paramgen_curve:P-256", "-out",
               ca_key.string()});
      openssl({"req", "-x509", "-new", "-key", ca_key.string(), "-sha256", "-days",
               std::to_string(kValidDays), "-subj", "/CN=gpmppi keystore CA", "-out",
               ca_cert.string()});
      if (verbose) std::cout << "made the CA: " << ca_cert.string() << "\n";
    }
    const auto sign = [&](const fs::path& xml, const fs::path& p7s) {
      openssl({"smime", "-sign", "-text", "-in", xml.string(), "-out", p7s.string(), "-signer",
               ca_cert.string(), "-inkey", ca_key.string()});
    };
    write_file(enclaves / "governance.xml", rt::governance_xml());
    sign(enclaves / "governance.xml", enclaves / "governance.p7s");
    const auto now = std::chrono::system_clock::now();
    const std::string not_before = utc(now - std::chrono::hours(24));
    const std::string not_after = utc(now + std::chrono::hours(24 * kValidDays));
    for (const rt::Grant& g : grants) {
      const fs::path dir = rt::enclave_dir({keystore, g.enclave});
      fs::create_directories(dir);
      openssl({"genpkey", "-algorithm", "EC", "-pkeyopt", "ec_paramgen_curve:P-256", "-out",
               (dir / "key.pem").string()});
      fs::permissions(dir / "key.pem", fs::perms::owner_read | fs::perms::owner_write,
                      fs::perm_options::replace);
      openssl({"req", "-new", "-key", (dir / "key.pem").string(), "-subj",
               "/CN=" + subject_escaped(g.enclave), "-out", (dir / "cert.csr").string()});
      openssl({"x509", "-req", "-in", (dir / "cert.csr").string(), "-CA", ca_cert.string(),
               "-CAkey", ca_key.string(), "-CAcreateserial", "-CAserial",
               (root / "private" / "ca.srl").string(), "-days", std::to_string(kValidDays),
               "-sha256", "-out", (dir / "cert.pem").string()});
      fs::remove(dir / "cert.csr");
      write_file(dir / "permissions.xml", rt::permissions_xml(g, 0, 232, not_before, not_after));
      sign(dir / "permissions.xml", dir / "permissions.p7s");
      link(ca_cert, dir / "identity_ca.cert.pem");
      link(ca_cert, dir / "permissions_ca.cert.pem");
      link(enclaves / "governance.p7s", dir / "governance.p7s");
      if (verbose) {
        std::cout << g.enclave << ": publishes " << g.publish.size() << ", subscribes "
                  << g.subscribe.size() << " topics\n";
      }
    }
  }
}

namespace {

int security_init(const InitOptions& o) {
  std::vector<rt::LaunchFile> files;
  try {
    for (const auto& f : o.launch_files) {
      files.push_back(rt::load_launch_file(f, rt::component_registry()));
    }
  } catch (const rt::LaunchError& e) {
    for (const auto& line : e.lines()) std::cerr << line << "\n";
    return 2;
  }
  make_keystore(o.dir, rt::grants_of(files, rt::component_registry()), true);
  std::cout << "keystore " << o.dir
            << " ready; a launch file turns it on with security: {keystore: " << o.dir << "}\n";
  return 0;
}

const bool kInit = register_command("security", "init", [](CLI::App& parent) {
  auto o = std::make_shared<InitOptions>();
  auto* cmd = parent.add_subcommand(
      "init", "make a test keystore: a CA, an identity and permissions per enclave");
  cmd->add_option("dir", o->dir, "the keystore folder (made; its CA is kept if it has one)")
      ->required();
  cmd->add_option("--launch,-l", o->launch_files,
                  "launch files whose process entries get enclaves (/gpmppi/<process>)")
      ->required()
      ->check(CLI::ExistingFile);
  return Command{cmd, [o] { return security_init(*o); }};
});

}  // namespace

}  // namespace gpmppi::tools
