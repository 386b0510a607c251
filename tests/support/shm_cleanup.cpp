// Linked into every test binary that opens DDS participants: at exit, removes the Fast DDS
// shared-memory files its own participants left behind (Fast DDS keeps its port files).
#include <gtest/gtest.h>

#include "runtime/shm_cleaner.hpp"

namespace {

class ShmCleanup : public ::testing::Environment {
 public:
  void TearDown() override {
    gpmppi::runtime::clean_stale_shm("/dev/shm", std::chrono::seconds(0));
  }
};

const auto* const kRegistered = ::testing::AddGlobalTestEnvironment(new ShmCleanup);

}  // namespace
