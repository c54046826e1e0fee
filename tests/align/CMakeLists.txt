artseg_add_test(test_align test_alignment_problem.cpp test_icp.cpp)
