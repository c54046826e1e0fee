# The trajectory fit (ALGORITHM.md stage 2).
target_sources(artseg_objects PRIVATE
  line_fit.cpp
  circle_fit.cpp
  swept_angle.cpp
  jump_rejection.cpp
  track_extent.cpp
  type_decision.cpp
  track_fit.cpp)
