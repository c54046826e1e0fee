// Refinement with the hand soft constraint (paper SIII-D, Eqs. 8-10):
// minimise (1/n) c_geo + lambda c_hand, where c_geo pairs the segmented
// reference points with each used frame (unit weights) and c_hand ties the 21
// hand keypoints of every frame to those of the anchor frame (the first frame
// with a detected hand), weighted by the product of their confidences.
#pragma once

#include <array>

#include "align/correspondence.hpp"
#include "align/icp.hpp"
#include "align/joint_estimate.hpp"
#include "cloud/frame_cloud.hpp"
#include "segment/candidates.hpp"
#include "track/hand_track.hpp"
#include "util/parallel_for.hpp"
#include "util/span.hpp"

namespace artseg::refine {

struct RefineSettings {
  int iterations = 10;            // the authors' 10
  double gate_start_m = 0.04;     // gate 4 cm shrinking to 1 cm
  double gate_end_m = 0.01;
  double lambda = 0.01;           // Eq. 10
  double geo_loss_scale_m = 0.03;  // Cauchy, as in the alignment
  double hand_loss_scale_m = 0.05;  // keypoints are noisy and the grip drifts
  int lm_iterations = 10;
  bool point_to_plane = false;  // see align/correspondence.hpp
  // Revolute joints, when the frames' images are given (see refine_joint):
  // a reference point pairs with frame f only where its moved normal faces the
  // camera (ray . n <= facing_dot, the segmentation's grazing limit) and its
  // pixel has a depth and is not under the person. It then gives its projective
  // pair (the depth measured at its pixel, point-to-plane on its moved normal,
  // kept within the gate on either side: a one-sided cut inside the gate would
  // bias it) and, unless its place is hidden behind something nearer by more
  // than occlusion_m, its nearest neighbour.
  double facing_dot = -0.25;
  double occlusion_m = 0.03;
  // Prismatic joints without the hand term (lambda = 0): the geometric pairs
  // come from the reference's segmented faces alone, and a face measures the
  // direction only across d along its normal. A drawer's front (normal along
  // d) measures neither axis across d: noise and the edges' few pairs then
  // turned directions the alignment had within 1 degree (it saw the drawer's
  // sides) by 5-10 degrees. An axis across d on which the segmented points'
  // mean squared normal component is below weak_direction_information is held
  // (weak_direction_pairs); a sliding door's face still measures the axis
  // along its normal.
  double weak_direction_information = 0.1;
  double weak_direction_weight = 1.0;  // per frame and held axis; a point's pair weighs 1/n
  // Where a held axis is held: when the segmented faces' normal (see
  // face_normal_trim_dot) is within acos(face_normal_min_dot) of d, the part
  // is a face pushed along its own normal (a drawer's front) and the held axes
  // take that normal's components; otherwise the estimate's. Why: the
  // estimate's components across d are what the alignment made of the edges
  // and the few side points, and on the catalog's drawers they were 1-7 deg
  // off on takes 0 and 3000 whatever the alignment was given (with the true
  // part masks as its only queries: 1-15 deg), while the front's normal,
  // measured by its hundreds of points, was within 1 deg. A sliding door's
  // normal is across d (80-86 deg): its axis stays held where the estimate had it.
  // Where the alignment is left alone (face_normal_max_view_dot): where the
  // camera sees the face along its normal (|ray . face normal| above it, the
  // ray from the camera to the segmented points' centroid). Why: the depth's
  // errors (noise, the edges' mixed pixels, the nearest noisy sample being
  // more often one nearer the camera) lie along the ray; seen head-on they move
  // the pairs along d, which the states take up, and the components across d
  // are the alignment's measurement; seen obliquely a share sin(ray, normal) of
  // them lies across d, and that is where the alignment's direction was biased.
  // This is a test of exposure to that bias, not of what the alignment
  // measured: measures of the latter did not separate the cases (ddir11
  // report: the refinement's cost at the face normal against the estimate,
  // the hand track's agreement, a free refinement's agreement with the
  // alignment). Measured ray-to-normal angles: the constructed flush drawer of
  // tests/pipeline (moving 5.7 deg off its front's normal, noise-free, which
  // the alignment gets within 1.4 deg) 0.2 deg; the catalog's drawers 11.3
  // (axial) to 47 deg (shallow_desk), takes 0 and 3000. 5 deg lies between.
  // Set face_normal_min_dot above 1 to switch the rule off.
  double face_normal_max_view_dot = 0.9962;  // cos 5 deg
  double face_normal_min_dot = 0.94;  // cos 20 deg
  // The faces' normal: the mean of the segmented points' normals (each turned
  // to d's side), then the mean of those within acos(face_normal_trim_dot) of
  // it (the edges' and corners' normals, tilted by the depth's mixed pixels,
  // left out: with them the drawers' fronts came out 1-4 deg off).
  double face_normal_trim_dot = 0.99;  // cos 8 deg
};

// The hand of one alignment frame (frame 0, the background, has none).
struct FrameHand {
  bool detected = false;
  std::array<Eigen::Vector3f, track::kHandKeypoints> keypoints_m{};
  std::array<float, track::kHandKeypoints> confidence{};  // 0 = not valid
};

// For a prismatic estimate: the pairs (loss group 0) that hold the direction
// on each axis across d that the segmented reference points (part_flags != 0)
// measure weakly (mean squared normal component along it < min_information):
// per frame f, a point-to-plane pair whose residual is s_f times the
// direction's component along that axis, zero at the given estimate, or at the
// points' face normal when that is within acos(face_normal_min_dot) of d and
// seen obliquely (see RefineSettings; min_information is weak_direction_information, the weight
// weak_direction_weight). Returns how many were written (none for a revolute
// estimate or weight <= 0).
size_t weak_direction_pairs(const cloud::FrameCloud& reference, Span<const uint8_t> part_flags,
                            const align::JointEstimate& estimate, const RefineSettings& settings,
                            Span<align::Correspondence> out);

// The normal of the segmented points' faces, turned to `side`: the mean of
// their normals turned to side, then the mean of those within
// acos(trim_dot) of it. `side` itself when no point has a normal.
Eigen::Vector3d face_normal(const cloud::FrameCloud& reference, Span<const uint8_t> part_flags,
                            const Eigen::Vector3d& side, double trim_dot);

// Appends the hand pairs (loss group 1) to out; returns how many.
size_t hand_pairs(Span<const FrameHand> hands, double lambda, Span<align::Correspondence> out);

// frames[0] is the reference cloud whose points with part_flags[k] != 0 are
// the segmentation. Refines the estimate in place; pair_buffer bounds the pairs.
//
// views (a camera and one depth image per frame, views.images[0] unused): for a
// revolute joint, the checks and projective pairs of RefineSettings. Why: the
// axis of a thin flat part (a door, a lid) is seen only weakly along the part's
// own normal (a shift d there moves the part's face by d (1 - cos m)), so small
// biases of the nearest-neighbour pairs move it by centimetres: reference points
// whose surface has turned away from the camera pair with the part's other face
// a panel thickness away, hidden ones pair with the hand or the handle in front
// of them, and on a face seen at a grazing angle the nearest noisy sample is
// more often one displaced toward the camera. The projective pair has no such
// selection (the measured depth at the pixel is unbiased). Prismatic joints keep
// the nearest-neighbour pairs alone: their faces often slide in their own plane,
// which only the edges' nearest neighbours see (measured on the catalog, the
// projective pairs make the sliding door's and the drawers' results worse).
// parallel: the platform's parallel-for for the geometric pairs' search (none:
// serial); the pairs, and so the estimate, are the same either way.
align::IcpReport refine_joint(Span<const cloud::FrameCloud* const> frames, Span<const uint8_t> part_flags,
                              Span<const FrameHand> hands, const RefineSettings& settings,
                              align::JointEstimate& estimate, Span<align::Correspondence> pair_buffer,
                              const segment::Visibility& views = segment::Visibility{},
                              const ParallelFor& parallel = ParallelFor{});

}  // namespace artseg::refine
