// Every launch file the project ships loads with the stack's own registry: its component types,
// params, remaps and the files it names are all accepted.
#include <gtest/gtest.h>

#include <filesystem>

#include "runtime/component/registry.hpp"
#include "runtime/launch/launch_file.hpp"

namespace gpmppi::runtime {
namespace {

TEST(LaunchCfg, EveryShippedLaunchFileLoads) {
  int files = 0;
  for (const auto& e :
       std::filesystem::directory_iterator(std::string(GPMPPI_SOURCE_DIR) + "/launch_cfg")) {
    if (e.path().extension() != ".yaml") continue;
    ++files;
    try {
      load_launch_file(e.path().string(), component_registry());
    } catch (const LaunchError& error) {
      ADD_FAILURE() << error.what();
    }
  }
  EXPECT_GE(files, 17);  // the demo pair, sim and map, replay, 12 missions, the ROS 2 robot
}

}  // namespace
}  // namespace gpmppi::runtime
