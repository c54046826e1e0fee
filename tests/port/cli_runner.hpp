// Runs the built `artseg` executable (through the cross emulator when there is
// one) and captures its exit code, stdout and stderr.
#pragma once

#include <cstdlib>
#include <string>

#include <catch2/catch.hpp>
#include <nlohmann/json.hpp>
#include <sys/wait.h>

#include "io/atomic_file.hpp"
#include "port_test_support.hpp"

namespace artseg::test {

#ifdef ARTSEG_CLI_EMULATOR
inline const std::string kCliPrefix = std::string(ARTSEG_CLI_EMULATOR) + " ";
#else
inline const std::string kCliPrefix;
#endif

struct CliRun {
  int exit_code = -1;
  std::string out;
  std::string err;
  nlohmann::json json() const {
    INFO("stdout: " << out << "\nstderr: " << err);
    return nlohmann::json::parse(out);  // throws (fails the test) if stdout is not one JSON value
  }
};

inline std::string quoted(const std::string& text) { return "'" + text + "'"; }

// `artseg <arguments>`; arguments are passed to the shell as they are.
inline CliRun run_cli(const std::string& arguments) {
  ScratchDir scratch("cli");
  const std::string out_path = scratch / "out.txt";
  const std::string err_path = scratch / "err.txt";
  const std::string command = kCliPrefix + quoted(ARTSEG_CLI_PATH) + " " + arguments + " > " + quoted(out_path) +
                              " 2> " + quoted(err_path) + " < /dev/null";
  const int status = std::system(command.c_str());
  CliRun run;
  REQUIRE(status != -1);
  REQUIRE(WIFEXITED(status));
  run.exit_code = WEXITSTATUS(status);
  run.out = io::read_file_text(out_path);
  run.err = io::read_file_text(err_path);
  return run;
}

}  // namespace artseg::test
