target_sources(artseg_objects PRIVATE face_prior.cpp refine.cpp)
