artseg_add_test(test_pipeline test_estimator.cpp test_estimator_api.cpp)
artseg_add_test(test_thin_panel_axis test_thin_panel_axis.cpp)
# Its own executable: it replaces the global operator new to count allocations.
artseg_add_test(test_memory test_memory.cpp)
# The replacement operators free what malloc returned, which GCC cannot see through.
if(CMAKE_CXX_COMPILER_ID STREQUAL "GNU")
  target_compile_options(test_memory PRIVATE -Wno-mismatched-new-delete)
endif()
# The estimator's joint against golden values from x86-64 (run on aarch64 under qemu).
artseg_add_test(test_cross_agreement test_cross_agreement.cpp)
