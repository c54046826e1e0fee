target_sources(artseg_port PRIVATE posix_clock.cpp run_estimate.cpp)
