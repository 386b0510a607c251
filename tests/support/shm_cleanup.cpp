// Linked into every test binary that opens DDS participants: at exit, removes the Fast DDS
// shared-memory files its own participants left behind (Fast DDS keeps its port files): those that
// appeared while it ran and that no process holds, never one that was there before it started.
#include <gtest/gtest.h>

#include <set>
#include <string>

#include "runtime/launch/shm_cleaner.hpp"

namespace {

class ShmCleanup : public ::testing::Environment {
 public:
  void SetUp() override { before_ = gpmppi::runtime::fastdds_shm_names(); }
  void TearDown() override {
    gpmppi::runtime::clean_stale_shm("/dev/shm", std::chrono::seconds(0), nullptr,
                                     [&](const std::string& n) { return before_.count(n) == 0; });
  }

 private:
  std::set<std::string> before_;
};

const auto* const kRegistered = ::testing::AddGlobalTestEnvironment(new ShmCleanup);

}  // namespace
