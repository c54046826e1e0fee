// Instruction counts of one push series or one estimate under valgrind's
// callgrind (stable on a noisy machine: for before/after comparisons). The
// benchmark re-runs itself under valgrind with collection on in that region only.
#pragma once

#include <cstdint>
#include <string>
#include <vector>

namespace artseg::bench {

struct CallgrindCount {
  std::string region;  // "push" | "estimate" | "whole run"
  uint64_t instructions = 0;  // Ir; 0 when valgrind failed
  std::string out_file;
  std::string error;
};

// self_args: this program's argv[0] and the options selecting the workload.
CallgrindCount run_callgrind(const std::string& region, const std::vector<std::string>& self_args,
                             const std::string& out_file);

// All of command's run (e.g. the artseg CLI on a recording): region "whole run".
CallgrindCount run_callgrind_whole(const std::vector<std::string>& command, const std::string& out_file);

}  // namespace artseg::bench
