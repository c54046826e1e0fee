#include "cloud/labels.hpp"

#include <algorithm>
#include <cmath>

#include "cloud/depth_noise.hpp"

namespace artseg::cloud {

void dilate_mask(const MaskView& mask, int radius_px, Span<uint8_t> temp, Span<uint8_t> out) {
  const int w = mask.width;
  const int h = mask.height;
  const auto at = [w](int u, int v) { return static_cast<size_t>(v) * static_cast<size_t>(w) + static_cast<size_t>(u); };
  // Rows: a running count of set pixels in the window [u - r, u + r].
  for (int v = 0; v < h; ++v) {
    int count = 0;
    for (int u = 0; u < std::min(radius_px, w); ++u) count += mask.at(u, v) ? 1 : 0;
    for (int u = 0; u < w; ++u) {
      if (u + radius_px < w && mask.at(u + radius_px, v)) ++count;
      if (u - radius_px - 1 >= 0 && mask.at(u - radius_px - 1, v)) --count;
      temp[at(u, v)] = count > 0 ? 1 : 0;
    }
  }
  // Columns of the row result.
  for (int u = 0; u < w; ++u) {
    int count = 0;
    for (int v = 0; v < std::min(radius_px, h); ++v) count += temp[at(u, v)];
    for (int v = 0; v < h; ++v) {
      if (v + radius_px < h) count += temp[at(u, v + radius_px)];
      if (v - radius_px - 1 >= 0) count -= temp[at(u, v - radius_px - 1)];
      out[at(u, v)] = count > 0 ? 1 : 0;
    }
  }
}

namespace {

// True when some background pixel within the search window has a depth within
// threshold of z (the centre first: the common case costs one comparison).
bool matches_background(const DepthView& background, int u, int v, float z, double threshold,
                        const LabelSettings& settings) {
  const auto near = [&](int x, int y) {
    const float z_bg = depth_or_zero_m(background.at(x, y), background.unit_m, settings);
    return z_bg > 0.0f && std::abs(static_cast<double>(z - z_bg)) <= threshold;
  };
  if (near(u, v)) return true;
  const int r = settings.static_search_px;
  for (int y = std::max(0, v - r); y <= std::min(background.height - 1, v + r); ++y) {
    for (int x = std::max(0, u - r); x <= std::min(background.width - 1, u + r); ++x) {
      if (near(x, y)) return true;
    }
  }
  return false;
}

}  // namespace

void label_pixels(const DepthView& frame, const DepthView& background, const MaskView& person,
                  const LabelSettings& settings, Span<uint8_t> scratch,
                  Span<PixelLabel> labels_out) {
  const int w = frame.width;
  const int h = frame.height;
  const size_t pixels = static_cast<size_t>(w) * static_cast<size_t>(h);
  bool have_person = person.present();
  if (have_person) {
    Span<uint8_t> grown = scratch;
    // The dilation needs a second buffer: use the label storage as temp.
    Span<uint8_t> temp(reinterpret_cast<uint8_t*>(labels_out.data()), pixels);
    dilate_mask(person, std::max(0, settings.person_grow_px), temp, grown);
  }
  for (int v = 0; v < h; ++v) {
    for (int u = 0; u < w; ++u) {
      const size_t k = static_cast<size_t>(v) * static_cast<size_t>(w) + static_cast<size_t>(u);
      const float z = depth_or_zero_m(frame.at(u, v), frame.unit_m, settings);
      PixelLabel label = PixelLabel::kInvalid;
      if (z > 0.0f) {
        if (have_person && scratch[k] != 0) {
          label = PixelLabel::kPerson;
        } else {
          const double threshold =
              static_threshold_m(z, settings.static_min_threshold_m, settings.static_sigma_factor);
          label = matches_background(background, u, v, z, threshold, settings) ? PixelLabel::kStatic
                                                                               : PixelLabel::kDynamic;
        }
      }
      labels_out[k] = label;
    }
  }
}

}  // namespace artseg::cloud
