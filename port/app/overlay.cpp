#include "app/overlay.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

#include "app/raster.hpp"

namespace artseg::app {
namespace {

constexpr double kMinDepthForProjection_m = 0.05;  // points nearer (or behind) are not drawn
constexpr int kAxisPolylineSamples = 64;           // the projected axis, curved by distortion
constexpr int kLineThickness_px = 2;
constexpr double kArrowTipFraction = 0.15;
constexpr int kHandNowRadius_px = 5;
constexpr int kTrackThickness_px = 1;
// The caption: the left end of its baseline, and its font pixels 2 x 2 (the
// 5x9 glyphs (7 rows above the baseline) at scale 1 are too small to read on a 512-pixel-wide picture).
constexpr PixelPoint kCaptionBaselineLeft = {8, 20};
constexpr int kCaptionScale = 2;
// A point whose pixel coordinate exceeds this many times the picture's larger
// side is not drawn (nor a line to it): it keeps the raster's coordinates
// finite and small, and the raster clips the rest.
constexpr double kDrawableReach = 4.0;

// The nearest pixel centre of a point, if the point is finite and within reach.
std::optional<PixelPoint> drawable_pixel(const Vec2& px, int width, int height) {
  const double limit = std::min(kDrawableReach * std::max(width, height), static_cast<double>(kCoordinateLimit_px));
  if (!std::isfinite(px.x()) || !std::isfinite(px.y()) || std::abs(px.x()) > limit || std::abs(px.y()) > limit) {
    return std::nullopt;
  }
  return PixelPoint{static_cast<int>(std::lround(px.x())), static_cast<int>(std::lround(px.y()))};
}

// Pixel of a camera-frame point, if it is in front of the camera and its
// pixel is within reach of the picture (the raster clips the lines).
std::optional<PixelPoint> projected(const geometry::PinholeCamera& camera, const Vec3& p_m) {
  if (!(p_m.z() > kMinDepthForProjection_m)) return std::nullopt;
  return drawable_pixel(camera.project(p_m), camera.width, camera.height);
}

void draw_axis(io::ColorImage& image, const OverlayInputs& in) {
  const std::vector<Vec3> points = masked_points(*in.camera, in.depth_unit_m, *in.depth, *in.mask);
  const std::optional<AxisSegment> segment = axis_segment(*in.joint, points, in.range);
  if (!segment) return;
  if (in.joint->type == geometry::JointType::kPrismatic) {
    const std::optional<PixelPoint> from = projected(*in.camera, segment->from_m);
    const std::optional<PixelPoint> to = projected(*in.camera, segment->to_m);
    if (from && to) draw_arrowed_line(image, *from, *to, kLineThickness_px, kArrowTipFraction, kAxisLineRgb);
    return;
  }
  std::optional<PixelPoint> previous;
  for (int k = 0; k < kAxisPolylineSamples; ++k) {
    const double t = static_cast<double>(k) / (kAxisPolylineSamples - 1);
    const Vec3 point_m = segment->from_m + t * (segment->to_m - segment->from_m);
    const std::optional<PixelPoint> now = projected(*in.camera, point_m);
    if (previous && now) draw_line(image, *previous, *now, kLineThickness_px, kAxisLineRgb);
    previous = now;
  }
}

// A track entry's pixel: none for a frame without a detection or a centroid
// out of reach (the track skips both).
std::optional<PixelPoint> track_pixel(const std::optional<std::array<double, 2>>& entry, const io::ColorImage& image) {
  if (!entry) return std::nullopt;
  return drawable_pixel(Vec2((*entry)[0], (*entry)[1]), image.width, image.height);
}

void draw_hand_track(io::ColorImage& image, const OverlayInputs& in) {
  const auto& track = *in.hand_track_px;
  std::optional<PixelPoint> previous;
  for (const auto& entry : track) {
    const std::optional<PixelPoint> now = track_pixel(entry, image);
    if (!now) continue;
    if (previous) draw_line(image, *previous, *now, kTrackThickness_px, kTrackRgb);
    previous = now;
  }
  if (in.position >= track.size()) return;
  if (const std::optional<PixelPoint> now = track_pixel(track[in.position], image)) {
    draw_circle(image, *now, kHandNowRadius_px, kLineThickness_px, kHandNowRgb);
  }
}

}  // namespace

std::vector<size_t> overlay_positions(size_t frame_count) {
  std::vector<size_t> positions;
  if (frame_count == 0) return positions;
  for (size_t k = 0; k < kOverlayFrames; ++k) {
    const size_t position = k * (frame_count - 1) / (kOverlayFrames - 1);
    if (positions.empty() || positions.back() != position) positions.push_back(position);
  }
  return positions;
}

io::ColorImage base_picture(const io::DepthImage& depth, const io::ColorImage* color) {
  if (color != nullptr) return *color;
  uint16_t near = std::numeric_limits<uint16_t>::max();
  uint16_t far = 0;
  for (uint16_t count : depth.counts) {
    if (count == 0) continue;
    near = std::min(near, count);
    far = std::max(far, count);
  }
  io::ColorImage picture{depth.width, depth.height, std::vector<uint8_t>(3 * depth.counts.size(), 0)};
  const double span = far > near ? static_cast<double>(far - near) : 1.0;
  for (size_t k = 0; k < depth.counts.size(); ++k) {
    if (depth.counts[k] == 0) continue;
    const double t = (depth.counts[k] - near) / span;  // 0 nearest .. 1 farthest
    const auto grey = static_cast<uint8_t>(std::lround(kGreyNear + t * (kGreyFar - kGreyNear)));
    picture.rgb[3 * k] = picture.rgb[3 * k + 1] = picture.rgb[3 * k + 2] = grey;
  }
  return picture;
}

io::ColorImage draw_overlay(const OverlayInputs& in) {
  io::ColorImage picture = base_picture(*in.depth, in.color);
  for (size_t k = 0; k < in.mask->values.size(); ++k) {
    if (in.mask->values[k] == 0) continue;
    for (size_t c = 0; c < 3; ++c) {
      picture.rgb[3 * k + c] = static_cast<uint8_t>((picture.rgb[3 * k + c] + kTintRgb[c]) / 2);
    }
  }
  draw_hand_track(picture, in);
  draw_axis(picture, in);
  draw_text(picture, kCaptionBaselineLeft, in.caption, kCaptionScale, kCaptionRgb);
  return picture;
}

}  // namespace artseg::app
