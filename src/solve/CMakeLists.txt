target_sources(artseg_objects PRIVATE termination.cpp)
