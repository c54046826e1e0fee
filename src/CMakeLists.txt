# The core: Eigen + nanoflann only; no I/O, no OpenCV. One object library feeds
# the static and the shared library so that both hold identical code.
add_library(artseg_objects OBJECT)
set_target_properties(artseg_objects PROPERTIES
  POSITION_INDEPENDENT_CODE ON
  CXX_VISIBILITY_PRESET hidden
  VISIBILITY_INLINES_HIDDEN ON)
target_include_directories(artseg_objects
  PUBLIC
    $<BUILD_INTERFACE:${PROJECT_SOURCE_DIR}/include>
    $<INSTALL_INTERFACE:${CMAKE_INSTALL_INCLUDEDIR}>
  PRIVATE
    ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(artseg_objects PRIVATE Eigen3::Eigen nanoflann::nanoflann)
target_compile_definitions(artseg_objects PRIVATE ARTSEG_SHARED_BUILD EIGEN_MPL2_ONLY)
artseg_set_warnings(artseg_objects)

# Each stage folder adds its sources with target_sources(artseg_objects ...).
add_subdirectory(api)
add_subdirectory(geometry)
add_subdirectory(solve)
add_subdirectory(fit)
add_subdirectory(track)
add_subdirectory(cloud)
add_subdirectory(align)
add_subdirectory(segment)
add_subdirectory(refine)
add_subdirectory(buffer)
add_subdirectory(pipeline)

add_library(artseg_static STATIC $<TARGET_OBJECTS:artseg_objects>)
set_target_properties(artseg_static PROPERTIES OUTPUT_NAME artseg EXPORT_NAME artseg)
target_include_directories(artseg_static PUBLIC
  $<BUILD_INTERFACE:${PROJECT_SOURCE_DIR}/include>
  $<INSTALL_INTERFACE:${CMAKE_INSTALL_INCLUDEDIR}>)
# C++ runtime and libm are needed by a C program that links the static library.
target_link_libraries(artseg_static INTERFACE $<$<LINK_LANGUAGE:C>:stdc++> m)
add_library(artseg::artseg ALIAS artseg_static)

if(ARTSEG_BUILD_SHARED)
  add_library(artseg_shared SHARED $<TARGET_OBJECTS:artseg_objects>)
  set_target_properties(artseg_shared PROPERTIES
    OUTPUT_NAME artseg EXPORT_NAME artseg_shared
    VERSION ${PROJECT_VERSION} SOVERSION ${PROJECT_VERSION_MAJOR})
  target_include_directories(artseg_shared PUBLIC
    $<BUILD_INTERFACE:${PROJECT_SOURCE_DIR}/include>
    $<INSTALL_INTERFACE:${CMAKE_INSTALL_INCLUDEDIR}>)
  add_library(artseg::artseg_shared ALIAS artseg_shared)
endif()

# Internal view for tests and the port layer: the core's private headers plus
# its dependencies. Not installed.
add_library(artseg_internal INTERFACE)
target_include_directories(artseg_internal INTERFACE ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(artseg_internal INTERFACE artseg_static Eigen3::Eigen nanoflann::nanoflann)
target_compile_definitions(artseg_internal INTERFACE EIGEN_MPL2_ONLY)
