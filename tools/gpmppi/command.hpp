#pragma once
// gpmppi's sub-commands. Each file that implements one registers it where it is defined:
//
//   const bool registered = register_command("bench", "table1", [](CLI::App& bench) {
//     auto o = std::make_shared<Table1Options>();
//     CLI::App* cmd = bench.add_subcommand("table1", "…");
//     cmd->add_option("--trials", o->trials, "…");
//     return Command{cmd, [o] { return bench_table1(*o, launch_dir()); }};
//   });

#include <CLI/CLI.hpp>
#include <functional>
#include <string>

namespace gpmppi::tools {

/// A sub-command added to the command line, and what runs it once it is the one parsed.
struct Command {
  CLI::App* app = nullptr;
  std::function<int()> run;
};

/// Registers a sub-command of group ("" for the top level, or bench, world, topic, mcap), listed
/// by name within it. Returns true, to initialise a namespace-scope constant.
bool register_command(const std::string& group, const std::string& name,
                      std::function<Command(CLI::App& parent)> add);

/// Parses argv against every registered command and runs the one given; the exit status.
int run_command_line(int argc, char** argv);

/// launch_cfg/ of the source tree, with a trailing slash: where the missions' files live.
std::string launch_dir();

/// The --domain and --transport options every command that joins a domain has.
void add_domain_options(CLI::App* app, int& domain, std::string& transport);
/// --transport, as every command that joins a stack's domain takes it.
void add_transport_option(CLI::App* app, std::string& transport);

}  // namespace gpmppi::tools
