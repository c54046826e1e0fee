target_sources(artseg_objects PRIVATE axis_band_growth.cpp candidates.cpp clustering.cpp consistent_growth.cpp hidden_growth.cpp mask_state.cpp part_mask.cpp projected_fill.cpp vacated_growth.cpp)
