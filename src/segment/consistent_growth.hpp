// Growing a turning part over its surface that the motion maps onto itself
// (ALGORITHM.md stage 5): a swivel seat turns in place about its vertical
// axis, so its top stays where it was, its pixels stay static and its points,
// moved into a frame, land on the unchanged (static-labelled) seat: the
// candidate test, which does not count landing on the static scene, never
// takes them, and only the back rest and the handle are segmented.
//
// Taken: a reference point connected to the part (within the clustering
// tolerance) that the estimated motion T(J, m_f) maps onto the measured
// surface of the used frames: in at least min_landed_frames frames the moved
// point is within the static threshold of the depth along its ray, on a
// surface of a consistent normal, and in (almost) no frame does the frame see
// through where it should be. Only frames that moved the point at least
// min_shift_m judge (a point near the axis lands on itself whatever it is);
// one that no frame moved that far (the middle of the seat) is taken from a
// part neighbour whose normal agrees with its own. A point the frames judge
// is taken across a gap too, up to gap_m from the part (a chair's armrests);
// one at the axis, or one the frames moved but did not see, only from a
// connected neighbour.
//
// Where it stops: the static scene that is not a surface of revolution about
// the axis (a chair's legs, a door's frame and wall) moves off itself and is
// seen through; the floor and a rug are invariant but reached only through the
// legs. A coaxial column (the gas cylinder) is invariant too: a point whose
// normal points away from the axis within column_max_radius_m of it is not
// taken, and nothing is taken farther along the axis than max_axial_m beyond
// the part. Of the revolute joints only parts that turn about an axis away
// from them (a hinged panel only by its rim: see hinged_rim).
//
// A sliding part (prismatic_faces): the segmentation leaves a drawer front's
// rim out (its voxels mix the front and the cabinet face) and the front beside
// the hand (near the person mask its points never gather the candidate
// frames). Moved by T(J, m_f) they land on the pulled front in the frames;
// the cabinet face around it, moved the same way, stands in front of the
// furniture, where the frames see through it. Only points whose normal faces
// the motion judge (|n . t| >= prismatic_facing_dot): a surface along the
// motion (a desk's top over its drawer, the face beside a sliding door)
// lands on itself whatever it is. Connected points only, and only those the
// frames judge consistent (none that no frame saw: the cabinet face hidden
// by the hand continues the front's plane); the growth goes on from them.
#pragma once

#include <cstdint>

#include "align/joint_estimate.hpp"
#include "cloud/frame_cloud.hpp"
#include "cloud/labels.hpp"
#include "segment/clustering.hpp"
#include "segment/visibility.hpp"
#include "util/span.hpp"

namespace artseg::segment {

struct ConsistentGrowSettings {
  bool enabled = true;
  // A frame judges a point only when the motion took the point at least this far.
  double min_shift_m = 0.03;
  // The moved point is on the frame's surface when some pixel within search_px
  // of its own has a depth within the static threshold (labels: max(2 cm,
  // 3 sigma_z)) of it; seen through when its own pixel is farther than that
  // and none is.
  int search_px = 2;
  // Looser than the candidate test's 0.92: it only tells a different surface
  // (a leg landing on the floor, 90 degrees off) from the same one, and the
  // Kinect scenes' voxel normals scatter by 30-45 degrees on the seat (0.92
  // took nothing of swivel_chair_kinect's seat).
  double normal_agree_dot = 0.5;  // 60 degrees
  double grazing_dot = -0.25;      // as the candidate test: a frame seeing the moved point edge-on does not judge
  int min_landed_frames = 2;
  // At most this fraction of the judging frames may see through it (depth
  // jitter at the part's outline).
  double max_missed_fraction = 0.2;
  // The coaxial column: a point within this distance of the axis whose normal
  // is within ~60 degrees of the direction away from it (|n . r| >= column_dot).
  double column_max_radius_m = 0.06;
  double column_dot = 0.5;
  double max_axial_m = 0.15;  // along the axis, at most this beyond the part's extent
  // A hinged part (a door, a lid, an oven door: at least this fraction of its
  // points within hinge_radius_m of the axis) is grown by one ring at most (hinged_rim): the band along its
  // axis is grow_along_axis's, and the planes across its axis (the floor under
  // a door, a cabinet's top) are invariant under its motion. A turning part
  // sits around its axis, away from it (the catalog: the chairs' segmented back
  // rest and handle 18 cm or more; doors, lids, fridge and ovens 5-10% of their
  // points within 5 cm).
  double hinge_radius_m = 0.05;
  double hinged_min_fraction = 0.01;
  // A hinged part gets its rim only: the reference points connected to it
  // (within the clustering tolerance, no gap) that the frames judge
  // consistent, one ring, not grown on from there (the segmentation leaves a
  // lid's outline out: its voxels mix the lid and the box's face, and the
  // candidate test's normals fail there). The catalog (take0 / take1000):
  // door_far_above 0.879 / 0.887 -> 0.903 / 0.906, lid_chest_above 0.866 /
  // 0.869 -> 0.877 / 0.886, lid_toybox 0.883 / 0.882 -> 0.889 / 0.892, fridge
  // 0.949 / 0.954 -> 0.961 / 0.962, oven_door_oblique 0.793 / 0.833 -> 0.813 /
  // 0.840; door_right_hinge 0.930 / 0.927 -> 0.929 / 0.933; joints unchanged.
  bool hinged_rim = true;
  // A point the frames judge consistent is taken across a gap up to this wide
  // from the part (beyond the clustering tolerance): a chair's armrests sit on
  // posts 3 cm thick that the 1.5 cm voxels do not join to the seat, 8 cm from
  // the back rest. 0 (or below the tolerance): connected points only. The
  // catalog (take0 / take1000): swivel_chair_above 0.851 / 0.848 -> 0.919 /
  // 0.919, swivel_chair_kinect 0.789 / 0.790 -> 0.797 / 0.817,
  // oven_door_oblique 0.329 / 0.264 -> 0.326 / 0.262 (its axis, 7-12 cm off,
  // fails the hinged test), the other scenes unchanged (hinged: not grown).
  double gap_m = 0.10;
  // A point the frames moved but did not see (fewer than min_landed_frames
  // landed, none missed: a seat's side that the turn takes away from the
  // camera, seen in the reference only) is taken like one at the axis: from a
  // connected part neighbour whose normal agrees with its own.
  bool continue_unjudged = true;
  // Prismatic joints too (the header's last part): the faces facing the
  // motion within acos(prismatic_facing_dot) (45 degrees) of it.
  bool prismatic_faces = true;
  double prismatic_facing_dot = 0.7;
  // ... landed only where the moved point's own pixel is on the surface; one
  // only within search_px of it votes neither way (the outline): the cabinet
  // face beside a pulled front, moved with it, lands in the air next to the
  // front's edge. The unit test's flush drawer: 252 face points taken
  // without it (search_px 2), 74 with it, all within a pixel of the front's
  // outline. The catalog (IoU axial / far_oblique / flush_face /
  // shallow_desk, take0; take1000): without it 0.889 / 0.773 / 0.623 / 0.564;
  // 0.881 / 0.768 / 0.640 / 0.563, with it 0.883 / 0.761 / 0.619 / 0.547;
  // 0.882 / 0.766 / 0.636 / 0.557: kept for fewer false pixels of the static
  // face (flush_face frame 0: 155 -> 138; before the growth 39). Judged at
  // the own pixel alone (missed where it is not, by jitter), take0: 0.835 /
  // 0.645 / 0.592 / 0.516.
  bool prismatic_own_pixel = true;
};

// Adds to `flags` (1 = part) the reference points (frames[0]) connected to
// the part whose motion is consistent with it; returns how many were added.
// frames/estimate/visibility as for find_candidates (visibility.camera must be
// set: without images nothing is added). Frames whose state is within
// min_motion of 0 do not judge. scratch.queue holds one entry per reference
// point; scratch.cluster_of is the per-point decision cache. No allocation.
size_t grow_consistent_with_motion(Span<const cloud::FrameCloud* const> frames, const align::JointEstimate& estimate,
                                   const Visibility& visibility, const cloud::LabelSettings& labels,
                                   const ClusterSettings& clusters, const ConsistentGrowSettings& settings,
                                   double min_motion, ClusterScratch scratch, Span<uint8_t> flags);

}  // namespace artseg::segment
