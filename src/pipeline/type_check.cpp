#include "pipeline/type_check.hpp"

namespace artseg::pipeline {

bool depth_checks_type(geometry::JointType track_type, double track_confidence, bool every_frame_masked,
                       const TypeCheckSettings& settings) {
  if (track_type == geometry::JointType::kRevolute && !every_frame_masked &&
      !settings.revolute_without_person_masks) {
    return false;
  }
  return track_confidence <= settings.max_confidence;
}

}  // namespace artseg::pipeline
