target_sources(artseg_objects PRIVATE alignment_problem.cpp depth_edge.cpp icp.cpp)
