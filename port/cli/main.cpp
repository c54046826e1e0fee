// `artseg COMMAND ...`: the command-line tool. Commands live in their own files.
#include <exception>
#include <iostream>
#include <map>

#include <CLI/CLI.hpp>

#include "artseg/artseg.h"
#include "cli/command_registry.hpp"

int main(int argc, char** argv) {
  using namespace artseg::cli;
  CLI::App app{"artseg: joint type, axis, states and part masks from a person using furniture"};
  app.require_subcommand(1);
  app.set_version_flag("--version", std::string("artseg ") + artseg_version());

  std::map<CLI::App*, CommandRun> runs;
  for (const Command& command : registered_commands()) {
    CLI::App* sub = app.add_subcommand(command.name, command.summary);
    runs[sub] = command.setup(*sub);
  }
  try {
    app.parse(argc, argv);
  } catch (const CLI::ParseError& e) {
    const int code = app.exit(e);
    return code == 0 ? kExitOk : kExitUsage;
  }
  for (auto& [sub, run] : runs) {
    if (sub->parsed()) {
      try {
        return run();
      } catch (const std::exception& e) {
        std::cerr << "artseg " << sub->get_name() << ": error: " << e.what() << "\n";
        return kExitFailure;
      }
    }
  }
  return kExitUsage;
}
