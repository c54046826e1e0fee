#include "bench/quiet_child.hpp"

#include <fcntl.h>
#include <sys/wait.h>
#include <unistd.h>

#include <exception>
#include <fstream>

namespace artseg::bench {

int run_quiet_child(std::vector<std::string> args) {
  if (args.empty()) return -1;
  std::vector<char*> argv;
  for (std::string& a : args) argv.push_back(a.data());
  argv.push_back(nullptr);
  const pid_t pid = fork();
  if (pid < 0) return -1;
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
  if (waitpid(pid, &status, 0) != pid) return -1;
  return WIFEXITED(status) ? WEXITSTATUS(status) : -1;
}

bool read_count_line(const std::string& file, const std::vector<std::string>& keys, unsigned long long& count) {
  std::ifstream in(file);
  std::string text;
  while (std::getline(in, text)) {
    for (const std::string& key : keys) {
      if (text.rfind(key, 0) != 0) continue;
      try {
        count = std::stoull(text.substr(key.size()));
        return true;
      } catch (const std::exception&) {
        return false;
      }
    }
  }
  return false;
}

}  // namespace artseg::bench
