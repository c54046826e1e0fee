// The pictures of `artseg estimate --overlay DIR`: a few frames with the part
// mask tinted, the joint axis projected with the camera intrinsics (revolute:
// the axis line; prismatic: an arrow from the part's centroid along the
// opening direction) and the hand track (keypoint centroid per frame) drawn.
//
// Colours are chosen so a picture can be read back: the base is the frame's
// colour image or, without one, its depth as grey (R = G = B); part pixels are
// the base blended half-way to kTintRgb (magenta); lines and the caption use
// colours that are neither grey nor magenta.
#pragma once

#include <array>
#include <cstdint>
#include <optional>
#include <string>
#include <vector>

#include "app/part_geometry.hpp"
#include "io/recording.hpp"

namespace artseg::app {

inline constexpr std::array<uint8_t, 3> kTintRgb = {255, 0, 255};
inline constexpr std::array<uint8_t, 3> kAxisLineRgb = {255, 255, 0};
inline constexpr std::array<uint8_t, 3> kTrackRgb = {0, 255, 255};
inline constexpr std::array<uint8_t, 3> kHandNowRgb = {0, 255, 0};
inline constexpr std::array<uint8_t, 3> kCaptionRgb = {255, 255, 0};
// Grey levels of the depth picture: nearest depth brightest; no depth black.
inline constexpr int kGreyNear = 230;
inline constexpr int kGreyFar = 40;
inline constexpr size_t kOverlayFrames = 5;

// Positions (into the frame list) of the pictured frames: first, quarter,
// middle, three quarters, last; fewer when there are fewer frames. Increasing.
std::vector<size_t> overlay_positions(size_t frame_count);

// The base picture: the colour image, or the depth as grey (kGreyNear at the
// frame's nearest depth .. kGreyFar at its farthest; 0 where no depth).
io::ColorImage base_picture(const io::DepthImage& depth, const io::ColorImage* color);

struct OverlayInputs {
  const geometry::PinholeCamera* camera = nullptr;
  double depth_unit_m = 0.001;
  const io::DepthImage* depth = nullptr;
  const io::ColorImage* color = nullptr;  // may be null
  const io::MaskImage* mask = nullptr;    // the part mask of this frame
  const geometry::Joint* joint = nullptr;
  std::array<double, 2> range{};          // the states' range
  // The hand track: the keypoint centroid (pixels) of every frame, nullopt
  // where the hand was not detected, and which entry is this frame.
  const std::vector<std::optional<std::array<double, 2>>>* hand_track_px = nullptr;
  size_t position = 0;
  std::string caption;  // e.g. "frame 000012  state 0.231 rad"
};

io::ColorImage draw_overlay(const OverlayInputs& in);

}  // namespace artseg::app
