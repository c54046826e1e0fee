// The trajectory fit, ALGORITHM.md stage 2 as one call: checks, RANSAC line
// and circle with refinement, the swept angle, the type decision, the initial
// joint (Eq. 4) and the initial per-point states. No heap allocation: the
// caller provides the scratch (track_fit_scratch_bytes(n) bytes).
#pragma once

#include <cstddef>
#include <cstdint>

#include "artseg/artseg.h"
#include "fit/circle_fit.hpp"
#include "fit/fit_types.hpp"
#include "fit/line_fit.hpp"
#include "fit/jump_rejection.hpp"
#include "fit/swept_angle.hpp"
#include "fit/type_decision.hpp"
#include "geometry/joint.hpp"

namespace artseg::fit {

// Per-point working memory of fit_track, as views into one caller buffer.
struct TrackFitScratch {
  Vec3* smooth_points = nullptr;      // n: the points that pass the jump rejection, in time order
  double* residuals = nullptr;        // 2 n
  uint8_t* not_jump = nullptr;        // n: 1 = passed the jump rejection (indexed like the input)
  uint8_t* line_inliers = nullptr;    // n (indexed like smooth_points)
  uint8_t* circle_inliers = nullptr;  // n (indexed like smooth_points)
  uint8_t* kept = nullptr;            // n (indexed like smooth_points, then like the input)
};

// Bytes of scratch fit_track needs for n points (alignment slack included).
size_t track_fit_scratch_bytes(size_t n);

// Carves the views out of buffer (at least track_fit_scratch_bytes(n) bytes,
// any alignment).
TrackFitScratch make_track_fit_scratch(void* buffer, size_t n);

// The steps: (1) the checks (count, finite, track_extent >= min_motion_m);
// (2) outlier rejection first: points that jump away from their temporal
// neighbours by more than the RANSAC inlier distance are dropped
// (fit/jump_rejection.hpp); (3) RANSAC + refinement of a line and a circle
// on the remaining points; (4) the swept angle of the circle's inliers;
// (5) the type decision (fit/type_decision.hpp); (6) the joint (Eq. 4) and
// the initial states of every input point.
struct TrackFit {
  geometry::Joint joint;      // type, direction (oriented, Eq. 4), axis point
  double type_confidence = 0.5;
  LineFit line;               // the refined line (point nearest the first inlier)
  CircleFit circle;           // the refined circle (status kDegenerate if collinear)
  SweptAngle swept;           // of the circle's inliers about its centre
  TypeEvidence evidence;
  TypeDecision decision;
  size_t smooth_count = 0;    // points that passed the jump rejection
  size_t inlier_count = 0;    // input points within the inlier distance of the chosen model
  double rms_residual_m = 0.0;  // of those inliers to the chosen model
};

// Fits a joint to n points in time order. states_out: NULL or n doubles,
// receives the 1-D joint state of every point relative to the first one
// (m for prismatic, rad for revolute; the motion's direction is positive).
// Returns ARTSEG_OK, ARTSEG_ERR_TOO_FEW_POINTS (n < 3),
// ARTSEG_ERR_NON_FINITE_INPUT, ARTSEG_ERR_DEGENERATE_MOTION (track_extent <
// config.min_motion_m) or ARTSEG_ERR_FIT_FAILED (not even a line fits).
// The config must be valid (artseg_config_validate).
artseg_status fit_track(const Vec3* points, size_t n, const artseg_config_t& config,
                        const TrackFitScratch& scratch, double* states_out, TrackFit* out);

// The initial states of step 4: the 1-D value that best maps each point onto
// the first one under the joint (prismatic: projection on the direction
// relative to the first point; revolute: signed angle about the axis relative
// to the first point, unwrapped along the time order).
void initial_states(const Vec3* points, size_t n, const geometry::Joint& joint, double* states_out);

}  // namespace artseg::fit
