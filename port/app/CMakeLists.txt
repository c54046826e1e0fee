target_sources(artseg_port PRIVATE
  posix_clock.cpp
  run_estimate.cpp
  held_frames.cpp
  estimator_memory.cpp
  part_geometry.cpp
  part_ply.cpp
  glyphs.cpp
  raster.cpp
  overlay.cpp
  write_estimate.cpp)
