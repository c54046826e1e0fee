// Queries on a mixed depth pixel (a deviation from the paper): at a silhouette the
// sensor returns mixed ("flying") pixels, depths between the near and the far
// surface that lie on neither. They move with no rigid body. On a part seen
// almost edge-on (an oven door turning down under a camera above) they are a
// third of the part's queries' weight, and their pairs leave every state short
// (measured on oven_door_above, take 0, with the ground-truth part mask: after
// the all-pairs iterations the states are x0.79 of the truth with the queries
// within 4 px of the mask's outline, x1.03 without them; see
// IcpSchedule::depth_edge_jump_m).
#pragma once

#include <Eigen/Core>

#include <cstddef>
#include <cstdint>

#include "cloud/frame_cloud.hpp"
#include "cloud/image_view.hpp"
#include "geometry/camera.hpp"
#include "util/span.hpp"

namespace artseg::align {

// True when p (in the frame's own coordinates: a query, the mean of a voxel's
// points, which lies near the pixels it was measured at)
// falls on a pixel whose depth differs from every measured 4-neighbour's by
// more than jump_m (a pixel on neither side of a step, or a spike; the pixels
// on either side of a step keep a neighbour on their surface); false outside
// the image, where the pixel or all its neighbours have no depth, or when
// there is no image (camera == nullptr or depth.counts == nullptr).
bool mixed_depth_pixel(const geometry::PinholeCamera* camera, const cloud::DepthView& depth, const Eigen::Vector3f& p,
                   float jump_m);

// Keeps, in order, the queries[0, count) (indices into cloud.positions_m) that
// are not on a mixed depth pixel of the frame that measured them
// (mixed_depth_pixel with jump_m) and returns how many are kept. A query's own
// frame and position do not change during an alignment, so screening them
// once (the estimator does it when a frame is pushed; AlignFrame::
// screened_jump_m) gives the pairs that testing every query in every
// association gives.
size_t drop_mixed_depth_queries(const geometry::PinholeCamera* camera, const cloud::DepthView& depth,
                                const cloud::FrameCloud& cloud, Span<uint32_t> queries, size_t count, float jump_m);

}  // namespace artseg::align
