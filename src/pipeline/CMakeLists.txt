target_sources(artseg_objects PRIVATE estimator.cpp settings.cpp)
