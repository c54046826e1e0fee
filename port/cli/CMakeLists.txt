target_sources(artseg_cli PRIVATE main.cpp command_registry.cpp cmd_version.cpp cmd_fit_track.cpp)
