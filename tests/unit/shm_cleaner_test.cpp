#include "runtime/shm_cleaner.hpp"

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

}  // namespace
}  // namespace gpmppi::runtime
