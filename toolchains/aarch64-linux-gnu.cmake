# 64-bit Arm Linux (Debian arm64): g++-aarch64-linux-gnu + qemu-aarch64.
#   cmake -S . -B build/aarch64 --toolchain toolchains/aarch64-linux-gnu.cmake -DARTSEG_BUILD_PORT=OFF
set(ARTSEG_CROSS_TRIPLE aarch64-linux-gnu)
set(ARTSEG_CROSS_PROCESSOR aarch64)
set(ARTSEG_CROSS_QEMU qemu-aarch64)
include(${CMAKE_CURRENT_LIST_DIR}/linux-cross-base.cmake)
