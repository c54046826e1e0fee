# Reliability (issue #6): the bad-input matrix through the C API and the CLI,
# the soak test, the threading test.
artseg_add_test(test_bad_inputs_api test_bad_inputs_api.cpp)

# Two estimators on two threads (also built alone by the `tsan` preset).
artseg_add_test(test_threads test_threads.cpp)
find_package(Threads REQUIRED)
target_link_libraries(test_threads PRIVATE Threads::Threads artseg_thread_pool)

# Its own executable: it replaces the global operator new to measure the heap.
# Label "soak": 10,000 frames in the dev tree; the sanitize tree (where every
# access is checked, ARTSEG_SANITIZED_BUILD) and cross trees run under an
# emulator (ARTSEG_EMULATED_BUILD) soak 2,000 (test_soak.cpp states the sizes).
artseg_add_test(test_soak test_soak.cpp)
set_tests_properties(test_soak PROPERTIES LABELS soak)
if(CMAKE_CROSSCOMPILING_EMULATOR)
  target_compile_definitions(test_soak PRIVATE ARTSEG_EMULATED_BUILD=1)
endif()
artseg_use_counting_allocator(test_soak)

if(ARTSEG_BUILD_PORT)
  # The same matrix through `artseg estimate`: files cut short, corrupted,
  # mistyped or missing, and output folders that cannot be written.
  artseg_add_test(test_bad_inputs_cli test_bad_inputs_cli.cpp)
  target_link_libraries(test_bad_inputs_cli PRIVATE artseg_port)
  target_include_directories(test_bad_inputs_cli PRIVATE ${PROJECT_SOURCE_DIR}/tests/port)
  target_compile_definitions(test_bad_inputs_cli PRIVATE ARTSEG_CLI_PATH="$<TARGET_FILE:artseg_cli>")
  add_dependencies(test_bad_inputs_cli artseg_cli)
  if(CMAKE_CROSSCOMPILING_EMULATOR)
    list(JOIN CMAKE_CROSSCOMPILING_EMULATOR " " _artseg_rel_emulator)
    target_compile_definitions(test_bad_inputs_cli PRIVATE ARTSEG_CLI_EMULATOR="${_artseg_rel_emulator}")
  endif()
endif()
