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
          const float z_bg = depth_or_zero_m(background.at(u, v), background.unit_m, settings);
          const double threshold =
              static_threshold_m(z, settings.static_min_threshold_m, settings.static_sigma_factor);
          label = (z_bg > 0.0f && std::abs(static_cast<double>(z - z_bg)) <= threshold)
                      ? PixelLabel::kStatic
                      : PixelLabel::kDynamic;
        }
      }
      labels_out[k] = label;
    }
  }
}

}  // namespace artseg::cloud
