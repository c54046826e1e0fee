// What the used frames saw, for the segmentation's per-frame tests (ALGORITHM.md
// stage 5): each frame's depth image and person mask, where a point falls in
// them, and the motions from the reference into each frame.
#pragma once

#include <array>
#include <cstdint>

#include <Eigen/Core>

#include "align/joint_estimate.hpp"
#include "cloud/image_view.hpp"
#include "cloud/point_pixel.hpp"
#include "geometry/camera.hpp"
#include "util/span.hpp"

namespace artseg::segment {

// What a used frame saw: its depth image and its person mask (one bit per
// pixel, row-major, v * width + u; empty = none).
struct FrameImage {
  cloud::DepthView depth;
  Span<const uint8_t> person_bits;

  bool person_at(size_t pixel_index) const {
    if (person_bits.empty()) return false;
    return ((static_cast<unsigned>(person_bits[pixel_index / 8]) >> (pixel_index % 8)) & 1u) != 0;
  }
};

// With a camera and one image per frame (images[0], the reference, unused),
// the segmentation's tests look at what each frame saw; without them every
// frame counts as having seen everything.
struct Visibility {
  const geometry::PinholeCamera* camera = nullptr;
  Span<const FrameImage> images;
};

// The pixel (nearest to the projection) of camera-frame point p in `image`.
using ImagePixel = cloud::PointPixel;

// False when p is not in front of the camera or falls outside the image.
inline bool pixel_of(const geometry::PinholeCamera& camera, const FrameImage& image, const Eigen::Vector3f& p,
                     ImagePixel& out) {
  return cloud::pixel_of_point(camera, image.depth, p, out);
}

// The depth `image` measured at p's pixel: false outside the image, under the
// person, or where the pixel has no measurement.
inline bool measured_depth_at(const geometry::PinholeCamera& camera, const FrameImage& image, const Eigen::Vector3f& p,
                              ImagePixel& pixel, double& depth_m) {
  if (!pixel_of(camera, image, p, pixel) || image.person_at(pixel.index)) return false;
  return cloud::measured_depth_at_pixel(image.depth, pixel, depth_m);
}

// The motions from the reference (alignment frame 0) into each used frame.
struct FrameMotions {
  std::array<Eigen::Matrix3f, align::kMaxAlignFrames> rotation;
  std::array<Eigen::Vector3f, align::kMaxAlignFrames> translation;

  // Frames 1 .. frame_count - 1 (at most kMaxAlignFrames - 1).
  FrameMotions(const align::JointEstimate& estimate, int frame_count) {
    for (int f = 1; f < frame_count && f < align::kMaxAlignFrames; ++f) {
      const auto motion = estimate.motion_b_from_a(0, f);
      rotation[static_cast<size_t>(f)] = motion.rotation.cast<float>();
      translation[static_cast<size_t>(f)] = motion.translation.cast<float>();
    }
  }
  Eigen::Vector3f moved(size_t f, const Eigen::Vector3f& p) const { return rotation[f] * p + translation[f]; }
};

}  // namespace artseg::segment
