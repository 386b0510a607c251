#pragma once
// Maps component type names ("sim", "planner", …) to factories.

#include <yaml-cpp/yaml.h>

#include <functional>
#include <map>
#include <memory>
#include <string>
#include <vector>

#include "runtime/component/component.hpp"
#include "runtime/component/params.hpp"

namespace gpmppi::runtime {

struct ComponentFactory {
  std::string summary;  ///< one line for --help
  /// Parses and validates params, and checks the files they name (relative to base_dir); empty
  /// when they are good.
  std::function<std::vector<ParamError>(const YAML::Node& params, const std::string& base_dir)>
      check;
  /// Builds the component from params that passed check().
  std::function<ComponentPtr(Context&, const YAML::Node& params)> create;
  /// The default params, one "name: value" per line.
  std::function<std::string()> defaults;
  /// The topics a launch file may remap (C::topics(); none when C has no such function).
  TopicKeys topics;
  /// The topics it publishes and subscribes to with these params (which passed check()) under
  /// this remap, as DDS names: the readers and writers it makes, counted on a census runtime
  /// (the DDS-Security grants, docs/security.md). Throws ConfigError as building it does.
  std::function<Endpoints(const YAML::Node& params, const std::map<std::string, std::string>& remap,
                          const std::string& base_dir, Mode mode)>
      endpoints;
};

class Registry {
 public:
  /// Registers component type C (docs/design.md, Components): C::make(Context&, const
  /// C::Params&) builds one, not started; C::Params has visit() and validate(), and may have
  /// check_files(base_dir): what is wrong with the files it names (a world that does not load), so
  /// that a launch refuses them before anything starts. C may have a static topics(): the topic
  /// keys its launch entry may remap. Its topics are its readers and writers, declared nowhere
  /// else: ComponentFactory::endpoints builds it on a census runtime and counts them.
  template <class C>
  void add(const std::string& type, std::string summary) {
    using P = typename C::Params;
    ComponentFactory f;
    f.summary = std::move(summary);
    f.check = [type](const YAML::Node& node, const std::string& base_dir) {
      P params;
      std::vector<ParamError> errors = parse_params(node, type, params);
      if constexpr (requires { params.check_files(base_dir); }) {
        if (errors.empty()) {
          const int line = node ? node.Mark().line + 1 : 0;
          for (std::string& e : params.check_files(base_dir)) errors.push_back({line, e});
        }
      }
      return errors;
    };
    f.create = [type](Context& context, const YAML::Node& node) -> ComponentPtr {
      P params;
      if (!parse_params(node, type, params).empty()) return nullptr;
      return C::make(context, params);
    };
    if constexpr (requires { C::topics(); }) f.topics = C::topics();
    f.endpoints = [create = f.create](const YAML::Node& node,
                                      const std::map<std::string, std::string>& remap,
                                      const std::string& base_dir, Mode mode) {
      Runtime census{Runtime::Census{}};
      Context context{census, mode, "census", base_dir, remap};
      create(context, node);  // built, counted, deleted unstarted
      return census.endpoints();
    };
    f.defaults = [] {
      P params;
      ParamPrinter printer;
      params.visit(printer);
      return printer.str();
    };
    factories_[type] = std::move(f);
  }

  const ComponentFactory* find(const std::string& type) const;
  std::vector<std::string> types() const;

 private:
  std::map<std::string, ComponentFactory> factories_;
};

/// The registry with every component of the stack (components/registry_all.cpp).
const Registry& component_registry();

}  // namespace gpmppi::runtime
