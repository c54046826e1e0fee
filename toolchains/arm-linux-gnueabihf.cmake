# 32-bit Arm Linux, hard-float ABI (Debian armhf): g++-arm-linux-gnueabihf + qemu-arm.
#   cmake -S . -B build/armhf --toolchain toolchains/arm-linux-gnueabihf.cmake -DARTSEG_BUILD_PORT=OFF
set(ARTSEG_CROSS_TRIPLE arm-linux-gnueabihf)
set(ARTSEG_CROSS_PROCESSOR arm)
set(ARTSEG_CROSS_QEMU qemu-arm)
include(${CMAKE_CURRENT_LIST_DIR}/linux-cross-base.cmake)
# GCC notes on every std::pair<64-bit, ...> passed by value that its argument passing
# changed in GCC 7.1 (compatibility with code built by GCC < 7.1 only): not our concern.
string(APPEND CMAKE_CXX_FLAGS_INIT " -Wno-psabi")
