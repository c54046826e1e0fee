# The trajectory fit (ALGORITHM.md stage 2).
artseg_add_test(test_fit
  test_jacobians.cpp
  test_ransac.cpp
  test_swept_angle.cpp
  test_track_fit.cpp
  test_fit_track_api.cpp)
# The core fit allocates nothing: a counting global operator new proves it.
artseg_add_test(test_fit_no_alloc test_fit_no_alloc.cpp)
artseg_use_counting_allocator(test_fit_no_alloc)
# The type decision on realistic simulated tracks (accuracy figures in the log).
artseg_add_test(test_fit_decision
  test_type_decision.cpp
  ${PROJECT_SOURCE_DIR}/tests/support/track_sim.cpp)
