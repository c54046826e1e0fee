target_sources(artseg_objects PRIVATE camera.cpp unit_vector.cpp joint.cpp)
