# The port layer: files, formats, the clock and the CLI. With fixtures/, the
# only place that may use OpenCV (core, imgcodecs, imgproc), nlohmann-json and CLI11.
# artseg_port and the `artseg` binary link no OpenCV: PNGs go through port/io's
# own codec and the overlay pictures through port/app's own raster and font
# (OpenCV core and imgproc brought 16 more shared libraries, lapack, blas, tbb,
# X11, GL, gfortran..., and about 6 ms to every process start; imgcodecs pulls
# GDAL, Poppler, HDF5..., ~50 MB resident). OpenCV is still found here for the
# benchmark (bench/, which links imgcodecs and imgproc itself) and the tests' oracles.
# A cross build of the port layer (preset aarch64-cli: the `artseg` binary for the
# benchmark's instruction count under qemu) builds neither the benchmark nor the
# tests, so it needs no OpenCV.
if(NOT CMAKE_CROSSCOMPILING)
  find_package(ArtsegOpenCV REQUIRED)
endif()
find_package(nlohmann_json 3.10 REQUIRED)
find_package(CLI11 2.1 REQUIRED)

# File formats and I/O; stage folders add sources with target_sources(artseg_port ...).
add_library(artseg_port STATIC)
target_include_directories(artseg_port PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(artseg_port
  PUBLIC artseg_internal artseg_thread_pool nlohmann_json::nlohmann_json)
artseg_set_warnings(artseg_port)

# The command-line tool `artseg`. Each command is a source file that registers
# itself (see cli/command_registry.hpp) and is compiled into the executable.
add_executable(artseg_cli)
set_target_properties(artseg_cli PROPERTIES OUTPUT_NAME artseg)
target_link_libraries(artseg_cli PRIVATE artseg_port CLI11::CLI11)
artseg_set_warnings(artseg_cli)

add_subdirectory(io)
add_subdirectory(cli)
add_subdirectory(eval)
add_subdirectory(app)
# The benchmark interposes malloc (its counting allocator): not with the sanitizers
# (nor the fuzz build's; its qemu plugin must be a plain shared library).
if(NOT ARTSEG_SANITIZE AND NOT ARTSEG_FUZZ AND NOT CMAKE_CROSSCOMPILING)
  add_subdirectory(bench)
endif()
