#include "io/png_image.hpp"

#include <cstring>
#include <vector>

#include <opencv2/core.hpp>
#include <opencv2/imgcodecs.hpp>
#include <opencv2/imgproc.hpp>

#include "io/atomic_file.hpp"
#include "io/io_error.hpp"

namespace artseg::io {
namespace {

constexpr unsigned char kPngSignature[8] = {0x89, 'P', 'N', 'G', '\r', '\n', 0x1A, '\n'};

std::string depth_name(int cv_depth) {
  switch (cv_depth) {
    case CV_8U: return "8-bit";
    case CV_16U: return "16-bit";
    default: return "non-integer (" + std::to_string(cv_depth) + ")";
  }
}

std::string describe(const cv::Mat& image) {
  return depth_name(image.depth()) + " with " + std::to_string(image.channels()) +
         (image.channels() == 1 ? " channel" : " channels");
}

// Reads and decodes the PNG as stored (no conversion of depth or channels).
cv::Mat decode_png(const std::string& path) {
  std::vector<unsigned char> bytes = read_file_bytes(path);
  if (bytes.size() < sizeof kPngSignature ||
      std::memcmp(bytes.data(), kPngSignature, sizeof kPngSignature) != 0) {
    throw IoError(path, "not a PNG file (bad signature)");
  }
  cv::Mat image;
  try {
    const cv::Mat encoded(1, static_cast<int>(bytes.size()), CV_8UC1, bytes.data());
    image = cv::imdecode(encoded, cv::IMREAD_UNCHANGED);
  } catch (const cv::Exception& e) {
    throw IoError(path, std::string("PNG cannot be decoded: ") + e.what());
  }
  if (image.empty()) throw IoError(path, "PNG is truncated or corrupted (OpenCV cannot decode it)");
  return image;
}

void encode_png(const std::string& path, const cv::Mat& image) {
  std::vector<unsigned char> encoded;
  bool ok = false;
  try {
    ok = cv::imencode(".png", image, encoded);
  } catch (const cv::Exception& e) {
    throw IoError(path, std::string("PNG cannot be encoded: ") + e.what());
  }
  if (!ok) throw IoError(path, "PNG cannot be encoded");
  write_file_atomic(path, encoded.data(), encoded.size());
}

void require_buffer(const std::string& path, int width, int height, size_t channels,
                    size_t buffer_size) {
  if (width <= 0 || height <= 0) {
    throw IoError(path, "cannot write an image of size " + std::to_string(width) + "x" +
                            std::to_string(height));
  }
  const size_t expected = static_cast<size_t>(width) * static_cast<size_t>(height) * channels;
  if (buffer_size != expected) {
    throw IoError(path, "image buffer holds " + std::to_string(buffer_size) + " values, " +
                            std::to_string(width) + "x" + std::to_string(height) + " needs " +
                            std::to_string(expected));
  }
}

template <typename T>
void copy_rows(const cv::Mat& image, std::vector<T>& out) {
  const size_t row_values = static_cast<size_t>(image.cols) * static_cast<size_t>(image.channels());
  out.resize(row_values * static_cast<size_t>(image.rows));
  for (int v = 0; v < image.rows; ++v) {
    std::memcpy(out.data() + static_cast<size_t>(v) * row_values, image.ptr<T>(v),
                row_values * sizeof(T));
  }
}

// A 1-channel PNG of OpenCV depth cv_depth into an image whose pixel buffer
// is the member `values`; IoError "<what> is <found>; <rule>" otherwise.
template <typename Image, typename T>
Image read_single_channel(const std::string& path, int cv_depth, const char* what, const char* rule,
                          std::vector<T> Image::*values) {
  const cv::Mat image = decode_png(path);
  if (image.depth() != cv_depth || image.channels() != 1) {
    throw IoError(path, std::string(what) + " is " + describe(image) + "; " + rule);
  }
  Image out;
  out.width = image.cols;
  out.height = image.rows;
  copy_rows(image, out.*values);
  return out;
}

}  // namespace

DepthImage read_depth_png(const std::string& path) {
  return read_single_channel(path, CV_16U, "depth image", "a depth image must be 16-bit with 1 channel",
                             &DepthImage::counts);
}

MaskImage read_mask_png(const std::string& path) {
  return read_single_channel(path, CV_8U, "mask image", "a mask must be 8-bit with 1 channel", &MaskImage::values);
}

ColorImage read_color_png(const std::string& path) {
  const cv::Mat image = decode_png(path);
  if (image.depth() != CV_8U || (image.channels() != 3 && image.channels() != 4)) {
    throw IoError(path, "colour image is " + describe(image) +
                            "; a colour image must be 8-bit with 3 channels (RGB)");
  }
  cv::Mat rgb;
  cv::cvtColor(image, rgb, image.channels() == 4 ? cv::COLOR_BGRA2RGB : cv::COLOR_BGR2RGB);
  ColorImage color;
  color.width = rgb.cols;
  color.height = rgb.rows;
  copy_rows(rgb, color.rgb);
  return color;
}

void write_depth_png(const std::string& path, const DepthImage& image) {
  require_buffer(path, image.width, image.height, 1, image.counts.size());
  // cv::Mat over the caller's buffer: imencode only reads it.
  const cv::Mat view(image.height, image.width, CV_16UC1,
                     const_cast<uint16_t*>(image.counts.data()));  // NOLINT: read-only use
  encode_png(path, view);
}

void write_mask_png(const std::string& path, const MaskImage& image) {
  require_buffer(path, image.width, image.height, 1, image.values.size());
  const cv::Mat view(image.height, image.width, CV_8UC1,
                     const_cast<uint8_t*>(image.values.data()));  // NOLINT: read-only use
  encode_png(path, view);
}

void write_color_png(const std::string& path, const ColorImage& image) {
  require_buffer(path, image.width, image.height, 3, image.rgb.size());
  const cv::Mat rgb(image.height, image.width, CV_8UC3,
                    const_cast<uint8_t*>(image.rgb.data()));  // NOLINT: read-only use
  cv::Mat bgr;
  cv::cvtColor(rgb, bgr, cv::COLOR_RGB2BGR);
  encode_png(path, bgr);
}

void require_image_size(const std::string& path, int width, int height, int camera_width,
                        int camera_height) {
  if (width != camera_width || height != camera_height) {
    throw IoError(path, "image is " + std::to_string(width) + "x" + std::to_string(height) +
                            ", the camera is " + std::to_string(camera_width) + "x" +
                            std::to_string(camera_height));
  }
}

}  // namespace artseg::io
