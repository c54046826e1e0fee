// `artseg estimate RECORDING --out DIR --quiet --no-timing` as a child process:
// its wall time, CPU time (user + system, from wait4), exit code and peak
// resident set (VmHWM sampled while it runs).
#pragma once

#include <string>

namespace artseg::bench {

struct ChildRun {
  bool started = false;
  int exit_code = -1;
  double wall_ms = 0.0;
  double cpu_ms = 0.0;
  double peak_rss_mb = 0.0;
};

ChildRun run_cli_estimate(const std::string& artseg_exe, const std::string& recording_dir,
                          const std::string& out_dir);

}  // namespace artseg::bench
