# The file formats: artseg-recording/1, artseg-result/1, OpenPose keypoints,
# trajectory text/CSV (shared/design/RECORDING_FORMAT.md).
target_sources(artseg_port PRIVATE
  atomic_file.cpp
  json_fields.cpp
  png_image.cpp
  recording_paths.cpp
  openpose_keypoints.cpp
  recording_reader.cpp
  recording_writer.cpp
  result.cpp
  staged_output.cpp
  ply_file.cpp
  trajectory_file.cpp)
