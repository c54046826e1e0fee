#include "bench/callgrind.hpp"

#include <fcntl.h>
#include <sys/wait.h>
#include <unistd.h>

#include <fstream>

namespace artseg::bench {

CallgrindCount run_callgrind(const std::string& region, const std::vector<std::string>& self_args,
                             const std::string& out_file) {
  CallgrindCount count;
  count.region = region;
  count.out_file = out_file;
  std::vector<std::string> args{"valgrind", "--tool=callgrind", "--collect-atstart=no",
                                "--callgrind-out-file=" + out_file};
  args.insert(args.end(), self_args.begin(), self_args.end());
  args.push_back("--callgrind-child");
  args.push_back(region);
  std::vector<char*> argv;
  for (std::string& a : args) argv.push_back(a.data());
  argv.push_back(nullptr);
  const pid_t pid = fork();
  if (pid < 0) {
    count.error = "fork failed";
    return count;
  }
  if (pid == 0) {
    const int null_fd = open("/dev/null", O_WRONLY);
    if (null_fd >= 0) {
      dup2(null_fd, STDOUT_FILENO);
      dup2(null_fd, STDERR_FILENO);
    }
    execvp(argv[0], argv.data());
    _exit(127);
  }
  int status = 0;
  waitpid(pid, &status, 0);
  if (!WIFEXITED(status) || WEXITSTATUS(status) != 0) {
    count.error = "valgrind exited with " + std::to_string(WIFEXITED(status) ? WEXITSTATUS(status) : -1);
    return count;
  }
  // The profile's "summary:" (or "totals:") line holds the event totals, Ir first.
  std::ifstream in(out_file);
  std::string text;
  while (std::getline(in, text)) {
    for (const char* key : {"summary: ", "totals: "}) {
      if (text.rfind(key, 0) == 0) {
        count.instructions = std::stoull(text.substr(std::string(key).size()));
        return count;
      }
    }
  }
  count.error = out_file + ": no summary line";
  return count;
}

}  // namespace artseg::bench
