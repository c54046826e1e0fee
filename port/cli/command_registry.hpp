// Commands of the `artseg` tool register themselves here, one source file each:
//
//   namespace { const bool registered = artseg::cli::register_command(
//       {"fit-track", "Fit a joint to a 3D trajectory file", &setup}); }
//
// setup() adds its options to the subcommand and returns the function that runs
// it (returning the process exit code). The source must be compiled into the
// artseg_cli executable itself (target_sources(artseg_cli ...)), not a library,
// or the linker drops the registration.
#pragma once

#include <functional>
#include <string>
#include <vector>

namespace CLI {
class App;
}

namespace artseg::cli {

// Exit codes shared by all commands.
inline constexpr int kExitOk = 0;
inline constexpr int kExitFailure = 1;     // the job ran and failed (bad input, no result)
inline constexpr int kExitUsage = 2;       // wrong command line

using CommandRun = std::function<int()>;

struct Command {
  std::string name;
  std::string summary;
  CommandRun (*setup)(CLI::App& subcommand);
};

bool register_command(Command command);
// The registered commands, sorted by name.
std::vector<Command> registered_commands();

}  // namespace artseg::cli
