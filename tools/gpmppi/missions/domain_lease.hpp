#pragma once
// A DDS domain id held by this process while a trial uses it: an exclusive lock on a file per id,
// so that benches and shards started side by side on one machine (a Slurm node running several
// array tasks, say) never put two trials on one domain. The kernel lets the lock go when the
// process ends, however it ends.

#include <optional>

namespace gpmppi::tools {

class DomainLease {
 public:
  /// Trials' domains: above the tests' (below 200) and within Fast DDS's default port range.
  static constexpr int kFirst = 200, kLast = 232;

  /// The lowest free id of kFirst..kLast, or nothing when every one is held.
  static std::optional<DomainLease> take();

  DomainLease(DomainLease&& other) noexcept;
  DomainLease& operator=(DomainLease&& other) noexcept;
  DomainLease(const DomainLease&) = delete;
  DomainLease& operator=(const DomainLease&) = delete;
  ~DomainLease();

  int id() const { return id_; }

 private:
  DomainLease(int id, int fd) : id_(id), fd_(fd) {}
  int id_ = -1, fd_ = -1;
};

}  // namespace gpmppi::tools
