#include "command.hpp"

#include <algorithm>
#include <cstdlib>
#include <iostream>
#include <stdexcept>
#include <utility>
#include <vector>

#include "sim/world.hpp"

namespace gpmppi::tools {

namespace {

struct Registration {
  std::string group, name;
  std::function<Command(CLI::App&)> add;
};

std::vector<Registration>& registrations() {
  static std::vector<Registration> all;  // built before main, by the commands' own files
  return all;
}

// The groups of sub-commands; each needs one of its own.
const std::vector<std::pair<std::string, std::string>> kGroups = {
    {"topic", "inspect the topics of a running system"},       {"bench", "performance benchmarks"},
    {"world", "inspect, convert or generate world files"},     {"mcap", "look into MCAP files"},
    {"security", "DDS-Security keystores (docs/security.md)"},
};

}  // namespace

bool register_command(const std::string& group, const std::string& name,
                      std::function<Command(CLI::App& parent)> add) {
  registrations().push_back({group, name, std::move(add)});
  return true;
}

std::string launch_dir() {
#ifdef GPMPPI_SOURCE_DIR
  return std::string(GPMPPI_SOURCE_DIR) + "/launch_cfg/";
#else
  return "launch_cfg/";
#endif
}

void add_domain_options(CLI::App* app, int& domain, std::string& transport) {
  // GPMPPI_DOMAIN_ID (read by CLI11) wins over ROS 2's ROS_DOMAIN_ID, the default here.
  if (const char* ros = std::getenv("ROS_DOMAIN_ID"); ros != nullptr && *ros != '\0') {
    char* rest = nullptr;
    const long v = std::strtol(ros, &rest, 10);
    if (*rest == '\0' && v >= 0 && v <= 232) domain = static_cast<int>(v);
  }
  app->add_option("--domain,-d", domain,
                  "DDS domain id (0..232; default GPMPPI_DOMAIN_ID, then ROS_DOMAIN_ID)")
      ->envname("GPMPPI_DOMAIN_ID")
      ->check(CLI::Range(0, 232));
  add_transport_option(app, transport);
}

void add_transport_option(CLI::App* app, std::string& transport) {
  app->add_option(
         "--transport", transport,
         "ros2 (the default: discovery as a ROS 2 node, from ROS_AUTOMATIC_DISCOVERY_RANGE, "
         "ROS_STATIC_PEERS and ROS_LOCALHOST_ONLY), loopback, loopback-udp or udp")
      ->check(CLI::IsMember({"ros2", "loopback", "loopback-udp", "udp"}));
}

int run_command_line(int argc, char** argv) {
  CLI::App app{"gpmppi: GP-MPPI navigation on Fast DDS components"};
  app.require_subcommand(1);
  app.set_help_all_flag("--help-all", "help for every sub-command");
  auto sorted = registrations();
  for (const auto& r : sorted) {
    const bool known =
        r.group.empty() || std::any_of(kGroups.begin(), kGroups.end(),
                                       [&](const auto& g) { return g.first == r.group; });
    if (!known) throw std::logic_error("command " + r.name + ": no group " + r.group);
  }
  std::stable_sort(sorted.begin(), sorted.end(), [](const auto& a, const auto& b) {
    return a.group != b.group ? a.group < b.group : a.name < b.name;
  });
  std::vector<Command> commands;
  // Top-level commands first, then each group with its own.
  for (const auto& r : sorted) {
    if (r.group.empty()) commands.push_back(r.add(app));
  }
  for (const auto& [group, description] : kGroups) {
    CLI::App* parent = app.add_subcommand(group, description);
    parent->require_subcommand(1);
    for (const auto& r : sorted) {
      if (r.group == group) commands.push_back(r.add(*parent));
    }
  }
  CLI11_PARSE(app, argc, argv);
  for (const Command& c : commands) {
    if (!*c.app) continue;
    // What a command did not handle itself: a world that does not load is bad input (2), any
    // other failure is said with the command's name (1).
    try {
      return c.run();
    } catch (const sim::WorldError& e) {
      std::cerr << e.what() << "\n";
      return 2;
    } catch (const std::exception& e) {
      std::string name = c.app->get_name();
      for (const CLI::App* p = c.app->get_parent(); p && p->get_parent(); p = p->get_parent()) {
        name = p->get_name() + " " + name;
      }
      std::cerr << "gpmppi " << name << ": " << e.what() << "\n";
      return 1;
    }
  }
  return 0;
}

}  // namespace gpmppi::tools
