# The trajectory fit (ALGORITHM.md stage 2).
artseg_add_test(test_fit
  test_jacobians.cpp
  test_ransac.cpp
  test_swept_angle.cpp
  test_track_fit.cpp
  test_fit_track_api.cpp)
# The core fit allocates nothing: a counting global operator new proves it.
artseg_add_test(test_fit_no_alloc test_fit_no_alloc.cpp)
# The type decision on realistic simulated tracks (accuracy figures in the log).
artseg_add_test(test_fit_decision
  test_type_decision.cpp
  ${PROJECT_SOURCE_DIR}/tests/support/track_sim.cpp)
# Under AddressSanitizer the replaced operator new/delete (malloc/free) meet
# allocations made through ASan's own operator new before ours is bound;
# the mismatch report is about the test's instrumentation, not the library.
set_tests_properties(test_fit_no_alloc PROPERTIES ENVIRONMENT "ASAN_OPTIONS=alloc_dealloc_mismatch=0")
