# cmake -P script run by the install_consumer test (see CMakeLists.txt for the -D inputs).
cmake_minimum_required(VERSION 3.25)

foreach(_var ARTSEG_BUILD_DIR ARTSEG_CONSUMER_DIR ARTSEG_WORK_DIR ARTSEG_VERSION ARTSEG_LIBDIR
             ARTSEG_PKGCONFIGDIR ARTSEG_EXPECT_SHARED ARTSEG_GENERATOR ARTSEG_C_COMPILER
             ARTSEG_CXX_COMPILER ARTSEG_PKG_CONFIG)
  if(NOT DEFINED ${_var} OR "${${_var}}" STREQUAL "")
    message(FATAL_ERROR "install_test.cmake: -D ${_var}=... is missing")
  endif()
endforeach()

# run(<description> COMMAND...): runs a command, fails the test with its output if it fails.
function(run description)
  execute_process(COMMAND ${ARGN} RESULT_VARIABLE _rc OUTPUT_VARIABLE _out ERROR_VARIABLE _out)
  if(NOT _rc EQUAL 0)
    message(FATAL_ERROR "install test: ${description} failed (${_rc}):\n${ARGN}\n${_out}")
  endif()
  message(STATUS "ok: ${description}")
  set(run_output "${_out}" PARENT_SCOPE)
endfunction()

set(prefix "${ARTSEG_WORK_DIR}/prefix")
file(REMOVE_RECURSE "${ARTSEG_WORK_DIR}")
file(MAKE_DIRECTORY "${ARTSEG_WORK_DIR}")

set(_config_args)
if(ARTSEG_CONFIG)
  set(_config_args --config "${ARTSEG_CONFIG}")
endif()
run("cmake --install into ${prefix}"
    "${CMAKE_COMMAND}" --install "${ARTSEG_BUILD_DIR}" --prefix "${prefix}" ${_config_args})

# What the install must hold.
set(_expected
  "include/artseg/artseg.h"
  "${ARTSEG_LIBDIR}/libartseg.a"
  "${ARTSEG_LIBDIR}/cmake/artseg/artsegConfig.cmake"
  "${ARTSEG_LIBDIR}/cmake/artseg/artsegConfigVersion.cmake"
  "${ARTSEG_LIBDIR}/cmake/artseg/artsegTargets.cmake"
  "${ARTSEG_PKGCONFIGDIR}/artseg.pc")
if(ARTSEG_EXPECT_SHARED)
  list(APPEND _expected "${ARTSEG_LIBDIR}/libartseg.so")
endif()
foreach(_file IN LISTS _expected)
  if(NOT EXISTS "${prefix}/${_file}")
    message(FATAL_ERROR "install test: ${prefix}/${_file} was not installed")
  endif()
endforeach()
message(STATUS "ok: installed files present")

# The package must not ask the consumer for the core's private dependencies.
file(GLOB _cmake_files "${prefix}/${ARTSEG_LIBDIR}/cmake/artseg/*.cmake")
foreach(_file IN LISTS _cmake_files)
  file(READ "${_file}" _text)
  foreach(_word "Eigen3::" "nanoflann::" "artseg_objects" "find_dependency")
    string(FIND "${_text}" "${_word}" _at)
    if(NOT _at EQUAL -1)
      message(FATAL_ERROR "install test: ${_file} mentions '${_word}'")
    endif()
  endforeach()
endforeach()
message(STATUS "ok: package files name no private dependency")

# 1. find_package(artseg): C and C++ consumers of the static and the shared library.
# Only the fresh prefix is searched: no package registry, no system artseg; and Eigen
# and nanoflann are made unfindable, so a config that needed them would fail here.
set(_consumer_build "${ARTSEG_WORK_DIR}/consumer-build")
set(_build_type "${ARTSEG_CONFIG}")
if(NOT _build_type)
  set(_build_type Release)
endif()
run("configure the find_package consumer"
    "${CMAKE_COMMAND}" -S "${ARTSEG_CONSUMER_DIR}" -B "${_consumer_build}"
    -G "${ARTSEG_GENERATOR}" --no-warn-unused-cli
    "-DCMAKE_BUILD_TYPE=${_build_type}"
    "-DCMAKE_C_COMPILER=${ARTSEG_C_COMPILER}"
    "-DCMAKE_CXX_COMPILER=${ARTSEG_CXX_COMPILER}"
    "-DCMAKE_PREFIX_PATH=${prefix}"
    -DCMAKE_FIND_USE_PACKAGE_REGISTRY=OFF
    -DCMAKE_FIND_USE_SYSTEM_PACKAGE_REGISTRY=OFF
    -DCMAKE_FIND_USE_CMAKE_SYSTEM_PATH=OFF
    "-DARTSEG_EXPECTED_PREFIX=${prefix}"
    -DCMAKE_DISABLE_FIND_PACKAGE_Eigen3=ON
    -DCMAKE_DISABLE_FIND_PACKAGE_nanoflann=ON
    "-DARTSEG_EXPECTED_VERSION=${ARTSEG_VERSION}"
    "-DARTSEG_EXPECT_SHARED=${ARTSEG_EXPECT_SHARED}")
message(STATUS "${run_output}")
run("build the find_package consumer"
    "${CMAKE_COMMAND}" --build "${_consumer_build}" ${_config_args} --verbose)

set(_programs consumer_c_static consumer_cxx_static)
if(ARTSEG_EXPECT_SHARED)
  list(APPEND _programs consumer_c_shared consumer_cxx_shared)
endif()
foreach(_program IN LISTS _programs)
  file(GLOB_RECURSE _exe "${_consumer_build}/${_program}" "${_consumer_build}/${_program}.exe")
  if(NOT _exe)
    message(FATAL_ERROR "install test: ${_program} was not built in ${_consumer_build}")
  endif()
  list(GET _exe 0 _exe)
  run("run ${_program}" "${_exe}")
endforeach()

# 2. pkg-config: a C program compiled and linked by hand, as a Makefile would.
set(ENV{PKG_CONFIG_PATH} "${prefix}/${ARTSEG_PKGCONFIGDIR}")
set(ENV{PKG_CONFIG_LIBDIR} "${prefix}/${ARTSEG_PKGCONFIGDIR}")
run("pkg-config --modversion artseg" "${ARTSEG_PKG_CONFIG}" --modversion artseg)
string(STRIP "${run_output}" _pc_version)
if(NOT _pc_version STREQUAL ARTSEG_VERSION)
  message(FATAL_ERROR "install test: artseg.pc says version '${_pc_version}', expected '${ARTSEG_VERSION}'")
endif()
run("pkg-config --cflags artseg" "${ARTSEG_PKG_CONFIG}" --cflags artseg)
separate_arguments(_pc_cflags UNIX_COMMAND "${run_output}")
run("pkg-config --variable=libdir artseg" "${ARTSEG_PKG_CONFIG}" --variable=libdir artseg)
string(STRIP "${run_output}" _pc_libdir)
if(ARTSEG_EXPECT_SHARED)
  # Shared: `pkg-config --libs` (-lartseg picks libartseg.so), run path to the prefix.
  run("pkg-config --libs artseg" "${ARTSEG_PKG_CONFIG}" --libs artseg)
  separate_arguments(_pc_libs UNIX_COMMAND "${run_output}")
  list(APPEND _pc_libs "-Wl,-rpath,${_pc_libdir}")
else()
  # Static only: `pkg-config --static --libs` adds the C++ runtime and libm.
  run("pkg-config --static --libs artseg" "${ARTSEG_PKG_CONFIG}" --static --libs artseg)
  separate_arguments(_pc_libs UNIX_COMMAND "${run_output}")
endif()
set(_pc_exe "${ARTSEG_WORK_DIR}/consumer_c_pkgconfig")
run("compile + link the pkg-config consumer"
    "${ARTSEG_C_COMPILER}" -std=c99 -Wall -Wextra -Werror ${_pc_cflags}
    "${ARTSEG_CONSUMER_DIR}/consumer.c" -o "${_pc_exe}" ${_pc_libs})
run("run consumer_c_pkgconfig" "${_pc_exe}")

# The static library through pkg-config too: the archive named explicitly, the rest
# of `pkg-config --static --libs` (C++ runtime, libm) after it.
run("pkg-config --static --libs-only-l artseg"
    "${ARTSEG_PKG_CONFIG}" --static --libs-only-l artseg)
separate_arguments(_pc_static_libs UNIX_COMMAND "${run_output}")
list(REMOVE_ITEM _pc_static_libs -lartseg)
set(_pc_static_exe "${ARTSEG_WORK_DIR}/consumer_c_pkgconfig_static")
run("compile + link the static pkg-config consumer"
    "${ARTSEG_C_COMPILER}" -std=c99 -Wall -Wextra -Werror ${_pc_cflags}
    "${ARTSEG_CONSUMER_DIR}/consumer.c" -o "${_pc_static_exe}"
    "${_pc_libdir}/libartseg.a" ${_pc_static_libs})
run("run consumer_c_pkgconfig_static" "${_pc_static_exe}")

message(STATUS "install test: all consumers built and ran")
