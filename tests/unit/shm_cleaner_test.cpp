#include "runtime/launch/shm_cleaner.hpp"

#include <fcntl.h>
#include <gtest/gtest.h>
#include <unistd.h>

#include <filesystem>
#include <fstream>

namespace gpmppi::runtime {
namespace {

namespace fs = std::filesystem;

TEST(ShmCleaner, RecognisesFastDdsNames) {
  EXPECT_TRUE(is_fastdds_shm_name("fast_datasharing_01.0f.78_0.0.1.3"));
  EXPECT_TRUE(is_fastdds_shm_name("fastrtps_port7411"));
  EXPECT_TRUE(is_fastdds_shm_name("sem.fastrtps_port7411_mutex"));
  EXPECT_FALSE(is_fastdds_shm_name("postgres.123"));
  EXPECT_FALSE(is_fastdds_shm_name("my_fast_datasharing"));
}

TEST(ShmCleaner, RemovesOnlyUnheldFastDdsFiles) {
  const fs::path dir = fs::temp_directory_path() / ("gpmppi_shm_test_" + std::to_string(getpid()));
  fs::create_directories(dir);
  for (const char* name : {"fast_datasharing_dead", "fastrtps_port1", "fastrtps_port2", "other"}) {
    std::ofstream(dir / name) << "x";
  }
  const int held = open((dir / "fastrtps_port2").c_str(), O_RDONLY);
  ASSERT_GE(held, 0);
  std::uintmax_t bytes = 0;
  const auto removed = clean_stale_shm(dir.string(), std::chrono::seconds(0), &bytes);
  close(held);
  EXPECT_EQ(removed, (std::vector<std::string>{"fast_datasharing_dead", "fastrtps_port1"}));
  EXPECT_EQ(bytes, 2u);  // one byte each, the held one not counted
  EXPECT_TRUE(fs::exists(dir / "fastrtps_port2"));
  EXPECT_TRUE(fs::exists(dir / "other"));
  fs::remove_all(dir);
}

TEST(ShmCleaner, SparesFilesYoungerThanMinAge) {
  const fs::path dir = fs::temp_directory_path() / ("gpmppi_shm_age_" + std::to_string(getpid()));
  fs::create_directories(dir);
  std::ofstream(dir / "fastrtps_new") << "x";
  EXPECT_TRUE(clean_stale_shm(dir.string(), std::chrono::seconds(60)).empty());
  EXPECT_TRUE(fs::exists(dir / "fastrtps_new"));
  fs::remove_all(dir);
}

std::string pid_namespace() {
  const std::string link = fs::read_symlink("/proc/self/ns/pid").string();
  return link.substr(link.find('[') + 1, link.find(']') - link.find('[') - 1);
}

TEST(ShmLedger, RemovesOnlyWhatItsProcessesHeldOnceNoneHoldsIt) {
  const fs::path dir = fs::temp_directory_path() / ("gpmppi_ledger_" + std::to_string(getpid()));
  fs::create_directories(dir / "shm");
  for (const char* name :
       {"fastrtps_ours", "fastrtps_held", "fast_datasharing_ours", "fastrtps_theirs",
        "sem.fastrtps_ours_mutex", "sem.fastrtps_held_mutex"}) {
    std::ofstream(dir / "shm" / name) << "x";
  }
  const int ours = open((dir / "shm" / "fastrtps_ours").c_str(), O_RDONLY);
  const int held = open((dir / "shm" / "fastrtps_held").c_str(), O_RDONLY);
  const int data = open((dir / "shm" / "fast_datasharing_ours").c_str(), O_RDONLY);
  ASSERT_TRUE(ours >= 0 && held >= 0 && data >= 0);
  std::uintmax_t bytes = 0;
  {
    ShmLedger ledger(dir.string(), (dir / "shm").string());
    ledger.record({getpid()});
    close(ours);
    close(data);
    // fastrtps_theirs is held by nobody this /proc shows, but it was never ours: it stays. A
    // port's mutex (never held here: it is mapped only while taken) goes with its port, and not
    // while the port is held.
    EXPECT_EQ(ledger.clean(&bytes),
              (std::vector<std::string>{"fast_datasharing_ours", "fastrtps_ours",
                                        "sem.fastrtps_ours_mutex"}));
    EXPECT_EQ(bytes, 3u);
    EXPECT_TRUE(fs::exists(dir / "shm" / "sem.fastrtps_held_mutex"));
    EXPECT_TRUE(fs::exists(dir / "shm" / "fastrtps_held"));
    EXPECT_TRUE(fs::exists(dir / "shm" / "fastrtps_theirs"));
  }
  close(held);
  fs::remove_all(dir);
}

TEST(ShmLedger, AKilledLaunchersFilesAreRemovedByTheNextNotAnotherNamespacesOrALiveOnes) {
  const fs::path dir = fs::temp_directory_path() / ("gpmppi_orphans_" + std::to_string(getpid()));
  fs::create_directories(dir / "shm");
  for (const char* name : {"fastrtps_dead", "fastrtps_foreign", "fastrtps_live"}) {
    std::ofstream(dir / "shm" / name) << "x";
  }
  const std::string ns = pid_namespace();
  // A launcher of this namespace that is gone (no such start time), one of another namespace, and
  // this process's own.
  std::ofstream(dir / ("gpmppi_shm_" + ns + "_" + std::to_string(getpid()) + "_1"))
      << "fastrtps_dead\n";
  std::ofstream(dir / "gpmppi_shm_1_1_1") << "fastrtps_foreign\n";
  {
    const int live = open((dir / "shm" / "fastrtps_live").c_str(), O_RDONLY);
    ShmLedger mine(dir.string(), (dir / "shm").string());
    mine.record({getpid()});
    close(live);
    EXPECT_EQ(ShmLedger::clean_orphans(dir.string(), (dir / "shm").string()),
              (std::vector<std::string>{"fastrtps_dead"}));
    EXPECT_TRUE(fs::exists(dir / "shm" / "fastrtps_foreign"));
    EXPECT_TRUE(fs::exists(dir / "shm" / "fastrtps_live"));  // its launcher (this one) runs
    EXPECT_FALSE(fs::exists(dir / ("gpmppi_shm_" + ns + "_" + std::to_string(getpid()) + "_1")));
    mine.clean();
  }
  EXPECT_FALSE(fs::exists(dir / "shm" / "fastrtps_live"));
  fs::remove_all(dir);
}

}  // namespace
}  // namespace gpmppi::runtime
