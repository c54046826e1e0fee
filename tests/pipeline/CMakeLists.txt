artseg_add_test(test_pipeline test_estimator.cpp test_estimator_api.cpp test_type_check.cpp test_segment_start.cpp
                test_push_timing.cpp)
artseg_add_test(test_thin_panel_axis test_thin_panel_axis.cpp)
# Its own executable: it replaces the global operator new to count allocations.
artseg_add_test(test_memory test_memory.cpp)
artseg_use_counting_allocator(test_memory)
# The estimator's joint against golden values from x86-64 (run on aarch64 under qemu).
artseg_add_test(test_cross_agreement test_cross_agreement.cpp)
