#include "io/png_image.hpp"

#include <cstring>
#include <vector>

#include "io/atomic_file.hpp"
#include "io/codec_error.hpp"
#include "io/io_error.hpp"
#include "io/png_decode.hpp"
#include "io/png_encode.hpp"

namespace artseg::io {
namespace {

namespace pf = png_format;

std::string describe(const PngInfo& info) {
  if (info.colour_type == pf::kIndexed) return std::to_string(info.bit_depth) + "-bit indexed colour (a palette)";
  const int channels = info.channels();
  return std::to_string(info.bit_depth) + "-bit with " + std::to_string(channels) +
         (channels == 1 ? " channel" : " channels");
}

// The file's bytes and its header; IoError naming the file if it is not a PNG.
struct PngFile {
  std::vector<unsigned char> bytes;
  PngInfo info;
};

PngFile open_png(const std::string& path) {
  PngFile file;
  file.bytes = read_file_bytes(path);
  if (file.bytes.size() < pf::kSignature.size() ||
      std::memcmp(file.bytes.data(), pf::kSignature.data(), pf::kSignature.size()) != 0) {
    throw IoError(path, "not a PNG file (bad signature)");
  }
  try {
    file.info = read_png_info(file.bytes.data(), file.bytes.size());
  } catch (const CodecError& e) {
    throw IoError(path, std::string("PNG is truncated or corrupted: ") + e.what());
  }
  return file;
}

PngImage decode(const std::string& path, const PngFile& file) {
  if (file.info.interlaced) {
    throw IoError(path, "PNG is interlaced (Adam7); artseg reads non-interlaced PNGs only (re-save it without interlacing)");
  }
  if (!file.info.supported()) {
    throw IoError(path, "PNG is " + describe(file.info) +
                            "; artseg reads 8/16-bit greyscale and 8-bit RGB or RGBA PNGs");
  }
  try {
    return decode_png(file.bytes.data(), file.bytes.size());
  } catch (const CodecError& e) {
    throw IoError(path, std::string("PNG is truncated or corrupted: ") + e.what());
  }
}

void write_png(const std::string& path, const std::vector<uint8_t>& encoded) {
  write_file_atomic(path, encoded.data(), encoded.size());
}

void require_buffer(const std::string& path, int width, int height, size_t channels, size_t buffer_size) {
  if (width <= 0 || height <= 0) {
    throw IoError(path, "cannot write an image of size " + std::to_string(width) + "x" + std::to_string(height));
  }
  if (static_cast<uint32_t>(width) > pf::kMaxDimension || static_cast<uint32_t>(height) > pf::kMaxDimension) {
    throw IoError(path, "cannot write an image of size " + std::to_string(width) + "x" + std::to_string(height) +
                            " (at most " + std::to_string(pf::kMaxDimension) + " a side)");
  }
  const size_t expected = static_cast<size_t>(width) * static_cast<size_t>(height) * channels;
  if (buffer_size != expected) {
    throw IoError(path, "image buffer holds " + std::to_string(buffer_size) + " values, " + std::to_string(width) +
                            "x" + std::to_string(height) + " needs " + std::to_string(expected));
  }
}

// A greyscale PNG of `bit_depth`; IoError "<what> is <found>; <rule>" otherwise.
PngImage read_grey(const std::string& path, int bit_depth, const char* what, const char* rule) {
  const PngFile file = open_png(path);
  if (file.info.colour_type != pf::kGreyscale || file.info.bit_depth != bit_depth) {
    throw IoError(path, std::string(what) + " is " + describe(file.info) + "; " + rule);
  }
  return decode(path, file);
}

}  // namespace

DepthImage read_depth_png(const std::string& path) {
  PngImage png = read_grey(path, 16, "depth image", "a depth image must be 16-bit with 1 channel");
  DepthImage out;
  out.width = static_cast<int>(png.info.width);
  out.height = static_cast<int>(png.info.height);
  out.counts = std::move(png.samples16);
  return out;
}

MaskImage read_mask_png(const std::string& path) {
  PngImage png = read_grey(path, 8, "mask image", "a mask must be 8-bit with 1 channel");
  MaskImage out;
  out.width = static_cast<int>(png.info.width);
  out.height = static_cast<int>(png.info.height);
  out.values = std::move(png.samples8);
  return out;
}

ColorImage read_color_png(const std::string& path) {
  const PngFile file = open_png(path);
  const int type = file.info.colour_type;
  if (file.info.bit_depth != 8 || (type != pf::kTruecolour && type != pf::kTruecolourAlpha)) {
    throw IoError(path, "colour image is " + describe(file.info) +
                            "; a colour image must be 8-bit with 3 channels (RGB)");
  }
  PngImage png = decode(path, file);
  ColorImage color;
  color.width = static_cast<int>(png.info.width);
  color.height = static_cast<int>(png.info.height);
  if (type == pf::kTruecolour) {
    color.rgb = std::move(png.samples8);
    return color;
  }
  // RGBA: the alpha channel is dropped.
  const size_t pixels = size_t{png.info.width} * png.info.height;
  color.rgb.resize(3 * pixels);
  for (size_t i = 0; i < pixels; ++i) std::memcpy(&color.rgb[3 * i], &png.samples8[4 * i], 3);
  return color;
}

void write_depth_png(const std::string& path, const DepthImage& image) {
  require_buffer(path, image.width, image.height, 1, image.counts.size());
  write_png(path, encode_png16(image.counts.data(), static_cast<uint32_t>(image.width),
                               static_cast<uint32_t>(image.height)));
}

void write_mask_png(const std::string& path, const MaskImage& image) {
  require_buffer(path, image.width, image.height, 1, image.values.size());
  write_png(path, encode_png8(image.values.data(), static_cast<uint32_t>(image.width),
                              static_cast<uint32_t>(image.height), 1));
}

void write_color_png(const std::string& path, const ColorImage& image) {
  require_buffer(path, image.width, image.height, 3, image.rgb.size());
  write_png(path, encode_png8(image.rgb.data(), static_cast<uint32_t>(image.width),
                              static_cast<uint32_t>(image.height), 3));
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
