find_package(Catch2 2.13 REQUIRED)

# One Catch2 main, compiled once.
add_library(artseg_catch_main STATIC support/catch_main.cpp)
target_link_libraries(artseg_catch_main PUBLIC Catch2::Catch2)

# artseg_add_test(NAME SOURCES...): a Catch2 executable registered as one CTest
# test (CTest runs it through CMAKE_CROSSCOMPILING_EMULATOR when cross-built).
function(artseg_add_test name)
  add_executable(${name} ${ARGN})
  target_link_libraries(${name} PRIVATE artseg_catch_main artseg_internal)
  target_include_directories(${name} PRIVATE ${CMAKE_CURRENT_SOURCE_DIR} ${PROJECT_SOURCE_DIR}/tests)
  artseg_set_warnings(${name})
  add_test(NAME ${name} COMMAND ${name} --order decl --warn NoAssertions)
endfunction()

# artseg_use_counting_allocator(TARGET): the test executable's global operator
# new and delete become the counting ones of support/counting_allocator.hpp.
function(artseg_use_counting_allocator target)
  target_sources(${target} PRIVATE ${PROJECT_SOURCE_DIR}/tests/support/counting_allocator.cpp)
  # The replacement operators free what malloc returned, which GCC cannot see through.
  if(CMAKE_CXX_COMPILER_ID STREQUAL "GNU")
    target_compile_options(${target} PRIVATE -Wno-mismatched-new-delete)
  endif()
endfunction()

add_subdirectory(util)
add_subdirectory(geometry)
add_subdirectory(solve)
add_subdirectory(api)
add_subdirectory(fit)
add_subdirectory(track)
add_subdirectory(cloud)
add_subdirectory(align)
add_subdirectory(segment)
add_subdirectory(refine)
add_subdirectory(buffer)
add_subdirectory(pipeline)
add_subdirectory(reliability)
add_subdirectory(fuzz)

# The port layer's tests use OpenCV as an oracle: not in a cross build of the port
# layer (preset aarch64-cli builds the `artseg` binary alone).
if(ARTSEG_BUILD_PORT AND NOT CMAKE_CROSSCOMPILING)
  add_subdirectory(port)
  add_subdirectory(fixtures)
  add_subdirectory(eval)
  # The benchmark's smoke run: 1 repetition of an 8-frame Kinect v2 recording (not timed).
  if(TARGET artseg_bench)
    add_test(NAME artseg_bench_smoke COMMAND artseg_bench --smoke --work ${PROJECT_BINARY_DIR}/bench-smoke)
    set_tests_properties(artseg_bench_smoke PROPERTIES LABELS "bench;fast" TIMEOUT 300)
  endif()
  # The instruction-counting qemu plugin of `artseg_bench --qemu-aarch64`
  # against callgrind, both counting one x86-64 program.
  if(TARGET artseg_qemu_insn)
    add_executable(artseg_qemu_count_target bench/count_target.c)
    artseg_set_c_warnings(artseg_qemu_count_target)
    add_test(NAME qemu_insn_count
             COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/bench/qemu_insn_count.sh $<TARGET_FILE:artseg_qemu_insn>
                     $<TARGET_FILE:artseg_qemu_count_target> ${CMAKE_CURRENT_BINARY_DIR}/qemu-insn-count)
    set_tests_properties(qemu_insn_count PROPERTIES LABELS "bench;fast" SKIP_RETURN_CODE 77 TIMEOUT 120)
  endif()
endif()

# Sanitizer build only: canaries proving the sanitizers report and halt.
add_subdirectory(sanitizers)

# Installs this tree and builds consumer projects against it (label "install").
add_subdirectory(install)
