// Line charts drawn with OpenCV imgproc (axes, ticks, labels, lines, legend),
// several panels side by side in one PNG.
#pragma once

#include <string>
#include <vector>

namespace artseg::bench {

struct Series {
  std::string name;
  std::vector<double> x, y;
  int colour_rgb = 0x1f77b4;  // 0xRRGGBB
};

struct Panel {
  std::string title, x_label, y_label;
  bool log_x = false;
  std::vector<Series> series;
};

// Writes the panels in one row; throws io::IoError if the PNG cannot be written.
void write_plot(const std::string& path, const std::vector<Panel>& panels);

}  // namespace artseg::bench
