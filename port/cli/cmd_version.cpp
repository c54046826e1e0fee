// `artseg version`: the library version, for scripts.
#include <iostream>

#include <CLI/CLI.hpp>

#include "artseg/artseg.h"
#include "cli/command_registry.hpp"

namespace artseg::cli {
namespace {

CommandRun setup(CLI::App&) {
  return [] {
    std::cout << artseg_version() << "\n";
    return kExitOk;
  };
}

const bool registered = register_command({"version", "Print the library version", &setup});

}  // namespace
}  // namespace artseg::cli
