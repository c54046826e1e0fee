target_sources(artseg_objects PRIVATE refine.cpp)
