target_sources(artseg_objects PRIVATE candidates.cpp clustering.cpp hidden_growth.cpp part_mask.cpp vacated_growth.cpp)
