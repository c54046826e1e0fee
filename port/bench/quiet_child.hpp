// A child process run to its end with its standard output and error sent to
// /dev/null (the benchmark's instruction counters: valgrind, qemu-user).
#pragma once

#include <string>
#include <vector>

namespace artseg::bench {

// Runs args[0] (searched on PATH) with args; its exit code, or -1 when it
// could not be started or did not exit normally. stderr_file: where its
// standard error goes ("" = /dev/null, like its standard output).
int run_quiet_child(std::vector<std::string> args, const std::string& stderr_file = "");

// The last lines of a file (a child's standard error), at most max_bytes of
// them, "" when it cannot be read.
std::string tail_of_file(const std::string& file, size_t max_bytes);

// On the first line of file that starts with one of keys (e.g. "summary: "),
// the number after the key; false when there is no such line.
bool read_count_line(const std::string& file, const std::vector<std::string>& keys, unsigned long long& count);

}  // namespace artseg::bench
