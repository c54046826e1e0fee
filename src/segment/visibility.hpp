// What the used frames saw, for the segmentation's per-frame tests (ALGORITHM.md
// stage 5): each frame's depth image and person mask, where a point falls in
// them, and the motions from the reference into each frame.
#pragma once

#include <array>
#include <cmath>
#include <cstdint>

#include <Eigen/Core>

#include "align/joint_estimate.hpp"
#include "cloud/image_view.hpp"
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
struct ImagePixel {
  int u = 0, v = 0;
  size_t index = 0;  // v * width + u
};

// False when p is not in front of the camera or falls outside the image.
inline bool pixel_of(const geometry::PinholeCamera& camera, const FrameImage& image, const Eigen::Vector3f& p,
                     ImagePixel& out) {
  if (!(p.z() > 0.0f)) return false;
  const Eigen::Vector2d px = camera.project(p.cast<double>());
  const double u = std::floor(px.x() + 0.5), v = std::floor(px.y() + 0.5);
  if (!(u >= 0.0 && v >= 0.0 && u < image.depth.width && v < image.depth.height)) return false;
  out.u = static_cast<int>(u);
  out.v = static_cast<int>(v);
  out.index = static_cast<size_t>(out.v) * static_cast<size_t>(image.depth.width) + static_cast<size_t>(out.u);
  return true;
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
