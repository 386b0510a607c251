#pragma once
// The last step of a forked child: what the launcher's process entries and the security
// command's openssl both do.

#include <unistd.h>

#include <cstdio>
#include <string>
#include <vector>

namespace gpmppi::tools {

/// Replaces this (forked) process with program, a path or a name looked up in PATH; args[0] is
/// the program's own name. If that fails, says so and exits 127, as a shell does.
[[noreturn]] inline void exec_child(const std::string& program, std::vector<std::string> args) {
  std::vector<char*> argv;
  for (auto& a : args) argv.push_back(a.data());
  argv.push_back(nullptr);
  execvp(program.c_str(), argv.data());
  std::perror(program.c_str());
  _exit(127);
}

}  // namespace gpmppi::tools
