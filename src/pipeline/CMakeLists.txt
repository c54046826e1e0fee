target_sources(artseg_objects PRIVATE estimator.cpp settings.cpp type_check.cpp)
