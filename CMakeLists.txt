cmake_minimum_required(VERSION 3.25)

# The version lives in one place: the ARTSEG_VERSION_* macros of the public header.
file(STRINGS "${CMAKE_CURRENT_SOURCE_DIR}/include/artseg/artseg.h" _artseg_version_lines
     REGEX "^#define ARTSEG_VERSION_(MAJOR|MINOR|PATCH) +[0-9]+")
foreach(_line IN LISTS _artseg_version_lines)
  string(REGEX MATCH "ARTSEG_VERSION_(MAJOR|MINOR|PATCH) +([0-9]+)" _m "${_line}")
  set(_artseg_${CMAKE_MATCH_1} "${CMAKE_MATCH_2}")
endforeach()

project(artseg
  VERSION ${_artseg_MAJOR}.${_artseg_MINOR}.${_artseg_PATCH}
  DESCRIPTION "Hand motion-guided articulation and segmentation estimation"
  LANGUAGES C CXX)

option(ARTSEG_BUILD_TESTS "Build the Catch2 test executables" ON)
option(ARTSEG_BUILD_PORT "Build the port layer (files, formats, CLI; needs OpenCV, nlohmann-json, CLI11)" ON)
option(ARTSEG_BUILD_SHARED "Build the shared core library besides the static one" ON)
option(ARTSEG_WARNINGS_AS_ERRORS "Treat compiler warnings on artseg targets as errors" OFF)
option(ARTSEG_SANITIZE "Build with AddressSanitizer and UndefinedBehaviorSanitizer" OFF)
option(ARTSEG_FUZZ "Build the fuzz targets with libFuzzer (clang; ASan + UBSan)" OFF)
option(ARTSEG_TSAN "Build with ThreadSanitizer" OFF)

set(CMAKE_CXX_STANDARD 17)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
set(CMAKE_C_STANDARD 99)
set(CMAKE_C_STANDARD_REQUIRED ON)

list(APPEND CMAKE_MODULE_PATH "${CMAKE_CURRENT_SOURCE_DIR}/cmake")
# Before src/: its $<INSTALL_INTERFACE:${CMAKE_INSTALL_INCLUDEDIR}> needs the variable set
# on the first configure too.
include(GNUInstallDirs)
include(ArtsegWarnings)
include(ArtsegSanitizers)
include(ArtsegFuzz)
include(ArtsegDebugInfo)

find_package(Eigen3 3.4 REQUIRED NO_MODULE)
find_package(nanoflann 1.4 REQUIRED)

add_subdirectory(src)
# The port's thread pool (standard library only) builds in every tree, the
# core-only ones included: test_threads runs the estimator through it.
add_subdirectory(port/threads)

if(ARTSEG_BUILD_PORT)
  add_subdirectory(port)
  add_subdirectory(fixtures)
endif()

# Before the tests: tests/install reads the install layout defined here.
include(ArtsegInstall)

if(ARTSEG_BUILD_TESTS)
  enable_testing()
  add_subdirectory(tests)
endif()
