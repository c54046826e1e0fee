#!/usr/bin/env bash
# The benchmark's qemu plugin (port/bench/qemu_insn_count.c) against an oracle:
# the same x86-64 program counted by qemu-x86_64 with the plugin and by
# valgrind's callgrind. Both count the program's guest instructions; they
# differ only in the dynamic loader's start-up, well under 1 % of this
# program's ~60 M. Exit 77 (skipped) on a machine that is not x86-64, or when
# qemu-x86_64 or valgrind is missing.
#
#   qemu_insn_count.sh PLUGIN TARGET WORK_DIR
set -euo pipefail
plugin=$1 target=$2 work=$3
[[ $(uname -m) == x86_64 ]] || { echo "skipped: the target program is built for this machine, not x86-64"; exit 77; }
for tool in qemu-x86_64 valgrind; do
  command -v "$tool" >/dev/null 2>&1 || { echo "skipped: $tool not found"; exit 77; }
done
mkdir -p "$work"
rm -f "$work/qemu.count" "$work/callgrind.out"
qemu-x86_64 -plugin "$plugin,out=$work/qemu.count" "$target" >/dev/null
valgrind --tool=callgrind --callgrind-out-file="$work/callgrind.out" "$target" >/dev/null 2>&1
qemu=$(sed -n 's/^instructions: //p' "$work/qemu.count")
callgrind=$(sed -n 's/^summary: //p' "$work/callgrind.out")
echo "qemu plugin: $qemu instructions; callgrind: $callgrind"
[[ -n "$qemu" && -n "$callgrind" ]] || { echo "FAIL: a count is missing"; exit 1; }
# |qemu - callgrind| <= 1 % of callgrind, and the loop's 10 M iterations are in it.
diff=$(( qemu > callgrind ? qemu - callgrind : callgrind - qemu ))
if (( qemu < 10000000 || diff * 100 > callgrind )); then
  echo "FAIL: the counts disagree by $diff"
  exit 1
fi
echo "agree within $diff instructions"
