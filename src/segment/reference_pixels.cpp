#include "segment/reference_pixels.hpp"

#include <algorithm>
#include <cmath>

#include "cloud/depth_noise.hpp"
#include "cloud/point_pixel.hpp"

namespace artseg::segment {

namespace {

double agreement_m(const cloud::LabelSettings& range, double depth_m) {
  return cloud::static_threshold_m(depth_m, range.static_min_threshold_m, range.static_sigma_factor);
}

// Whether `image` measured a depth within the static threshold of p's at p's
// pixel; false outside the image, under the person or without a measurement.
bool measured_at(const geometry::PinholeCamera& camera, const FrameImage& image, const cloud::LabelSettings& range,
                 const Eigen::Vector3f& p) {
  ImagePixel pixel;
  double depth_m = 0.0;
  if (!measured_depth_at(camera, image, p, pixel, depth_m)) return false;
  return std::abs(depth_m - static_cast<double>(p.z())) <= agreement_m(range, static_cast<double>(p.z()));
}

// The frames' evidence on the reference pixel's point x: > 0 moved with the part, < 0 stayed.
// A frame says moved only where the reference had no surface at the moved
// point (a floor under a door's swing maps into itself).
int motion_evidence(const Eigen::Vector3f& x, const FrameImage& reference_image, const align::JointEstimate& joint,
                    const FrameMotions& motions, const Visibility& visibility, const cloud::LabelSettings& range,
                    double min_state, double min_move_agreements) {
  int evidence = 0;
  const auto frames = std::min(static_cast<size_t>(joint.frame_count), visibility.images.size());
  for (size_t f = 1; f < frames; ++f) {
    if (std::abs(joint.states_m_or_rad[f]) < min_state) continue;
    // A point moved by too little stays where it was: the frame cannot tell
    // (PartMaskSettings::min_move_agreements).
    const Eigen::Vector3f x_f = motions.moved(f, x);
    if ((x_f - x).norm() <= min_move_agreements * agreement_m(range, static_cast<double>(x.z()))) continue;
    const FrameImage& image = visibility.images[f];
    const bool stayed = measured_at(*visibility.camera, image, range, x);
    const bool landed = measured_at(*visibility.camera, image, range, x_f);
    if (landed == stayed) continue;  // both (a surface moving within itself) or neither
    if (stayed) {
      --evidence;
    } else if (!measured_at(*visibility.camera, reference_image, range, x_f)) {
      ++evidence;
    }
  }
  return evidence;
}

}  // namespace

size_t reference_part_pixels(const cloud::DepthView& depth, const cloud::RayTable& rays,
                             const cloud::LabelSettings& range, const cloud::FrameCloud& reference,
                             Span<const uint8_t> part_flags, const Box3f& part_box, float tau_m,
                             const PartMaskSettings& settings, const align::JointEstimate& joint,
                             const Visibility& visibility, double min_state, Span<uint8_t> part_out,
                             Span<uint8_t> judged_out) {
  const auto vote_radius_m = static_cast<float>(settings.vote_radius_factor * static_cast<double>(reference.voxel_m));
  const FrameMotions motions(joint, std::min(joint.frame_count, align::kMaxAlignFrames));
  const FrameImage reference_image{depth, {}};
  size_t count = 0;
  std::fill(part_out.begin(), part_out.end(), uint8_t{0});
  std::fill(judged_out.begin(), judged_out.end(), uint8_t{0});
  // Off: part_mask does not read them (the voxels alone).
  if (!settings.reference_pixels) return 0;
  const size_t bytes = part_bit_bytes(static_cast<size_t>(depth.width) * static_cast<size_t>(depth.height));
  if (part_out.size() < bytes || judged_out.size() < bytes) return 0;
  for (int v = 0; v < depth.height; ++v) {
    for (int u = 0; u < depth.width; ++u) {
      const size_t pixel = static_cast<size_t>(v) * static_cast<size_t>(depth.width) + static_cast<size_t>(u);
      const float z = cloud::depth_or_zero_m(depth.at(u, v), depth.unit_m, range);
      if (z <= 0.0f) continue;
      const Eigen::Vector3f x = rays.point(pixel, z);
      if (!part_box.contains(x)) continue;
      const cloud::Neighbor nearest = reference.tree.nearest(x, tau_m);
      if (!nearest.found()) continue;
      judged_out[pixel / 8] = static_cast<uint8_t>(judged_out[pixel / 8] | (1u << (pixel % 8)));
      const int evidence = visibility.camera != nullptr
                               ? motion_evidence(x, reference_image, joint, motions, visibility, range, min_state,
                                                 settings.min_move_agreements)
                               : 0;
      const bool part = evidence != 0 ? evidence > 0 : on_part(reference, part_flags, x, nearest, vote_radius_m);
      if (!part) continue;
      part_out[pixel / 8] = static_cast<uint8_t>(part_out[pixel / 8] | (1u << (pixel % 8)));
      ++count;
    }
  }
  return count;
}

PixelVerdict reference_verdict(const ReferencePixels& pixels, const cloud::LabelSettings& range,
                               const Eigen::Vector3f& x_ref) {
  if (pixels.camera == nullptr) return PixelVerdict::kUnknown;
  cloud::PointPixel pixel;
  if (!cloud::pixel_of_point(*pixels.camera, pixels.depth, x_ref, pixel)) return PixelVerdict::kUnknown;
  const float z = cloud::depth_or_zero_m(pixels.depth.at(pixel.u, pixel.v), pixels.depth.unit_m, range);
  if (z <= 0.0f) return PixelVerdict::kUnknown;
  if (std::abs(static_cast<double>(z - x_ref.z())) > agreement_m(range, static_cast<double>(z))) {
    return PixelVerdict::kUnknown;
  }
  if (part_bit(pixels.part, pixel.index)) return PixelVerdict::kPart;
  return part_bit(pixels.judged, pixel.index) ? PixelVerdict::kOther : PixelVerdict::kUnknown;
}

}  // namespace artseg::segment
