target_sources(artseg_objects PRIVATE unit_vector.cpp joint.cpp)
