# artseg_bench: the performance benchmark (issue 5). Built by default; not a
# timed test: tests/CMakeLists.txt adds a 1-repetition smoke run (label "bench").
add_executable(artseg_bench
  callgrind.cpp
  child_run.cpp
  core_run.cpp
  cpu_clock.cpp
  floor.cpp
  heap_counter.cpp
  main.cpp
  measure.cpp
  output_compare.cpp
  plot.cpp
  push_breakdown.cpp
  qemu_count.cpp
  quiet_child.cpp
  report.cpp
  scaling.cpp
  stats.cpp
  workload.cpp)
target_include_directories(artseg_bench PRIVATE ${PROJECT_SOURCE_DIR}/port)
target_link_libraries(artseg_bench PRIVATE artseg_catalog CLI11::CLI11 ArtsegOpenCV::imgcodecs ArtsegOpenCV::imgproc)
target_compile_definitions(artseg_bench PRIVATE
  ARTSEG_BENCH_SCENE_DIR="${PROJECT_SOURCE_DIR}/fixtures/scenes"
  ARTSEG_BENCH_WORK_DIR="${PROJECT_BINARY_DIR}/bench-work"
  ARTSEG_BENCH_CLI_PATH="$<TARGET_FILE:artseg_cli>"
  ARTSEG_BENCH_QEMU_PLUGIN="$<TARGET_FILE:artseg_qemu_insn>")
add_dependencies(artseg_bench artseg_cli artseg_qemu_insn)
artseg_set_warnings(artseg_bench)

# The instruction-counting plugin for qemu-user (--qemu-aarch64): a host shared
# library that qemu loads; the symbols it calls are qemu's.
add_library(artseg_qemu_insn MODULE qemu_insn_count.c)
set_target_properties(artseg_qemu_insn PROPERTIES C_VISIBILITY_PRESET hidden)
artseg_set_c_warnings(artseg_qemu_insn)
