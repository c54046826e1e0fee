// A child process run to its end with its standard output and error sent to
// /dev/null (the benchmark's instruction counters: valgrind, qemu-user).
#pragma once

#include <string>
#include <vector>

namespace artseg::bench {

// Runs args[0] (searched on PATH) with args; its exit code, or -1 when it
// could not be started or did not exit normally.
int run_quiet_child(std::vector<std::string> args);

// The number after the first line of file that starts with one of keys
// (e.g. "summary: "), or false when there is none.
bool read_count_line(const std::string& file, const std::vector<std::string>& keys, unsigned long long& count);

}  // namespace artseg::bench
