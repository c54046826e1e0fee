target_sources(artseg_objects PRIVATE status.cpp config.cpp estimator_api.cpp fit_track.cpp)
