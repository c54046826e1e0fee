// How much work the slowest tests do. A build with ARTSEG_SANITIZE=ON
// (cmake/ArtsegSanitizers.cmake defines ARTSEG_SANITIZED_BUILD) runs 10-50x
// slower: there those tests run a reduced amount that still takes every code
// path (each sensor / hand combination of the scene catalog; a stream longer
// than the frame buffer with an estimate mid-stream and one at the end); the
// full amount runs in every other build (the dev step).
#pragma once

namespace artseg::test {

#ifdef ARTSEG_SANITIZED_BUILD
inline constexpr bool kReducedWork = true;
#else
inline constexpr bool kReducedWork = false;
#endif

}  // namespace artseg::test
