# The evaluator: metrics, evaluation of a result against a recording's ground
# truth, and the hand-trajectory baseline (no renderer needed).
target_sources(artseg_port PRIVATE metrics.cpp evaluate.cpp hand_baseline.cpp)

# The catalog run also renders scenes, so it links the fixture renderer
# (fixtures/, target artseg_render, defined after port/; CMake resolves the
# name when generating).
add_library(artseg_catalog STATIC catalog.cpp)
target_link_libraries(artseg_catalog PUBLIC artseg_port artseg_render)
artseg_set_warnings(artseg_catalog)
target_link_libraries(artseg_cli PRIVATE artseg_catalog)
