# The file formats: artseg-recording/1, artseg-result/1, OpenPose keypoints,
# trajectory text/CSV (shared/design/RECORDING_FORMAT.md); PNG through our own codec
# (crc32, adler32, inflate/deflate, zlib_stream, png_*), no image library.
target_sources(artseg_port PRIVATE
  adler32.cpp
  crc32.cpp
  deflate.cpp
  huffman_code_lengths.cpp
  huffman_decode_table.cpp
  inflate.cpp
  literal_pairs.cpp
  lz77_matcher.cpp
  png_decode.cpp
  png_encode.cpp
  png_filter.cpp
  png_format.cpp
  zlib_stream.cpp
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
