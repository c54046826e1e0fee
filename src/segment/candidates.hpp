// Candidate points of the moving part (paper SIII-C.1, ALGORITHM.md stage 5):
// reference points that, moved into each used frame by the estimated motion,
// land on that frame's surface with a matching normal.
#pragma once

#include <cstdint>

#include "align/joint_estimate.hpp"
#include "cloud/frame_cloud.hpp"
#include "segment/visibility.hpp"
#include "util/parallel_for.hpp"
#include "util/span.hpp"

namespace artseg::segment {

struct CandidateSettings {
  double tau_m = 0.05;              // 5 cm in the first pass, 3 cm later
  double grazing_dot = -0.25;       // skip a frame when ray . normal > -0.25 (~75 degrees)
  double normal_agree_dot = 0.92;   // normals disagree at dot <= 0.92 (~23 degrees) ...
  double normal_penalty_m2 = 1.0;   // ... which adds 1 m^2 to the squared distance
  int min_frames = 2;               // at least two frames must have contributed
  double search_radius_m = 0.5;     // farther neighbours count as this far
};

// The visibility test: with a camera and the frames' images, a frame votes on
// a point only where the moved point is in view: inside the image, not under
// the person, with a measured depth no nearer than the point by more than tau
// (else something stands in front of it). Without them every frame votes.

// frames[0] is the reference (the background cloud, state 0); candidates are
// marked among its points. Frames whose state is within min_motion of 0 do
// not vote (they cannot tell a moving part from the static scene).
// out_flags: one byte per reference point (1 = candidate). Returns the count.
// scratch (optional, one entry per reference point, overwritten): with it the
// same flags are found faster, by skipping the points that no frame's dynamic
// points come near. With a parallel-for, ranges of the reference points are
// judged as tasks: the same flags (each depends on its point only).
size_t find_candidates(Span<const cloud::FrameCloud* const> frames, const align::JointEstimate& estimate,
                       const CandidateSettings& settings, double min_motion, Span<uint8_t> out_flags,
                       const Visibility& visibility = Visibility{}, Span<uint32_t> scratch = Span<uint32_t>(),
                       const ParallelFor& parallel = ParallelFor{});

// Fewer reference points than this per task are not worth a task; a task
// judges blocks of kPointsPerBlock points, every tasks-th one.
inline constexpr size_t kMinPointsPerTask = 1024;
inline constexpr size_t kPointsPerBlock = 256;

}  // namespace artseg::segment
