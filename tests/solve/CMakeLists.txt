artseg_add_test(test_solve test_robust_loss.cpp test_levenberg_marquardt.cpp test_lm_final_linearization.cpp
                test_marginal_covariance.cpp)
# The solver allocates nothing: Eigen's run-time malloc guard proves it.
artseg_add_test(test_solve_no_malloc test_lm_no_malloc.cpp)
target_compile_definitions(test_solve_no_malloc PRIVATE EIGEN_RUNTIME_NO_MALLOC)
