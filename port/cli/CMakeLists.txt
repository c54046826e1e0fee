target_sources(artseg_cli PRIVATE main.cpp command_registry.cpp cmd_estimate.cpp cmd_version.cpp cmd_eval.cpp cmd_catalog.cpp)
