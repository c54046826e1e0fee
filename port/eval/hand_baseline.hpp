// The hand-trajectory baseline (the issue "Recordings"): what the joint looks
// like from the hand alone, with no depth registration and no segmentation.
// Per frame: the chosen hand's centroid h_i (paper SIII-A, track::observe_hand
// with default settings, the person mask when present), then the trajectory fit
// (ALGORITHM.md stage 2, artseg_fit_track) -> type, axis, states. No masks.
#pragma once

#include <string>

#include "io/result.hpp"

namespace artseg::eval {

struct HandBaselineOptions {
  bool use_person_masks = true;
};

// An artseg-result/1 in memory: status "ok" with one state per frame, or the
// fit's failure name. The fit's states are relative to the first detected
// hand; frames before it get 0, frames without a hand the previous frame's
// state. timing_ms["total"]: reading + observing + fitting. IoError for an
// unreadable recording.
io::EstimateResult run_hand_baseline(const std::string& recording_dir, const HandBaselineOptions& options);

}  // namespace artseg::eval
