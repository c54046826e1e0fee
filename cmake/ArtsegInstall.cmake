# Installation rules (header, libraries, CMake package config, pkg-config file).
include(GNUInstallDirs)
install(DIRECTORY "${PROJECT_SOURCE_DIR}/include/artseg" DESTINATION "${CMAKE_INSTALL_INCLUDEDIR}")
