// Accuracy of one estimate against ground truth (the issue "Recordings",
// evaluator): pure arithmetic, no I/O, so a test can drive it alone.
#pragma once

#include <cstdint>
#include <optional>
#include <string>
#include <vector>

#include "geometry/types.hpp"

namespace artseg::eval {

// A joint as the evaluator sees it (estimate or ground truth).
struct JointLine {
  std::string type;  // "prismatic" | "revolute"
  Vec3 direction = Vec3::UnitX();
  Vec3 point = Vec3::Zero();  // revolute: any point on the axis
  std::vector<double> states;  // one per frame, m or rad
};

// The angle between two lines' directions, degrees, in [0, 90] (the sign of a
// direction does not matter for a line).
double line_angle_deg(const Vec3& a, const Vec3& b);

// Distance from point p to the line (point, direction), m.
double point_to_line_distance_m(const Vec3& p, const Vec3& line_point, const Vec3& line_direction);

// The shortest distance between two lines, m; parallel lines give the distance
// between them (not 0, and not a division by zero).
double line_to_line_distance_m(const Vec3& point_a, const Vec3& direction_a, const Vec3& point_b,
                               const Vec3& direction_b);

// Mean absolute state error over frames, with the estimate's sign aligned to the
// truth by the sign of direction_est . direction_truth (a flipped direction or
// axis flips the sign of every state). nullopt when the counts differ or are 0.
std::optional<double> mean_state_error(const JointLine& estimate, const JointLine& truth);

// Intersection over union of two equally sized 8-bit masks (non-zero = set);
// nullopt when both are empty or the sizes differ.
std::optional<double> mask_iou(const std::vector<uint8_t>& a, const std::vector<uint8_t>& b);

struct Metrics {
  bool type_correct = false;
  double axis_direction_error_deg = 0.0;
  // Revolute truth only: distance from the true axis point to the estimated
  // line, and the line-to-line distance.
  std::optional<double> axis_point_error_m;
  std::optional<double> axis_line_distance_m;
  std::optional<double> state_error;  // m or rad, as the truth's unit
  std::optional<double> mask_iou;     // mean over frames whose true part has >= 50 px
};

Metrics compare_joint(const JointLine& estimate, const JointLine& truth);

// Frames whose true part mask has fewer pixels than this are left out of the IoU mean.
inline constexpr size_t kMinPartPixelsForIou = 50;

// Mean IoU over the frames whose truth has >= kMinPartPixelsForIou set pixels;
// nullopt when no frame qualifies. The two lists pair up by position.
std::optional<double> mean_mask_iou(const std::vector<std::vector<uint8_t>>& estimated,
                                    const std::vector<std::vector<uint8_t>>& truth);

}  // namespace artseg::eval
