artseg_add_test(test_eval test_metrics.cpp test_evaluate.cpp test_catalog.cpp)
target_link_libraries(test_eval PRIVATE artseg_port artseg_catalog)
target_compile_definitions(test_eval PRIVATE ARTSEG_SCENE_DIR="${ARTSEG_SCENE_DIR}")
