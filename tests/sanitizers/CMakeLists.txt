# Canaries of the sanitizer build: each program commits one error on purpose, and its
# test passes only when the sanitizer reports it and stops the program there. They
# prove that the tree is instrumented and that the test environment keeps
# halt_on_error and detect_leaks on (scripts/test.sh, CMakePresets.json "sanitize").
if(NOT ARTSEG_SANITIZE)
  return()
endif()

# artseg_add_sanitizer_canary(NAME SOURCE REPORT_REGEX)
function(artseg_add_sanitizer_canary name source report_regex)
  add_executable(${name} ${source})
  add_test(NAME ${name} COMMAND ${name})
  # The report must appear, and the program must not go on past the error.
  set_tests_properties(${name} PROPERTIES
    PASS_REGULAR_EXPRESSION "${report_regex}"
    FAIL_REGULAR_EXPRESSION "canary: went on after the error"
    LABELS sanitizer-canary)
endfunction()

artseg_add_sanitizer_canary(sanitizer_canary_heap_overflow canary_heap_overflow.cpp
  "ERROR: AddressSanitizer: heap-buffer-overflow")
artseg_add_sanitizer_canary(sanitizer_canary_leak canary_leak.cpp
  "ERROR: LeakSanitizer: detected memory leaks")
artseg_add_sanitizer_canary(sanitizer_canary_signed_overflow canary_signed_overflow.cpp
  "runtime error: signed integer overflow")
