artseg_add_test(test_cloud test_kd_tree.cpp)
