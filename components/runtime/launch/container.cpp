#include "runtime/launch/container.hpp"

#include <stdexcept>

namespace gpmppi::runtime {

Container::Container(Runtime& runtime, Mode mode, std::string process, std::string base_dir,
                     const std::vector<ComponentEntry>& entries, const Registry& registry) {
  for (const ComponentEntry& entry : entries) {
    const ComponentFactory* factory = registry.find(entry.type);
    if (factory == nullptr) throw std::invalid_argument("unknown component type " + entry.type);
    contexts_.push_back(
        std::make_unique<Context>(Context{runtime, mode, process, base_dir, entry.remap}));
    auto component = factory->create(*contexts_.back(), entry.params);
    if (component == nullptr) throw std::invalid_argument("invalid params for " + entry.type);
    components_.push_back(std::move(component));
  }
}

Container::~Container() { stop(); }

void Container::start() {
  try {
    for (; started_ < components_.size(); ++started_) components_[started_]->start();
  } catch (...) {
    stop();
    throw;
  }
}

void Container::stop() {
  while (started_ > 0) components_[--started_]->stop();
}

void Container::save() {
  for (std::size_t i = 0; i < started_; ++i) components_[i]->save();
}

}  // namespace gpmppi::runtime
