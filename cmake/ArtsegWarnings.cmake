# Warnings for artseg's own targets only (never for dependencies' headers, which are
# included as SYSTEM through their imported targets).
function(artseg_set_warnings target)
  if(CMAKE_CXX_COMPILER_ID MATCHES "GNU|Clang")
    target_compile_options(${target} PRIVATE
      -Wall -Wextra -Wpedantic -Wconversion -Wsign-conversion -Wshadow
      -Wnon-virtual-dtor -Wold-style-cast -Wcast-align -Wnull-dereference
      $<$<BOOL:${ARTSEG_WARNINGS_AS_ERRORS}>:-Werror>
      # No fused multiply-add contraction: x86-64 (no FMA in the baseline ISA)
      # and ARM then round every operation alike, so a cross-built estimator
      # gives the same numbers as the desktop one.
      -ffp-contract=off)
  endif()
endfunction()

# The same for C sources (the C consumer test of the public header).
function(artseg_set_c_warnings target)
  if(CMAKE_C_COMPILER_ID MATCHES "GNU|Clang")
    target_compile_options(${target} PRIVATE -Wall -Wextra -Wpedantic -Wconversion
      $<$<BOOL:${ARTSEG_WARNINGS_AS_ERRORS}>:-Werror>)
  endif()
endfunction()
