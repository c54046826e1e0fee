target_sources(artseg_objects PRIVATE alignment_problem.cpp icp.cpp)
