#include "bench/plot.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>

#include <opencv2/imgcodecs.hpp>
#include <opencv2/imgproc.hpp>

#include "io/io_error.hpp"

namespace artseg::bench {
namespace {

constexpr int kPanelWidth = 520;
constexpr int kPanelHeight = 400;
constexpr int kLeft = 70, kRight = 20, kTop = 40, kBottom = 60;
constexpr double kFontScale = 0.45;
const cv::Scalar kInk(40, 40, 40);
const cv::Scalar kGrid(225, 225, 225);

cv::Scalar colour(int rgb) { return cv::Scalar(rgb & 0xff, (rgb >> 8) & 0xff, (rgb >> 16) & 0xff); }

std::string format_tick(double value) {
  char text[32];
  if (std::abs(value) >= 100 || value == std::floor(value)) {
    std::snprintf(text, sizeof text, "%.0f", value);
  } else {
    std::snprintf(text, sizeof text, "%.2g", value);
  }
  return text;
}

// A "nice" tick step (1, 2 or 5 times a power of ten) for about `target` ticks.
double nice_step(double span, int target) {
  const double raw = span / target;
  const double power = std::pow(10.0, std::floor(std::log10(raw)));
  for (double m : {1.0, 2.0, 5.0, 10.0}) {
    if (m * power >= raw) return m * power;
  }
  return 10.0 * power;
}

void put_text(cv::Mat& image, const std::string& text, cv::Point at, bool centred = false) {
  int baseline = 0;
  const cv::Size size = cv::getTextSize(text, cv::FONT_HERSHEY_SIMPLEX, kFontScale, 1, &baseline);
  if (centred) at.x -= size.width / 2;
  cv::putText(image, text, at, cv::FONT_HERSHEY_SIMPLEX, kFontScale, kInk, 1, cv::LINE_AA);
}

void draw_panel(cv::Mat& image, const Panel& panel, int origin_x) {
  const auto tx = [&](double x) { return panel.log_x ? std::log10(x) : x; };
  double x_lo = 1e300, x_hi = -1e300, y_hi = 0.0;
  for (const Series& s : panel.series) {
    for (size_t k = 0; k < s.x.size(); ++k) {
      x_lo = std::min(x_lo, tx(s.x[k]));
      x_hi = std::max(x_hi, tx(s.x[k]));
      y_hi = std::max(y_hi, s.y[k]);
    }
  }
  if (x_lo > x_hi) return;
  if (x_hi - x_lo < 1e-9) { x_lo -= 1.0; x_hi += 1.0; }
  const double y_step = nice_step(y_hi > 0 ? y_hi : 1.0, 5);
  y_hi = std::ceil((y_hi > 0 ? y_hi * 1.05 : 1.0) / y_step) * y_step;
  const cv::Rect plot(origin_x + kLeft, kTop, kPanelWidth - kLeft - kRight, kPanelHeight - kTop - kBottom);
  const auto px = [&](double x) {
    return plot.x + static_cast<int>(std::lround((tx(x) - x_lo) / (x_hi - x_lo) * plot.width));
  };
  const auto py = [&](double y) { return plot.y + plot.height - static_cast<int>(std::lround(y / y_hi * plot.height)); };

  // Grid and y ticks.
  for (double y = 0.0; y <= y_hi + 1e-9; y += y_step) {
    cv::line(image, {plot.x, py(y)}, {plot.x + plot.width, py(y)}, kGrid, 1);
    put_text(image, format_tick(y), {plot.x - 45, py(y) + 4});
  }
  // x ticks: the data's x values (few, and the ones that matter).
  std::vector<double> xs;
  for (const Series& s : panel.series) xs.insert(xs.end(), s.x.begin(), s.x.end());
  std::sort(xs.begin(), xs.end());
  xs.erase(std::unique(xs.begin(), xs.end()), xs.end());
  int last_label_x = -1000;
  for (double x : xs) {
    cv::line(image, {px(x), plot.y + plot.height}, {px(x), plot.y + plot.height + 5}, kInk, 1);
    if (px(x) - last_label_x < 40) continue;  // no overlapping labels
    put_text(image, format_tick(x), {px(x), plot.y + plot.height + 20}, true);
    last_label_x = px(x);
  }
  cv::rectangle(image, plot, kInk, 1);
  put_text(image, panel.title, {plot.x + plot.width / 2, 25}, true);
  put_text(image, panel.x_label + (panel.log_x ? " (log)" : ""), {plot.x + plot.width / 2, kPanelHeight - 18}, true);
  // y label, rotated: drawn on its own image and turned.
  int baseline = 0;
  const cv::Size size = cv::getTextSize(panel.y_label, cv::FONT_HERSHEY_SIMPLEX, kFontScale, 1, &baseline);
  cv::Mat label(size.height + baseline + 4, size.width + 4, CV_8UC3, cv::Scalar(255, 255, 255));
  cv::putText(label, panel.y_label, {2, size.height + 1}, cv::FONT_HERSHEY_SIMPLEX, kFontScale, kInk, 1, cv::LINE_AA);
  cv::rotate(label, label, cv::ROTATE_90_COUNTERCLOCKWISE);
  const int ly = std::max(0, plot.y + plot.height / 2 - label.rows / 2);
  if (ly + label.rows <= image.rows) label.copyTo(image(cv::Rect(origin_x + 4, ly, label.cols, label.rows)));

  // Lines with point markers, and the legend.
  int legend_y = plot.y + 16;
  for (const Series& s : panel.series) {
    for (size_t k = 0; k + 1 < s.x.size(); ++k) {
      cv::line(image, {px(s.x[k]), py(s.y[k])}, {px(s.x[k + 1]), py(s.y[k + 1])}, colour(s.colour_rgb), 2,
               cv::LINE_AA);
    }
    for (size_t k = 0; k < s.x.size(); ++k) cv::circle(image, {px(s.x[k]), py(s.y[k])}, 3, colour(s.colour_rgb), -1);
    cv::line(image, {plot.x + 10, legend_y - 4}, {plot.x + 30, legend_y - 4}, colour(s.colour_rgb), 2);
    put_text(image, s.name, {plot.x + 36, legend_y});
    legend_y += 16;
  }
}

}  // namespace

void write_plot(const std::string& path, const std::vector<Panel>& panels) {
  cv::Mat image(kPanelHeight, kPanelWidth * static_cast<int>(std::max<size_t>(panels.size(), 1)), CV_8UC3,
                cv::Scalar(255, 255, 255));
  for (size_t k = 0; k < panels.size(); ++k) draw_panel(image, panels[k], static_cast<int>(k) * kPanelWidth);
  if (!cv::imwrite(path, image)) throw io::IoError(path, "cannot write the plot PNG");
}

}  // namespace artseg::bench
