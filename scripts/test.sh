#!/usr/bin/env bash
# Everything CI checks, in one command (CI's .ci/run calls exactly this):
#   set-up (missing Debian packages), then for each build tree: configure with its
#   preset (CMakePresets.json), build once, run its tests with ctest:
#     dev       x86-64, RelWithDebInfo, warnings as errors (install test excluded)
#     sanitize  AddressSanitizer + UndefinedBehaviorSanitizer, everything incl. tests
#     fuzz      clang-14 libFuzzer targets (ASan + UBSan): replay the seed corpus,
#               then fuzz each target for ARTSEG_FUZZ_SECONDS (default 30) s
#     tsan      ThreadSanitizer (clang-14): the core + tests/reliability/test_threads
#     aarch64   cross build of the core + tests, tests under qemu-aarch64
#     armhf     cross build of the core + tests (build only, see BUILD_ONLY)
#     install   `cmake --install` of the dev tree + consumer projects (ctest -L install)
#   then a summary: tests passed/total per step and the time of each step.
#   Exit status 0 only when every step passed.
#
#   ./scripts/test.sh                 all steps
#   ./scripts/test.sh dev aarch64     only these steps (in the order given)
# Build trees are build/<preset> and are reused (incremental) when they exist.
# Under CI (CI set; or ARTSEG_PRUNE_TREES=1) a tree is deleted once its step is over,
# all but the dev tree, which the install step reuses: the seven trees take several
# GB, the CI machine's disk may be small. ARTSEG_PRUNE_TREES=0 keeps them.
set -euo pipefail

ROOT="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
cd "$ROOT"

ALL_STEPS=(dev sanitize fuzz tsan aarch64 armhf install)
if [[ $# -gt 0 ]]; then
  STEPS=("$@")
else
  STEPS=("${ALL_STEPS[@]}")
fi
for step in "${STEPS[@]}"; do
  case " ${ALL_STEPS[*]} " in
    *" $step "*) ;;
    *) echo "test.sh: unknown step '$step' (steps: ${ALL_STEPS[*]})" >&2; exit 2 ;;
  esac
done

# Trees that are built (warnings as errors) but whose tests are not run: the
# armhf tests have not been validated under qemu-arm yet (the Foundation issue
# asks that armhf builds; aarch64 is the tested ARM target).
BUILD_ONLY=(armhf)

JOBS="$(nproc)"
LOG_DIR="$ROOT/build/logs"
mkdir -p "$LOG_DIR"
# This run's logs only (the failure notes read them).
rm -f "$LOG_DIR"/*.log "$LOG_DIR"/*.log.build

# Sanitizer run-time options: stop at the first error, report leaks.
SANITIZER_ENV=(
  "ASAN_OPTIONS=halt_on_error=1:detect_leaks=1:abort_on_error=0:detect_stack_use_after_return=1:check_initialization_order=1:strict_init_order=1"
  "UBSAN_OPTIONS=halt_on_error=1:print_stacktrace=1"
)

# The fuzz step: seconds per target, and the targets (tests/fuzz/).
FUZZ_SECONDS="${ARTSEG_FUZZ_SECONDS:-30}"
FUZZ_TARGETS=(fuzz_manifest fuzz_keypoints fuzz_trajectory fuzz_png fuzz_c_api)

# Prune finished trees (see above): default on under CI, off otherwise.
if [[ -n "${CI:-}" ]]; then PRUNE_TREES="${ARTSEG_PRUNE_TREES:-1}"; else PRUNE_TREES="${ARTSEG_PRUNE_TREES:-0}"; fi

declare -A RESULT=() COUNTS=() BUILD_S=() TEST_S=()
overall=0
# What failed, repeated after the summary (CI may show only the end of the output).
FAILURE_NOTES=""
note_failure() { FAILURE_NOTES+="$*"$'\n'; }
# build_errors LOG: a failed build's first compiler, linker and CMake errors.
build_errors() {
  grep -E -m 20 -e ': (fatal )?error:' -e 'Fatal error:' -e 'No space left on device' -e 'CMake Error' \
    -e 'undefined reference' -e '^FAILED:' "$1" || true
}
# Free space (MB) on the build trees' file system, and the least seen so far.
free_mb() { { df -Pm "$ROOT/build" 2>/dev/null || true; } | awk 'NR == 2 { print $4 } END { if (NR < 2) print 0 }'; }
FREE_START_MB="$(free_mb)"; FREE_MIN_MB="$FREE_START_MB"
note_free() { local f; f="$(free_mb)"; (( f < FREE_MIN_MB )) && FREE_MIN_MB="$f"; return 0; }
# prune_tree PRESET: delete build/PRESET when PRUNE_TREES is 1 (a fuzzer's crash
# inputs, build/fuzz/fuzz-artifacts, are kept).
prune_tree() {
  [[ "$PRUNE_TREES" == 1 && -d "$ROOT/build/$1" ]] || return 0
  note_free
  if find "$ROOT/build/$1" -mindepth 1 -maxdepth 1 ! -name fuzz-artifacts -exec rm -rf {} +; then
    echo "test.sh: pruned build/$1 (ARTSEG_PRUNE_TREES=0 keeps it)"
  else
    echo "test.sh: warning: could not prune all of build/$1"
  fi
}
# test_failures LOG: ctest's list of failed tests, or the log's end when it has none.
test_failures() {
  if grep -q 'The following tests FAILED' "$1"; then
    sed -n '/The following tests FAILED/,$p' "$1" | head -n 20
  else
    tail -n 20 "$1"
  fi
}
t_start=$(date +%s)

banner() { printf '\n=== %s ===\n' "$*"; }

# ctest_counts LOG: "passed/total" from ctest's closing line
# ("100% tests passed, 0 tests failed out of 7"), or "?" when there is none.
ctest_counts() {
  local line failed total
  line="$(grep -E '[0-9]+% tests passed, [0-9]+ tests? failed out of [0-9]+' "$1" | tail -n 1 || true)"
  if [[ -z "$line" ]]; then echo "?"; return; fi
  failed="$(sed -E 's/.* ([0-9]+) tests? failed out of ([0-9]+).*/\1/' <<<"$line")"
  total="$(sed -E 's/.* ([0-9]+) tests? failed out of ([0-9]+).*/\2/' <<<"$line")"
  echo "$((total - failed))/$total"
}

# run_tree PRESET [CTEST_ARGS...]: configure + build + ctest of build/PRESET.
run_tree() {
  local preset="$1"; shift
  local log="$LOG_DIR/$preset.log" t0 t1 t2 rc=0
  banner "$preset: configure + build"
  t0=$(date +%s)
  if ! { cmake --preset "$preset" && cmake --build --preset "$preset" -j "$JOBS"; } 2>&1 | tee "$log.build"; then
    BUILD_S[$preset]=$(( $(date +%s) - t0 ))
    RESULT[$preset]="BUILD FAILED"; COUNTS[$preset]="-"; TEST_S[$preset]=0
    overall=1
    note_failure "$preset build: $(build_errors "$log.build")"
    return 0
  fi
  t1=$(date +%s)
  BUILD_S[$preset]=$((t1 - t0))
  if [[ " ${BUILD_ONLY[*]} " == *" $preset "* ]]; then
    # Built, tests not run (see BUILD_ONLY above).
    RESULT[$preset]="ok (build only)"; COUNTS[$preset]="-"; TEST_S[$preset]=0
    return 0
  fi
  banner "$preset: ctest"
  local env_prefix=()
  [[ "$preset" == sanitize ]] && env_prefix=(env "${SANITIZER_ENV[@]}")
  "${env_prefix[@]}" ctest --preset "$preset" --parallel "$JOBS" "$@" 2>&1 | tee "$log" || rc=$?
  t2=$(date +%s)
  TEST_S[$preset]=$((t2 - t1))
  COUNTS[$preset]="$(ctest_counts "$log")"
  if [[ $rc -eq 0 ]]; then
    RESULT[$preset]="ok"
  else
    RESULT[$preset]="TESTS FAILED"; overall=1
    note_failure "$preset: $(test_failures "$log")"
  fi
}

# The install step reuses the dev tree (built by the dev step, or built here).
run_install() {
  local log="$LOG_DIR/install.log" t0 t1 rc=0
  t0=$(date +%s)
  if [[ "${RESULT[dev]:-}" != ok && "${RESULT[dev]:-}" != "TESTS FAILED" ]]; then
    if [[ -n "${RESULT[dev]:-}" ]]; then
      RESULT[install]="SKIPPED (dev build failed)"; COUNTS[install]="-"
      BUILD_S[install]=0; TEST_S[install]=0; overall=1
      note_failure "install: skipped, the dev build failed"
      return 0
    fi
    banner "install: configure + build the dev tree"
    if ! { cmake --preset dev && cmake --build --preset dev -j "$JOBS"; } 2>&1 | tee "$log.build"; then
      RESULT[install]="BUILD FAILED"; COUNTS[install]="-"
      BUILD_S[install]=$(( $(date +%s) - t0 )); TEST_S[install]=0; overall=1
      note_failure "install build: $(build_errors "$log.build")"
      return 0
    fi
  fi
  t1=$(date +%s)
  BUILD_S[install]=$((t1 - t0))
  banner "install: ctest -L install (dev tree)"
  ctest --preset dev -L '^install$' 2>&1 | tee "$log" || rc=$?
  TEST_S[install]=$(( $(date +%s) - t1 ))
  COUNTS[install]="$(ctest_counts "$log")"
  if [[ $rc -eq 0 ]]; then
    RESULT[install]="ok"
  else
    RESULT[install]="TESTS FAILED"; overall=1
    note_failure "install: $(test_failures "$log")"
  fi
}

# The fuzz tree (build + corpus replay through run_tree), then each target
# fuzzed for FUZZ_SECONDS. New inputs go to build/fuzz/fuzz-work/<target>
# (the committed corpus is only read); a crash leaves its input in
# build/fuzz/fuzz-artifacts/ (add it to tests/fuzz/corpus/<target>/ once fixed).
run_fuzz() {
  run_tree fuzz
  [[ "${RESULT[fuzz]}" == ok ]] || return 0
  local t0 failed=0 passed=0 target work log execs
  t0=$(date +%s)
  banner "fuzz: each target for ${FUZZ_SECONDS} s"
  mkdir -p "$ROOT/build/fuzz/fuzz-artifacts"
  for target in "${FUZZ_TARGETS[@]}"; do
    work="$ROOT/build/fuzz/fuzz-work/$target"
    log="$LOG_DIR/fuzz-$target.log"
    mkdir -p "$work"
    if "$ROOT/build/fuzz/tests/fuzz/$target" -max_total_time="$FUZZ_SECONDS" -timeout=30 -rss_limit_mb=2048 \
         -print_final_stats=1 -artifact_prefix="$ROOT/build/fuzz/fuzz-artifacts/$target-" \
         "$work" "$ROOT/tests/fuzz/corpus/$target" >"$log" 2>&1; then
      passed=$((passed + 1))
      execs="$(grep -E '^stat::number_of_executed_units' "$log" | awk '{print $2}' || true)"
      echo "$target: ok, ${execs:-?} executions in ${FUZZ_SECONDS} s"
    else
      failed=$((failed + 1))
      echo "$target: FAILED (log $log):"
      tail -n 40 "$log"
      # The sanitizer's or libFuzzer's report: its error line, the first frames, the input.
      note_failure "fuzz $target: $(grep -E -m 60 'ERROR|SUMMARY|runtime error|deadly signal|timeout|out-of-memory|^ +#[0-9]+ 0x|Test unit written|^Base64' "$log")"
    fi
  done
  TEST_S[fuzz]=$(( TEST_S[fuzz] + $(date +%s) - t0 ))
  # Counts: the corpus replays (ctest) plus one per fuzzed target.
  if [[ "${COUNTS[fuzz]}" =~ ^([0-9]+)/([0-9]+)$ ]]; then
    COUNTS[fuzz]="$((BASH_REMATCH[1] + passed))/$((BASH_REMATCH[2] + ${#FUZZ_TARGETS[@]}))"
  fi
  if [[ $failed -ne 0 ]]; then RESULT[fuzz]="FUZZER FAILED"; overall=1; fi
}

banner "set-up"
t0=$(date +%s)
"$ROOT/scripts/setup-debian.sh"
SETUP_S=$(( $(date +%s) - t0 ))

for step in "${STEPS[@]}"; do
  case "$step" in
    dev) run_tree dev -LE '^install$' ;;
    install) run_install ;;
    fuzz) run_fuzz ;;
    *) run_tree "$step" ;;
  esac
  note_free
  case "$step" in dev | install) ;; *) prune_tree "$step" ;; esac
done
if grep -q -s 'No space left on device' "$LOG_DIR"/*.log*; then
  note_failure "disk: a step ran out of space ('No space left on device'; ${FREE_START_MB} MB were free at the start)"
fi

total_s=$(( $(date +%s) - t_start ))
passed_sum=0; total_sum=0
banner "summary"
printf '%-10s %-28s %-8s %10s %8s\n' step result tests build_s test_s
printf '%-10s %-28s %-8s %10s %8s\n' set-up ok - "$SETUP_S" -
for step in "${STEPS[@]}"; do
  printf '%-10s %-28s %-8s %10s %8s\n' "$step" "${RESULT[$step]}" "${COUNTS[$step]}" \
    "${BUILD_S[$step]}" "${TEST_S[$step]}"
  c="${COUNTS[$step]}"
  if [[ "$c" =~ ^([0-9]+)/([0-9]+)$ ]]; then
    passed_sum=$((passed_sum + BASH_REMATCH[1])); total_sum=$((total_sum + BASH_REMATCH[2]))
  fi
done
echo "elapsed: ${total_s} s (logs in build/logs/)"
echo "disk: ${FREE_START_MB} MB free at the start, ${FREE_MIN_MB} MB at the least (between steps)"
echo "total: ${passed_sum} passed, $((total_sum - passed_sum)) failed"
if [[ -n "$FAILURE_NOTES" ]]; then
  banner "failures (details above and in build/logs/)"
  printf '%s' "$FAILURE_NOTES"
fi
if [[ $overall -ne 0 ]]; then
  echo "test.sh: FAILED"
else
  echo "test.sh: all steps passed"
fi
exit "$overall"
