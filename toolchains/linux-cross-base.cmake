# Shared part of artseg's Linux cross toolchain files (Debian's g++-<triple> cross
# compilers + qemu-user). A per-triple file sets ARTSEG_CROSS_TRIPLE,
# ARTSEG_CROSS_PROCESSOR and ARTSEG_CROSS_QEMU, then includes this file.
#
# Cross builds cover the core and its tests (configure with -DARTSEG_BUILD_PORT=OFF),
# or the `artseg` binary without tests (preset aarch64-cli, for the benchmark's
# instruction count under qemu). Every dependency they use is header-only (Eigen
# and nanoflann for the core, Catch2 for the tests, nlohmann-json and CLI11 for
# the binary), so the host's Debian packages serve every target.
if(NOT ARTSEG_CROSS_TRIPLE OR NOT ARTSEG_CROSS_PROCESSOR OR NOT ARTSEG_CROSS_QEMU)
  message(FATAL_ERROR "linux-cross-base.cmake: include it from a per-triple toolchain file "
                      "that sets ARTSEG_CROSS_TRIPLE, ARTSEG_CROSS_PROCESSOR and ARTSEG_CROSS_QEMU")
endif()

set(CMAKE_SYSTEM_NAME Linux)
set(CMAKE_SYSTEM_PROCESSOR ${ARTSEG_CROSS_PROCESSOR})

set(CMAKE_C_COMPILER ${ARTSEG_CROSS_TRIPLE}-gcc)
set(CMAKE_CXX_COMPILER ${ARTSEG_CROSS_TRIPLE}-g++)

# The target's libraries and headers (Debian's libc6-dev-<arch>-cross layout).
set(ARTSEG_CROSS_SYSROOT /usr/${ARTSEG_CROSS_TRIPLE})
set(CMAKE_FIND_ROOT_PATH ${ARTSEG_CROSS_SYSROOT})
set(CMAKE_FIND_ROOT_PATH_MODE_PROGRAM NEVER)
set(CMAKE_FIND_ROOT_PATH_MODE_LIBRARY ONLY)
set(CMAKE_FIND_ROOT_PATH_MODE_INCLUDE ONLY)
set(CMAKE_FIND_ROOT_PATH_MODE_PACKAGE ONLY)

# The header-only packages come from the host: name their config directories
# (a <Package>_DIR that holds the config file is used as it is, not re-rooted).
# A cache entry given on the command line (-DEigen3_DIR=...) wins.
set(Eigen3_DIR /usr/share/eigen3/cmake CACHE PATH "Eigen3 (header-only, host package)")
set(nanoflann_DIR /usr/share/nanoflann/cmake CACHE PATH "nanoflann (header-only, host package)")
set(Catch2_DIR /usr/lib/cmake/Catch2 CACHE PATH "Catch2 (header-only, host package)")
# The port layer's, for a cross build of the `artseg` binary (preset aarch64-cli).
set(nlohmann_json_DIR /usr/share/cmake/nlohmann_json CACHE PATH "nlohmann-json (header-only, host package)")
set(CLI11_DIR /usr/share/cmake/CLI11 CACHE PATH "CLI11 (header-only, host package)")

# nanoflann's and Catch2's imported targets name /usr/include, the host's header
# directory. As -isystem it would come before the target's C library headers;
# -idirafter puts it after every directory of the cross compiler, so a header is
# taken from /usr/include only when the target has none of that name (nanoflann.hpp,
# catch2/). CMake then lists /usr/include among the compiler's implicit include
# directories and leaves the -isystem out. Eigen's /usr/include/eigen3 holds only Eigen.
set(CMAKE_C_FLAGS_INIT "-idirafter /usr/include")
set(CMAKE_CXX_FLAGS_INIT "-idirafter /usr/include")

# `ctest` runs the cross-built test executables under qemu-user with the target's
# dynamic loader and libraries (add_test with a target name uses this emulator).
set(CMAKE_CROSSCOMPILING_EMULATOR ${ARTSEG_CROSS_QEMU} -L ${ARTSEG_CROSS_SYSROOT})
