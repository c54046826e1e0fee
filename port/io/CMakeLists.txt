# target_sources(artseg_port PRIVATE ...) for the file formats.
target_sources(artseg_port PRIVATE placeholder.cpp)
