#include "bench/child_run.hpp"

#include <fcntl.h>
#include <sys/resource.h>
#include <sys/wait.h>
#include <unistd.h>

#include <algorithm>
#include <fstream>
#include <string>
#include <vector>

#include "app/posix_clock.hpp"

namespace artseg::bench {
namespace {

// The target of a /proc/<pid>/exe link, or "" when it cannot be read.
std::string exe_of(const std::string& link) {
  std::vector<char> target(4096);
  const ssize_t n = readlink(link.c_str(), target.data(), target.size());
  return n > 0 ? std::string(target.data(), static_cast<size_t>(n)) : std::string();
}

}  // namespace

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
  // ru_maxrss would include the benchmark's own pages, which the forked child
  // holds until exec: the child's peak is sampled from /proc/<pid>/status
  // VmHWM (monotonic) every few milliseconds until it exits, and only once
  // its executable is no longer the benchmark's (checked before the status is
  // read: a sample taken between fork and exec would count the benchmark's
  // pages too).
  const std::string status_path = "/proc/" + std::to_string(pid) + "/status";
  const std::string exe_link = "/proc/" + std::to_string(pid) + "/exe";
  const std::string bench_exe = exe_of("/proc/self/exe");
  int wstatus = 0;
  struct rusage usage {};
  double peak_kib = 0.0;
  for (;;) {
    const pid_t done = wait4(pid, &wstatus, WNOHANG, &usage);
    if (done == pid) break;
    if (done < 0) return run;
    const std::string exe = exe_of(exe_link);
    if (exe.empty() || exe == bench_exe) {
      usleep(2000);
      continue;
    }
    std::ifstream status(status_path);
    std::string line;
    while (std::getline(status, line)) {
      if (line.rfind("VmHWM:", 0) == 0) peak_kib = std::max(peak_kib, std::stod(line.substr(6)));
    }
    usleep(2000);
  }
  run.wall_ms = 1e3 * (app::monotonic_seconds(nullptr) - start_s);
  run.started = true;
  run.exit_code = WIFEXITED(wstatus) ? WEXITSTATUS(wstatus) : -1;
  const auto ms = [](const timeval& t) { return 1e3 * static_cast<double>(t.tv_sec) + 1e-3 * static_cast<double>(t.tv_usec); };
  run.cpu_ms = ms(usage.ru_utime) + ms(usage.ru_stime);
  run.peak_rss_mb = peak_kib / 1024.0;
  return run;
}

}  // namespace artseg::bench
