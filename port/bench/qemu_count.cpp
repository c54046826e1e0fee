#include "bench/qemu_count.hpp"

#include <cstdio>

#include "bench/quiet_child.hpp"

namespace artseg::bench {

QemuCount count_under_qemu(const std::string& qemu, const std::string& sysroot, const std::string& plugin,
                           const std::vector<std::string>& command, const std::string& count_file) {
  QemuCount count;
  std::remove(count_file.c_str());  // a count left by an earlier run is not this one's
  std::vector<std::string> args{qemu, "-L", sysroot, "-plugin", plugin + ",out=" + count_file};
  args.insert(args.end(), command.begin(), command.end());
  const std::string stderr_file = count_file + ".stderr";
  const int exit_code = run_quiet_child(args, stderr_file);
  if (exit_code != 0) {
    const std::string said = tail_of_file(stderr_file, 600);
    count.error = qemu + " exited with " + std::to_string(exit_code) + (said.empty() ? "" : ": " + said);
    return count;
  }
  unsigned long long instructions = 0;
  if (!read_count_line(count_file, {"instructions: "}, instructions)) {
    count.error = count_file + ": no count (did qemu load the plugin " + plugin + "?)";
    return count;
  }
  count.instructions = instructions;
  return count;
}

}  // namespace artseg::bench
