# port tests: file formats (artseg_port) and the `artseg` command line.
artseg_add_test(test_port_io
  test_recording_io.cpp
  test_openpose_keypoints.cpp
  test_result_io.cpp
  test_trajectory_file.cpp
  test_mutated_inputs.cpp)
# OpenCV is linked here only as an oracle (what does OpenCV itself read back?).
find_package(ArtsegOpenCV REQUIRED)
target_link_libraries(test_port_io PRIVATE artseg_port ArtsegOpenCV::imgcodecs)
target_compile_definitions(test_port_io PRIVATE
  ARTSEG_TRACKS_DIR="${PROJECT_SOURCE_DIR}/fixtures/tracks")

