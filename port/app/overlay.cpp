#include "app/overlay.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

#include <opencv2/imgproc.hpp>

namespace artseg::app {
namespace {

constexpr double kMinDepthForProjection_m = 0.05;  // points nearer (or behind) are not drawn
constexpr int kAxisPolylineSamples = 64;           // the projected axis, curved by distortion
constexpr int kLineThickness_px = 2;
constexpr double kArrowTipFraction = 0.15;
constexpr int kHandNowRadius_px = 5;

cv::Scalar rgb_scalar(const std::array<uint8_t, 3>& rgb) { return cv::Scalar(rgb[0], rgb[1], rgb[2]); }

cv::Point to_point(const Vec2& px) {
  return cv::Point(static_cast<int>(std::lround(px.x())), static_cast<int>(std::lround(px.y())));
}

// Pixel of a camera-frame point, if it is in front of the camera and its
// pixel is within a generous box around the image (OpenCV clips the lines).
std::optional<cv::Point> projected(const geometry::PinholeCamera& camera, const Vec3& p_m) {
  if (!(p_m.z() > kMinDepthForProjection_m)) return std::nullopt;
  const Vec2 px = camera.project(p_m);
  const double limit = 4.0 * std::max(camera.width, camera.height);
  if (!std::isfinite(px.x()) || !std::isfinite(px.y()) || std::abs(px.x()) > limit || std::abs(px.y()) > limit) {
    return std::nullopt;
  }
  return to_point(px);
}

void draw_axis(cv::Mat& image, const OverlayInputs& in) {
  const std::vector<Vec3> points = masked_points(*in.camera, in.depth_unit_m, *in.depth, *in.mask);
  const std::optional<AxisSegment> segment = axis_segment(*in.joint, points, in.range);
  if (!segment) return;
  const cv::Scalar colour = rgb_scalar(kAxisLineRgb);
  if (in.joint->type == geometry::JointType::kPrismatic) {
    const std::optional<cv::Point> from = projected(*in.camera, segment->from_m);
    const std::optional<cv::Point> to = projected(*in.camera, segment->to_m);
    if (from && to) cv::arrowedLine(image, *from, *to, colour, kLineThickness_px, cv::LINE_8, 0, kArrowTipFraction);
    return;
  }
  std::optional<cv::Point> previous;
  for (int k = 0; k < kAxisPolylineSamples; ++k) {
    const double t = static_cast<double>(k) / (kAxisPolylineSamples - 1);
    const std::optional<cv::Point> now = projected(*in.camera, segment->from_m + t * (segment->to_m - segment->from_m));
    if (previous && now) cv::line(image, *previous, *now, colour, kLineThickness_px, cv::LINE_8);
    previous = now;
  }
}

void draw_hand_track(cv::Mat& image, const OverlayInputs& in) {
  const auto& track = *in.hand_track_px;
  std::optional<cv::Point> previous;
  for (const auto& entry : track) {
    if (!entry) continue;  // a frame without a detection: the track skips it
    const cv::Point now = to_point(Vec2((*entry)[0], (*entry)[1]));
    if (previous) cv::line(image, *previous, now, rgb_scalar(kTrackRgb), 1, cv::LINE_8);
    previous = now;
  }
  if (in.position < track.size() && track[in.position]) {
    const auto& now = *track[in.position];
    cv::circle(image, to_point(Vec2(now[0], now[1])), kHandNowRadius_px, rgb_scalar(kHandNowRgb), kLineThickness_px,
               cv::LINE_8);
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
  cv::Mat image(picture.height, picture.width, CV_8UC3, picture.rgb.data());  // RGB order, shares the buffer
  draw_hand_track(image, in);
  draw_axis(image, in);
  if (!in.caption.empty()) {
    cv::putText(image, in.caption, cv::Point(8, 20), cv::FONT_HERSHEY_SIMPLEX, 0.5, rgb_scalar(kCaptionRgb), 1,
                cv::LINE_8);
  }
  return picture;
}

}  // namespace artseg::app
