#include "bench/child_run.hpp"

#include <fcntl.h>
#include <sys/resource.h>
#include <sys/wait.h>
#include <unistd.h>

#include <vector>

#include "app/posix_clock.hpp"

namespace artseg::bench {

ChildRun run_cli_estimate(const std::string& artseg_exe, const std::string& recording_dir,
                          const std::string& out_dir) {
  ChildRun run;
  std::vector<std::string> args{artseg_exe, "estimate", recording_dir, "--out", out_dir, "--quiet"};
  std::vector<char*> argv;
  for (std::string& a : args) argv.push_back(a.data());
  argv.push_back(nullptr);
  const double start_s = app::monotonic_seconds(nullptr);
  const pid_t pid = fork();
  if (pid < 0) return run;
  if (pid == 0) {
    // The CLI's summary lines would mix with the benchmark's table.
    const int null_fd = open("/dev/null", O_WRONLY);
    if (null_fd >= 0) dup2(null_fd, STDOUT_FILENO);
    execv(argv[0], argv.data());
    _exit(127);
  }
  int wstatus = 0;
  struct rusage usage {};
  if (wait4(pid, &wstatus, 0, &usage) != pid) return run;
  run.wall_ms = 1e3 * (app::monotonic_seconds(nullptr) - start_s);
  run.started = true;
  run.exit_code = WIFEXITED(wstatus) ? WEXITSTATUS(wstatus) : -1;
  const auto ms = [](const timeval& t) { return 1e3 * static_cast<double>(t.tv_sec) + 1e-3 * static_cast<double>(t.tv_usec); };
  run.cpu_ms = ms(usage.ru_utime) + ms(usage.ru_stime);
  run.peak_rss_mb = static_cast<double>(usage.ru_maxrss) / 1024.0;  // KiB on Linux
  return run;
}

}  // namespace artseg::bench
