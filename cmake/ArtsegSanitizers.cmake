# ARTSEG_SANITIZE=ON: AddressSanitizer + UndefinedBehaviorSanitizer for everything built
# in this tree, with UB reports made fatal so a test run fails on the first one.
if(ARTSEG_SANITIZE)
  set(_artseg_san_flags -fsanitize=address,undefined -fno-sanitize-recover=all -fno-omit-frame-pointer)
  add_compile_options(${_artseg_san_flags})
  add_link_options(-fsanitize=address,undefined)
  # Read by the slowest tests to run a reduced amount of work under the
  # sanitizers (tests/support/test_scale.hpp); the full amount runs in the dev step.
  add_compile_definitions(ARTSEG_SANITIZED_BUILD=1)
endif()
