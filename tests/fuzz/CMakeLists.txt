# Fuzz targets (issue #6): each is one LLVMFuzzerTestOneInput in its own file.
# - ARTSEG_FUZZ=ON (the `fuzz` preset, clang): libFuzzer executables; the CTest
#   test <target>_corpus runs every seed once (-runs=0). scripts/test.sh's fuzz
#   step then fuzzes each for a bounded time.
# - Otherwise (gcc, every other tree): the same entry with replay_main.cpp, and
#   <target>_corpus replays the committed corpus (seeds and past crashers) as a
#   regression test, under ASan + UBSan in the sanitize tree.
# All carry the CTest label "fuzz"; artseg_fuzz_targets builds them all.
set(ARTSEG_FUZZ_CORPUS_DIR ${CMAKE_CURRENT_SOURCE_DIR}/corpus)
add_custom_target(artseg_fuzz_targets)

function(artseg_add_fuzz name)
  if(ARTSEG_FUZZ)
    add_executable(${name} ${name}.cpp)
    target_link_options(${name} PRIVATE -fsanitize=fuzzer)
    add_test(NAME ${name}_corpus COMMAND ${name} -runs=0 ${ARTSEG_FUZZ_CORPUS_DIR}/${name})
  else()
    add_executable(${name} ${name}.cpp replay_main.cpp)
    add_test(NAME ${name}_corpus COMMAND ${name} ${ARTSEG_FUZZ_CORPUS_DIR}/${name})
  endif()
  target_link_libraries(${name} PRIVATE artseg_internal ${ARGN})
  target_include_directories(${name} PRIVATE ${PROJECT_SOURCE_DIR}/tests)
  artseg_set_warnings(${name})
  set_tests_properties(${name}_corpus PROPERTIES LABELS fuzz)
  add_dependencies(artseg_fuzz_targets ${name})
endfunction()

artseg_add_fuzz(fuzz_c_api)
if(ARTSEG_BUILD_PORT)
  artseg_add_fuzz(fuzz_manifest artseg_port)
  artseg_add_fuzz(fuzz_keypoints artseg_port)
  artseg_add_fuzz(fuzz_trajectory artseg_port)
  artseg_add_fuzz(fuzz_png artseg_port)
endif()
