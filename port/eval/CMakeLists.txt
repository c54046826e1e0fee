target_sources(artseg_port PRIVATE metrics.cpp)
