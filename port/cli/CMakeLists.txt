target_sources(artseg_cli PRIVATE main.cpp command_registry.cpp cmd_catalog.cpp cmd_estimate.cpp cmd_eval.cpp cmd_fit_track.cpp cmd_version.cpp)
