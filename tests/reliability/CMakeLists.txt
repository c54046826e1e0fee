# Reliability (issue #6): the bad-input matrix through the C API and the CLI.
artseg_add_test(test_bad_inputs_api test_bad_inputs_api.cpp)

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
