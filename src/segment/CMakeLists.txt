target_sources(artseg_objects PRIVATE candidates.cpp clustering.cpp part_mask.cpp vacated_growth.cpp)
