// The viewing rays through which a frame can see a point of a box given in the
// reference frame (a cheap first test for the per-pixel mask loops: a pixel
// whose ray (x/z, y/z) lies outside the window cannot hold a point that, moved
// back to the reference, falls in the box).
//
// The box moved into the frame is convex; when all its corners are in front
// of the camera, every point of it projects (x/z, y/z) into the convex hull of
// the corners' projections, so into their bounding rectangle. The rectangle is
// grown by kBoxWindowMargin, far more than the float rounding of a pixel's
// point (micrometres at these depths), so the test never drops a pixel the
// exact test would take. Rays are normalized image coordinates (RayTable), so
// lens distortion does not enter.
#pragma once

#include <cstddef>

#include <Eigen/Core>

#include "cloud/ray_table.hpp"
#include "geometry/rigid_motion.hpp"
#include "segment/part_mask.hpp"

namespace artseg::segment {

// Normalized image units (about a third of a Kinect v2 pixel: fx ~ 365 px).
inline constexpr double kBoxWindowMargin = 1e-3;
// A corner nearer the camera plane than this (or behind it): no window.
inline constexpr double kBoxWindowMinDepthM = 0.05;

struct BoxWindow {
  bool everywhere = true;  // no restriction (a corner near or behind the camera, or no box)
  float x_low = 0.0f, x_high = 0.0f, y_low = 0.0f, y_high = 0.0f;
  bool contains(const Eigen::Vector2f& ray) const {
    return everywhere || (ray.x() >= x_low && ray.x() <= x_high && ray.y() >= y_low && ray.y() <= y_high);
  }
};

// Pixels [u_begin, u_end) x [v_begin, v_end).
struct PixelRect {
  int u_begin = 0, u_end = 0, v_begin = 0, v_end = 0;
};

// The rows and columns of a width x height image that hold a ray in the
// window: a pixel outside the rectangle has its ray outside the window (its
// row's or column's rays all are). The whole image when the window is
// everywhere, or the table has no bounds or is not of that size; an empty
// rectangle when no ray can be in it.
PixelRect window_rect(const BoxWindow& window, const cloud::RayTable& rays, int width, int height);

// The window of the convex hull of points_frame[0, count) (camera frame):
// the bounds of their x/z, y/z grown by kBoxWindowMargin; `everywhere` when
// count is 0 or a point is non-finite or nearer than kBoxWindowMinDepthM.
BoxWindow hull_window(const Vec3* points_frame, size_t count);

// The window of box_ref (reference frame) seen from the frame T_ref_frame
// maps into the reference (x_ref = T_ref_frame(x)); T_ref_frame is rigid (its
// rotation orthonormal: the frame's corners are found through its inverse).
// An empty box (low above high on an axis) gives `everywhere`.
BoxWindow box_window(const Box3f& box_ref, const geometry::RigidMotion& T_ref_frame);

// The window of the pixels whose points x have x + a * direction in
// box_frame (a camera-frame box) for some a in [0, reach_m]: the hull of the
// box's corners and of the corners moved by -reach_m * direction (a swept box
// is convex).
BoxWindow swept_box_window(const Box3f& box_frame, const Vec3& direction, double reach_m);

}  // namespace artseg::segment
