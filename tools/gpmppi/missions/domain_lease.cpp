#include "missions/domain_lease.hpp"

#include <fcntl.h>
#include <sys/file.h>
#include <unistd.h>

#include <filesystem>
#include <string>
#include <utility>

namespace gpmppi::tools {

namespace {
// One folder for every user's benches: the lock files are made readable and writable by all.
std::string lock_file(int id) {
  const std::filesystem::path dir = std::filesystem::temp_directory_path() / "gpmppi-domains";
  std::error_code ec;
  std::filesystem::create_directories(dir, ec);
  std::filesystem::permissions(dir, std::filesystem::perms::all, ec);
  return (dir / (std::to_string(id) + ".lock")).string();
}
}  // namespace

std::optional<DomainLease> DomainLease::take() {
  for (int id = kFirst; id <= kLast; ++id) {
    const int fd = open(lock_file(id).c_str(), O_RDWR | O_CREAT | O_CLOEXEC, 0666);
    if (fd < 0) continue;
    if (flock(fd, LOCK_EX | LOCK_NB) == 0) return DomainLease(id, fd);
    close(fd);
  }
  return std::nullopt;
}

DomainLease::DomainLease(DomainLease&& other) noexcept
    : id_(std::exchange(other.id_, -1)), fd_(std::exchange(other.fd_, -1)) {}

DomainLease& DomainLease::operator=(DomainLease&& other) noexcept {
  if (this != &other) {
    if (fd_ >= 0) close(fd_);
    id_ = std::exchange(other.id_, -1);
    fd_ = std::exchange(other.fd_, -1);
  }
  return *this;
}

DomainLease::~DomainLease() {
  if (fd_ >= 0) close(fd_);
}

}  // namespace gpmppi::tools
