# ARTSEG_FUZZ=ON (clang only, the `fuzz` preset): every target in this tree is
# instrumented for libFuzzer's coverage guidance and built with ASan + UBSan
# (UB reports fatal); the fuzz targets in tests/fuzz link libFuzzer's main.
# Coverage skips Eigen's, nanoflann's and the standard library's templates
# (cmake/fuzz-coverage-ignorelist.txt says why).
# ARTSEG_TSAN=ON (the `tsan` preset): ThreadSanitizer for everything built.
if(ARTSEG_FUZZ)
  if(NOT CMAKE_CXX_COMPILER_ID MATCHES "Clang")
    message(FATAL_ERROR "ARTSEG_FUZZ needs clang (libFuzzer): configure with the `fuzz` preset")
  endif()
  if(ARTSEG_SANITIZE OR ARTSEG_TSAN)
    message(FATAL_ERROR "ARTSEG_FUZZ brings its own sanitizers: leave ARTSEG_SANITIZE and ARTSEG_TSAN off")
  endif()
  add_compile_options(-fsanitize=fuzzer-no-link,address,undefined -fno-sanitize-recover=all
                      -fno-omit-frame-pointer
                      -fsanitize-coverage-ignorelist=${PROJECT_SOURCE_DIR}/cmake/fuzz-coverage-ignorelist.txt)
  add_link_options(-fsanitize=address,undefined)
endif()
if(ARTSEG_TSAN)
  if(ARTSEG_SANITIZE)
    message(FATAL_ERROR "ThreadSanitizer cannot be combined with ARTSEG_SANITIZE (ASan)")
  endif()
  add_compile_options(-fsanitize=thread -fno-omit-frame-pointer)
  add_link_options(-fsanitize=thread)
endif()
