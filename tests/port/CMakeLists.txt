# port tests: file formats (artseg_port) and the `artseg` command line.
artseg_add_test(test_port_io
  test_recording_io.cpp
  test_openpose_keypoints.cpp
  test_result_io.cpp
  test_trajectory_file.cpp
  test_mutated_inputs.cpp
  test_recording_perf.cpp
  test_push_order.cpp
  test_held_frames.cpp
  test_estimator_memory.cpp)
# OpenCV is linked here only as an oracle (what does OpenCV itself read back?).
find_package(ArtsegOpenCV REQUIRED)
target_link_libraries(test_port_io PRIVATE artseg_port ArtsegOpenCV::imgcodecs)
target_compile_definitions(test_port_io PRIVATE
  ARTSEG_TRACKS_DIR="${PROJECT_SOURCE_DIR}/fixtures/tracks")

# Our PNG codec (port/io: CRC-32, Adler-32, inflate, deflate, PNG reader/writer),
# with OpenCV's imgcodecs (libpng + zlib) as the oracle.
artseg_add_test(test_port_png
  test_png_checksums.cpp
  test_png_deflate.cpp
  test_huffman_decode_table.cpp
  test_png_unfilter.cpp
  test_png_decode.cpp
  test_png_corrupt.cpp)
target_link_libraries(test_port_png PRIVATE artseg_port ArtsegOpenCV::imgcodecs)
target_compile_definitions(test_port_png PRIVATE ARTSEG_SOURCE_DIR="${PROJECT_SOURCE_DIR}")

# Runs the built `artseg` executable on the bundled trajectories.
artseg_add_test(test_cli_fit_track test_cli_fit_track.cpp)
target_link_libraries(test_cli_fit_track PRIVATE artseg_port)
target_compile_definitions(test_cli_fit_track PRIVATE
  ARTSEG_CLI_PATH="$<TARGET_FILE:artseg_cli>"
  ARTSEG_TRACKS_DIR="${PROJECT_SOURCE_DIR}/fixtures/tracks")
add_dependencies(test_cli_fit_track artseg_cli)
# A cross build runs the CLI through the same emulator as the tests.
if(CMAKE_CROSSCOMPILING_EMULATOR)
  list(JOIN CMAKE_CROSSCOMPILING_EMULATOR " " _artseg_cli_emulator)
  target_compile_definitions(test_cli_fit_track PRIVATE ARTSEG_CLI_EMULATOR="${_artseg_cli_emulator}")
endif()

# The PLY content, axis segment and overlay pictures on constructed inputs.
artseg_add_test(test_estimate_outputs test_estimate_outputs.cpp)
target_link_libraries(test_estimate_outputs PRIVATE artseg_port)

# `artseg estimate` on a recording rendered in the test from a catalog scene.
artseg_add_test(test_cli_estimate test_cli_estimate.cpp)
target_link_libraries(test_cli_estimate PRIVATE artseg_port artseg_render ArtsegOpenCV::imgcodecs)
target_compile_definitions(test_cli_estimate PRIVATE
  ARTSEG_CLI_PATH="$<TARGET_FILE:artseg_cli>"
  ARTSEG_SCENE_DIR="${PROJECT_SOURCE_DIR}/fixtures/scenes")
add_dependencies(test_cli_estimate artseg_cli)

# The overlay's raster and font (port/app) against brute-force oracles.
artseg_add_test(test_raster test_raster.cpp)
target_link_libraries(test_raster PRIVATE artseg_port)
