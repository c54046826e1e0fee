artseg_add_test(test_eval test_metrics.cpp)
target_link_libraries(test_eval PRIVATE artseg_port)
