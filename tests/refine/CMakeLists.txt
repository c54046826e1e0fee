artseg_add_test(test_refine test_refine.cpp)
