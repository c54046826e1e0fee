# ARTSEG_COMPRESS_DEBUG=ON (the default): debug sections are written zlib-compressed
# (-gz, compiler and linker), wherever the toolchain supports it. Eigen's templates
# make the debug information about 99 % of every object and executable built with -g
# (a statically linked test: 0.7 MB of code, 79 MB of DWARF); compressed, it is about
# a quarter of that, so the CI's seven trees fit on a small disk. gdb, valgrind, the
# sanitizers' symbolizers and binutils >= 2.26 read compressed sections; turn this
# off for a tool that does not.
option(ARTSEG_COMPRESS_DEBUG "Compress debug sections (-gz) when the toolchain supports it" ON)
if(ARTSEG_COMPRESS_DEBUG)
  include(CheckCXXCompilerFlag)
  include(CheckLinkerFlag)
  check_cxx_compiler_flag(-gz ARTSEG_CXX_HAS_GZ)
  check_linker_flag(CXX -gz ARTSEG_LINKER_HAS_GZ)
  if(ARTSEG_CXX_HAS_GZ AND ARTSEG_LINKER_HAS_GZ)
    add_compile_options(-gz)
    add_link_options(-gz)
  else()
    message(STATUS "artseg: the toolchain does not take -gz; debug sections stay uncompressed")
  endif()
endif()
