// The instruction count of a cross-built program under qemu-user, through the
// benchmark's own TCG plugin (qemu_insn_count.c): `artseg_bench --qemu-aarch64
// build/aarch64-cli/port/artseg` counts the aarch64 build's instructions on a
// recording (qemu executes the guest code the Arm compiler made; the count is
// the number of Arm instructions, not a time).
#pragma once

#include <cstdint>
#include <string>
#include <vector>

namespace artseg::bench {

struct QemuCount {
  uint64_t instructions = 0;  // 0 when the run failed (error says why)
  std::string error;
};

// qemu: e.g. "qemu-aarch64"; sysroot: the target's loader and libraries
// (qemu's -L, "/usr/aarch64-linux-gnu"); plugin: the counting plugin's shared
// library; command: the guest program and its arguments; count_file: where
// the plugin writes its count.
QemuCount count_under_qemu(const std::string& qemu, const std::string& sysroot, const std::string& plugin,
                           const std::vector<std::string>& command, const std::string& count_file);

}  // namespace artseg::bench
