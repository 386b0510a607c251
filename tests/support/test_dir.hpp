#pragma once
// A temporary folder of a test process's own, kept only when a test failed.

#include <gtest/gtest.h>
#include <unistd.h>

#include <filesystem>
#include <set>
#include <string>

namespace gpmppi::testing {

/// A folder of this test process's own under the temporary directory: <prefix>_<pid>. It goes
/// when the process ends with every test passed; a failed run keeps it to be looked at.
inline std::filesystem::path test_dir(const std::string& prefix) {
  static struct Made {
    std::set<std::filesystem::path> dirs;
    ~Made() {
      if (!::testing::UnitTest::GetInstance()->Passed()) return;
      std::error_code ignored;
      for (const auto& d : dirs) std::filesystem::remove_all(d, ignored);
    }
  } made;
  const auto dir =
      std::filesystem::temp_directory_path() / (prefix + "_" + std::to_string(getpid()));
  std::filesystem::create_directories(dir);
  made.dirs.insert(dir);
  return dir;
}

}  // namespace gpmppi::testing
