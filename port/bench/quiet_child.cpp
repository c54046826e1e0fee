#include "bench/quiet_child.hpp"

#include <fcntl.h>
#include <sys/wait.h>
#include <unistd.h>

#include <exception>
#include <fstream>
#include <algorithm>

namespace artseg::bench {

int run_quiet_child(std::vector<std::string> args, const std::string& stderr_file) {
  if (args.empty()) return -1;
  std::vector<char*> argv;
  for (std::string& a : args) argv.push_back(a.data());
  argv.push_back(nullptr);
  const pid_t pid = fork();
  if (pid < 0) return -1;
  if (pid == 0) {
    const int null_fd = open("/dev/null", O_WRONLY);
    if (null_fd >= 0) dup2(null_fd, STDOUT_FILENO);
    const int err_fd = stderr_file.empty() ? null_fd : open(stderr_file.c_str(), O_WRONLY | O_CREAT | O_TRUNC, 0644);
    if (err_fd >= 0) dup2(err_fd, STDERR_FILENO);
    execvp(argv[0], argv.data());
    _exit(127);
  }
  int status = 0;
  if (waitpid(pid, &status, 0) != pid) return -1;
  return WIFEXITED(status) ? WEXITSTATUS(status) : -1;
}

std::string tail_of_file(const std::string& file, size_t max_bytes) {
  std::ifstream in(file, std::ios::binary | std::ios::ate);
  const std::streamoff size = in ? static_cast<std::streamoff>(in.tellg()) : 0;
  if (size <= 0) return "";
  const auto keep = static_cast<std::streamoff>(std::min<size_t>(static_cast<size_t>(size), max_bytes));
  std::string tail(static_cast<size_t>(keep), '\0');
  in.seekg(size - keep);
  in.read(tail.data(), keep);
  tail.resize(static_cast<size_t>(in.gcount()));
  while (!tail.empty() && (tail.back() == '\n' || tail.back() == '\r')) tail.pop_back();
  return tail;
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
