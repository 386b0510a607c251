#pragma once
// Runs a set of components in this process on one Runtime.

#include <memory>
#include <string>
#include <vector>

#include "runtime/component/component.hpp"
#include "runtime/component/registry.hpp"
#include "runtime/launch/launch_file.hpp"

namespace gpmppi::runtime {

class Container {
 public:
  /// Builds every component of entries (params already validated by load_launch_file).
  Container(Runtime& runtime, Mode mode, std::string process, std::string base_dir,
            const std::vector<ComponentEntry>& entries, const Registry& registry);
  ~Container();
  Container(const Container&) = delete;
  Container& operator=(const Container&) = delete;

  /// Starts the components in order; if one throws, stops those already started and rethrows.
  void start();
  /// Stops the components in reverse order.
  void stop();
  /// Asks every started component to save (Component::save).
  void save();

 private:
  std::vector<std::unique_ptr<Context>> contexts_;  // one per component: its own remap
  std::vector<ComponentPtr> components_;
  std::size_t started_ = 0;
};

}  // namespace gpmppi::runtime
