#pragma once
// Removes Fast DDS shared-memory files that no live process holds, of those this stack's own
// processes held (ShmLedger): a process in another container or PID namespace may hold a file this
// machine's /proc does not show, so a file nobody here holds is not yet stale. `fastdds shm clean`
// alone leaves the data-sharing segments (fast_datasharing_*) behind.

#include <chrono>
#include <cstdint>
#include <functional>
#include <set>
#include <string>
#include <vector>

namespace gpmppi::runtime {

/// True for the names Fast DDS gives its files in /dev/shm.
bool is_fastdds_shm_name(const std::string& name);

/// The names of the Fast DDS files in dir now.
std::set<std::string> fastdds_shm_names(const std::string& dir = "/dev/shm");

/// The file a Fast DDS lock file (X_el) or named mutex (sem.X_mutex) belongs to: X; any other
/// name is its own. A port's mutex is mapped only while it is taken, so it is in use while X is.
std::string shm_family(std::string name);

/// Every file under dir (full paths) that some process maps or holds open, read from /proc.
std::vector<std::string> held_files(const std::string& dir = "/dev/shm");

/// The files under dir that process pid maps or holds open (full paths); none once it is gone.
std::vector<std::string> files_held_by(int pid, const std::string& dir = "/dev/shm");

/// Removes the Fast DDS files in dir that no process holds (nor the file a lock file or mutex
/// belongs to) and that are older than min_age (a file being created has not been mapped yet), of
/// those keep() accepts (all when it is empty). Returns the names removed; adds their size to
/// *bytes.
std::vector<std::string> clean_stale_shm(
    const std::string& dir = "/dev/shm", std::chrono::seconds min_age = std::chrono::seconds(1),
    std::uintmax_t* bytes = nullptr, const std::function<bool(const std::string& name)>& keep = {});

/// The Fast DDS files a launch's processes have held, written down in a file of the launcher's
/// (dir/gpmppi_shm_<pid>_<start time>) so that a later launch can clean up after one that was
/// killed; only these files are ever removed.
class ShmLedger {
 public:
  /// The ledger of this process, for the files under shm_dir; its own file goes in ledger_dir.
  explicit ShmLedger(std::string ledger_dir = "/dev/shm", std::string shm_dir = "/dev/shm");
  ~ShmLedger();
  /// Writes down the Fast DDS files these processes hold now.
  void record(const std::vector<int>& pids);
  /// Removes the files written down that no process holds any more (and forgets them); returns
  /// their names and adds their size to *bytes.
  std::vector<std::string> clean(std::uintmax_t* bytes = nullptr);
  /// The same for the ledgers of launchers that are gone (killed), and removes those ledgers.
  static std::vector<std::string> clean_orphans(const std::string& ledger_dir = "/dev/shm",
                                                const std::string& shm_dir = "/dev/shm",
                                                std::uintmax_t* bytes = nullptr);

 private:
  void save() const;
  std::string ledger_dir_, shm_dir_, path_;
  std::set<std::string> names_;
};

}  // namespace gpmppi::runtime
