# Installation rules: the public header, the static and the shared core library,
# the `artseg` command-line tool (when the port layer is built), a CMake package
# (find_package(artseg) -> artseg::artseg, artseg::artseg_shared) and a pkg-config
# file (artseg.pc).
include(GNUInstallDirs)
include(CMakePackageConfigHelpers)

set(ARTSEG_INSTALL_CMAKEDIR "${CMAKE_INSTALL_LIBDIR}/cmake/artseg"
    CACHE STRING "Where artsegConfig.cmake is installed, relative to the prefix")
set(ARTSEG_INSTALL_PKGCONFIGDIR "${CMAKE_INSTALL_LIBDIR}/pkgconfig"
    CACHE STRING "Where artseg.pc is installed, relative to the prefix")

install(DIRECTORY "${PROJECT_SOURCE_DIR}/include/artseg"
        DESTINATION "${CMAKE_INSTALL_INCLUDEDIR}" COMPONENT artseg_development)

# Both libraries are made from the object library's files ($<TARGET_OBJECTS:...> as
# sources), not by linking it, so the export names neither artseg_objects nor its
# private, header-only dependencies (Eigen, nanoflann): consumers need neither.
set(_artseg_export_targets artseg_static)
if(TARGET artseg_shared)
  list(APPEND _artseg_export_targets artseg_shared)
endif()
install(TARGETS ${_artseg_export_targets} EXPORT artsegTargets
  ARCHIVE DESTINATION "${CMAKE_INSTALL_LIBDIR}" COMPONENT artseg_development
  LIBRARY DESTINATION "${CMAKE_INSTALL_LIBDIR}" COMPONENT artseg_runtime
          NAMELINK_COMPONENT artseg_development
  RUNTIME DESTINATION "${CMAKE_INSTALL_BINDIR}" COMPONENT artseg_runtime)
install(EXPORT artsegTargets
  NAMESPACE artseg::
  FILE artsegTargets.cmake
  DESTINATION "${ARTSEG_INSTALL_CMAKEDIR}"
  COMPONENT artseg_development)

configure_package_config_file(
  "${PROJECT_SOURCE_DIR}/cmake/artsegConfig.cmake.in"
  "${PROJECT_BINARY_DIR}/artsegConfig.cmake"
  INSTALL_DESTINATION "${ARTSEG_INSTALL_CMAKEDIR}"
  NO_SET_AND_CHECK_MACRO)
# 0.x: a minor release may change the API, so only the same MAJOR.MINOR matches.
write_basic_package_version_file(
  "${PROJECT_BINARY_DIR}/artsegConfigVersion.cmake"
  VERSION "${PROJECT_VERSION}"
  COMPATIBILITY SameMinorVersion)
install(FILES
  "${PROJECT_BINARY_DIR}/artsegConfig.cmake"
  "${PROJECT_BINARY_DIR}/artsegConfigVersion.cmake"
  DESTINATION "${ARTSEG_INSTALL_CMAKEDIR}"
  COMPONENT artseg_development)

# artseg.pc finds the prefix from its own place (${pcfiledir}), so an install with
# `cmake --install <dir> --prefix <elsewhere>` or DESTDIR stays usable.
if(IS_ABSOLUTE "${ARTSEG_INSTALL_PKGCONFIGDIR}" OR IS_ABSOLUTE "${CMAKE_INSTALL_LIBDIR}"
   OR IS_ABSOLUTE "${CMAKE_INSTALL_INCLUDEDIR}")
  set(ARTSEG_PC_PREFIX "${CMAKE_INSTALL_PREFIX}")
  set(ARTSEG_PC_LIBDIR "${CMAKE_INSTALL_FULL_LIBDIR}")
  set(ARTSEG_PC_INCLUDEDIR "${CMAKE_INSTALL_FULL_INCLUDEDIR}")
else()
  file(RELATIVE_PATH _artseg_pc_up "/prefix/${ARTSEG_INSTALL_PKGCONFIGDIR}" "/prefix")
  string(REGEX REPLACE "/$" "" _artseg_pc_up "${_artseg_pc_up}")
  set(ARTSEG_PC_PREFIX "\${pcfiledir}/${_artseg_pc_up}")
  set(ARTSEG_PC_LIBDIR "\${prefix}/${CMAKE_INSTALL_LIBDIR}")
  set(ARTSEG_PC_INCLUDEDIR "\${prefix}/${CMAKE_INSTALL_INCLUDEDIR}")
endif()
configure_file("${PROJECT_SOURCE_DIR}/cmake/artseg.pc.in" "${PROJECT_BINARY_DIR}/artseg.pc" @ONLY)
install(FILES "${PROJECT_BINARY_DIR}/artseg.pc"
        DESTINATION "${ARTSEG_INSTALL_PKGCONFIGDIR}" COMPONENT artseg_development)

if(TARGET artseg_cli)
  install(TARGETS artseg_cli RUNTIME DESTINATION "${CMAKE_INSTALL_BINDIR}" COMPONENT artseg_runtime)
endif()
