// gpmppi: the one command-line program of the stack (README.md, The command line). Each command
// registers itself in the file that implements it (command.hpp).

#include "command.hpp"
#include "signals.hpp"

int main(int argc, char** argv) {
  gpmppi::tools::block_shutdown_signals();
  return gpmppi::tools::run_command_line(argc, argv);
}
