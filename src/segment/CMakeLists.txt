target_sources(artseg_objects PRIVATE axis_band_growth.cpp candidates.cpp clustering.cpp hidden_growth.cpp mask_state.cpp part_mask.cpp projected_fill.cpp surface_growth.cpp vacated_growth.cpp)
