# The install test: `cmake --install` of this build tree into a fresh prefix, then
# consumer projects built against that prefix only, with find_package(artseg) (C and
# C++, static and shared) and with pkg-config (C), and run. See install_test.cmake.
#
# Registered for native, unsanitized builds: a cross-built install would need the
# consumer cross-built and emulated too, and sanitized libraries need sanitized
# consumers; both trees test the same install rules as the native one.
if(CMAKE_CROSSCOMPILING OR ARTSEG_SANITIZE)
  message(STATUS "artseg: install test not registered (cross build or sanitizer build)")
  return()
endif()

find_program(ARTSEG_PKG_CONFIG_EXECUTABLE NAMES pkg-config pkgconf)
if(NOT ARTSEG_PKG_CONFIG_EXECUTABLE)
  message(FATAL_ERROR "artseg: the install test needs pkg-config (scripts/setup-debian.sh installs it)")
endif()

add_test(NAME install_consumer
  COMMAND ${CMAKE_COMMAND}
    -D ARTSEG_BUILD_DIR=${PROJECT_BINARY_DIR}
    -D ARTSEG_CONSUMER_DIR=${CMAKE_CURRENT_SOURCE_DIR}/consumer
    -D ARTSEG_WORK_DIR=${CMAKE_CURRENT_BINARY_DIR}/work
    -D ARTSEG_CONFIG=$<CONFIG>
    -D ARTSEG_VERSION=${PROJECT_VERSION}
    -D ARTSEG_LIBDIR=${CMAKE_INSTALL_LIBDIR}
    -D ARTSEG_PKGCONFIGDIR=${ARTSEG_INSTALL_PKGCONFIGDIR}
    -D ARTSEG_EXPECT_SHARED=$<TARGET_EXISTS:artseg_shared>
    -D ARTSEG_GENERATOR=${CMAKE_GENERATOR}
    -D ARTSEG_C_COMPILER=${CMAKE_C_COMPILER}
    -D ARTSEG_CXX_COMPILER=${CMAKE_CXX_COMPILER}
    -D ARTSEG_PKG_CONFIG=${ARTSEG_PKG_CONFIG_EXECUTABLE}
    -P ${CMAKE_CURRENT_SOURCE_DIR}/install_test.cmake)
# Its own label, so scripts/test.sh can time it as a step of its own (ctest -L install).
set_tests_properties(install_consumer PROPERTIES LABELS install TIMEOUT 600)
