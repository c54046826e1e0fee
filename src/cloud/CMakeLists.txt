target_sources(artseg_objects PRIVATE kd_tree.cpp)
