target_sources(artseg_objects PRIVATE status.cpp config.cpp fit_track.cpp)
