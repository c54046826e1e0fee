target_sources(artseg_objects PRIVATE depth_blocks.cpp depth_table.cpp frame_cloud.cpp kd_tree.cpp labels.cpp mask_bits.cpp normals.cpp queries.cpp ray_table.cpp)
