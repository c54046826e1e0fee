#include "bench/callgrind.hpp"

#include "bench/quiet_child.hpp"

namespace artseg::bench {

namespace {

// valgrind --tool=callgrind on command, collecting from the start or only
// where the program toggles it (CALLGRIND_TOGGLE_COLLECT in core_run.cpp).
CallgrindCount count_instructions(const std::string& region, const std::vector<std::string>& command,
                                  bool collect_at_start, const std::string& out_file) {
  CallgrindCount count;
  count.region = region;
  count.out_file = out_file;
  std::vector<std::string> args{"valgrind", "--tool=callgrind",
                                collect_at_start ? "--collect-atstart=yes" : "--collect-atstart=no",
                                "--callgrind-out-file=" + out_file};
  args.insert(args.end(), command.begin(), command.end());
  const int exit_code = run_quiet_child(args);
  if (exit_code != 0) {
    count.error = "valgrind exited with " + std::to_string(exit_code);
    return count;
  }
  // The profile's "summary:" (or "totals:") line holds the event totals, Ir first.
  unsigned long long instructions = 0;
  if (!read_count_line(out_file, {"summary: ", "totals: "}, instructions)) {
    count.error = out_file + ": no summary line";
    return count;
  }
  count.instructions = instructions;
  return count;
}

}  // namespace

CallgrindCount run_callgrind(const std::string& region, const std::vector<std::string>& self_args,
                             const std::string& out_file) {
  std::vector<std::string> command = self_args;
  command.push_back("--callgrind-child");
  command.push_back(region);
  return count_instructions(region, command, false, out_file);
}

CallgrindCount run_callgrind_whole(const std::vector<std::string>& command, const std::string& out_file) {
  return count_instructions("whole run", command, true, out_file);
}

}  // namespace artseg::bench
