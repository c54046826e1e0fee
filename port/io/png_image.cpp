#include "io/png_image.hpp"

#include <png.h>

#include <csetjmp>
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <vector>

#include "io/atomic_file.hpp"
#include "io/io_error.hpp"

// libpng directly, not OpenCV imgcodecs: on Debian imgcodecs pulls in GDAL,
// Poppler, HDF5 and curl, and loading them alone takes about 50 MB of
// resident memory (the CLI's peak RSS budget is 64 MB).

namespace artseg::io {
namespace {

constexpr unsigned char kPngSignature[8] = {0x89, 'P', 'N', 'G', '\r', '\n', 0x1A, '\n'};
// Larger images are refused before their pixels are allocated.
constexpr uint32_t kMaxSide = 16384;

bool little_endian() {
  const uint16_t probe = 1;
  unsigned char first = 0;
  std::memcpy(&first, &probe, 1);
  return first == 1;
}

// libpng reports errors by longjmp: the functions that call setjmp keep no
// C++ object with a destructor in their own frame (everything lives in the
// caller's), and the callbacks never throw.
struct ErrorSink {
  char message[200] = {0};
};

void on_error(png_structp png, png_const_charp message) {
  auto* sink = static_cast<ErrorSink*>(png_get_error_ptr(png));
  std::snprintf(sink->message, sizeof sink->message, "%s", message);
  png_longjmp(png, 1);
}

void on_warning(png_structp /*png*/, png_const_charp /*message*/) {}

struct MemoryReader {
  const unsigned char* data = nullptr;
  size_t size = 0;
  size_t offset = 0;
};

void read_bytes(png_structp png, png_bytep out, png_size_t count) {
  auto* reader = static_cast<MemoryReader*>(png_get_io_ptr(png));
  if (count > reader->size - reader->offset) png_error(png, "unexpected end of data");
  std::memcpy(out, reader->data + reader->offset, count);
  reader->offset += count;
}

// The decoded pixels as stored, like OpenCV's IMREAD_UNCHANGED: palette to
// RGB, grey below 8 bits to 8, a tRNS chunk to alpha; 16 bits kept (host
// byte order); channels 1 (grey), 2 (grey + alpha), 3 (RGB) or 4 (RGBA).
struct Decoded {
  uint32_t width = 0;
  uint32_t height = 0;
  int bit_depth = 0;
  int channels = 0;
  size_t row_bytes = 0;
  std::vector<unsigned char> pixels;
  std::vector<png_bytep> rows;
  bool too_large = false;
};

bool decode_into(MemoryReader* reader, Decoded* out, ErrorSink* sink) {
  png_structp png = png_create_read_struct(PNG_LIBPNG_VER_STRING, sink, on_error, on_warning);
  if (png == nullptr) {
    std::snprintf(sink->message, sizeof sink->message, "out of memory");
    return false;
  }
  png_infop info = png_create_info_struct(png);
  if (info == nullptr) {
    png_destroy_read_struct(&png, nullptr, nullptr);
    std::snprintf(sink->message, sizeof sink->message, "out of memory");
    return false;
  }
  if (setjmp(png_jmpbuf(png))) {
    png_destroy_read_struct(&png, &info, nullptr);
    return false;
  }
  png_set_read_fn(png, reader, read_bytes);
  png_read_info(png, info);
  out->width = png_get_image_width(png, info);
  out->height = png_get_image_height(png, info);
  if (out->width > kMaxSide || out->height > kMaxSide) {
    out->too_large = true;
    png_destroy_read_struct(&png, &info, nullptr);
    return false;
  }
  const int color_type = png_get_color_type(png, info);
  const int stored_depth = png_get_bit_depth(png, info);
  if (color_type == PNG_COLOR_TYPE_PALETTE) png_set_palette_to_rgb(png);
  if (color_type == PNG_COLOR_TYPE_GRAY && stored_depth < 8) png_set_expand_gray_1_2_4_to_8(png);
  if (png_get_valid(png, info, PNG_INFO_tRNS) != 0) png_set_tRNS_to_alpha(png);
  if (stored_depth == 16 && little_endian()) png_set_swap(png);
  png_set_interlace_handling(png);
  png_read_update_info(png, info);
  out->bit_depth = png_get_bit_depth(png, info);
  out->channels = png_get_channels(png, info);
  out->row_bytes = png_get_rowbytes(png, info);
  out->pixels.resize(out->row_bytes * out->height);
  out->rows.resize(out->height);
  for (uint32_t v = 0; v < out->height; ++v) out->rows[v] = out->pixels.data() + v * out->row_bytes;
  png_read_image(png, out->rows.data());
  png_read_end(png, nullptr);
  png_destroy_read_struct(&png, &info, nullptr);
  return true;
}

std::string describe(const Decoded& image) {
  return std::to_string(image.bit_depth) + "-bit with " + std::to_string(image.channels) +
         (image.channels == 1 ? " channel" : " channels");
}

// Reads and decodes the PNG as stored (no conversion of depth or channels).
Decoded decode_png(const std::string& path) {
  const std::vector<unsigned char> bytes = read_file_bytes(path);
  if (bytes.size() < sizeof kPngSignature ||
      std::memcmp(bytes.data(), kPngSignature, sizeof kPngSignature) != 0) {
    throw IoError(path, "not a PNG file (bad signature)");
  }
  MemoryReader reader{bytes.data(), bytes.size(), 0};
  Decoded image;
  ErrorSink sink;
  if (!decode_into(&reader, &image, &sink)) {
    if (image.too_large) {
      throw IoError(path, "image is " + std::to_string(image.width) + "x" + std::to_string(image.height) +
                              ", larger than " + std::to_string(kMaxSide) + " on a side");
    }
    throw IoError(path, std::string("PNG is truncated or corrupted (") + sink.message + ")");
  }
  return image;
}

// Encodes rows (each width * channels samples of bit_depth bits, host order).
bool encode_into(FILE* file, uint32_t width, uint32_t height, int bit_depth, int color_type, png_bytep* rows,
                 ErrorSink* sink) {
  png_structp png = png_create_write_struct(PNG_LIBPNG_VER_STRING, sink, on_error, on_warning);
  if (png == nullptr) return false;
  png_infop info = png_create_info_struct(png);
  if (info == nullptr) {
    png_destroy_write_struct(&png, nullptr);
    return false;
  }
  if (setjmp(png_jmpbuf(png))) {
    png_destroy_write_struct(&png, &info);
    return false;
  }
  png_init_io(png, file);
  png_set_compression_level(png, 1);  // fast, as OpenCV's default
  png_set_IHDR(png, info, width, height, bit_depth, color_type, PNG_INTERLACE_NONE, PNG_COMPRESSION_TYPE_DEFAULT,
               PNG_FILTER_TYPE_DEFAULT);
  png_write_info(png, info);
  if (bit_depth == 16 && little_endian()) png_set_swap(png);
  png_write_image(png, rows);
  png_write_end(png, nullptr);
  png_destroy_write_struct(&png, &info);
  return true;
}

void encode_png(const std::string& path, const unsigned char* pixels, int width, int height, int bit_depth,
                int color_type, size_t row_bytes) {
  std::vector<png_bytep> rows(static_cast<size_t>(height));
  for (size_t v = 0; v < rows.size(); ++v) {
    rows[v] = const_cast<png_bytep>(pixels + v * row_bytes);  // NOLINT: libpng only reads them
  }
  char* buffer = nullptr;
  size_t size = 0;
  FILE* file = open_memstream(&buffer, &size);
  if (file == nullptr) throw IoError(path, "PNG cannot be encoded (out of memory)");
  ErrorSink sink;
  const bool ok = encode_into(file, static_cast<uint32_t>(width), static_cast<uint32_t>(height), bit_depth,
                              color_type, rows.data(), &sink);
  const bool closed = std::fclose(file) == 0;
  if (!ok || !closed) {
    std::free(buffer);
    throw IoError(path, std::string("PNG cannot be encoded: ") + sink.message);
  }
  try {
    write_file_atomic(path, buffer, size);
  } catch (...) {
    std::free(buffer);
    throw;
  }
  std::free(buffer);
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

// A 1-channel PNG of bit_depth bits into an image whose pixel buffer is the
// member `values`; IoError "<what> is <found>; <rule>" otherwise.
template <typename Image, typename T>
Image read_single_channel(const std::string& path, int bit_depth, const char* what, const char* rule,
                          std::vector<T> Image::*values) {
  const Decoded image = decode_png(path);
  if (image.bit_depth != bit_depth || image.channels != 1) {
    throw IoError(path, std::string(what) + " is " + describe(image) + "; " + rule);
  }
  Image out;
  out.width = static_cast<int>(image.width);
  out.height = static_cast<int>(image.height);
  (out.*values).resize(static_cast<size_t>(image.width) * image.height);
  std::memcpy((out.*values).data(), image.pixels.data(), image.pixels.size());
  return out;
}

}  // namespace

DepthImage read_depth_png(const std::string& path) {
  return read_single_channel(path, 16, "depth image", "a depth image must be 16-bit with 1 channel",
                             &DepthImage::counts);
}

MaskImage read_mask_png(const std::string& path) {
  return read_single_channel(path, 8, "mask image", "a mask must be 8-bit with 1 channel", &MaskImage::values);
}

ColorImage read_color_png(const std::string& path) {
  const Decoded image = decode_png(path);
  if (image.bit_depth != 8 || (image.channels != 3 && image.channels != 4)) {
    throw IoError(path, "colour image is " + describe(image) +
                            "; a colour image must be 8-bit with 3 channels (RGB)");
  }
  ColorImage color;
  color.width = static_cast<int>(image.width);
  color.height = static_cast<int>(image.height);
  const size_t pixels = static_cast<size_t>(image.width) * image.height;
  color.rgb.resize(3 * pixels);
  const auto channels = static_cast<size_t>(image.channels);
  for (size_t k = 0; k < pixels; ++k) {
    for (size_t c = 0; c < 3; ++c) color.rgb[3 * k + c] = image.pixels[channels * k + c];
  }
  return color;
}

void write_depth_png(const std::string& path, const DepthImage& image) {
  require_buffer(path, image.width, image.height, 1, image.counts.size());
  encode_png(path, reinterpret_cast<const unsigned char*>(image.counts.data()), image.width, image.height, 16,
             PNG_COLOR_TYPE_GRAY, 2 * static_cast<size_t>(image.width));
}

void write_mask_png(const std::string& path, const MaskImage& image) {
  require_buffer(path, image.width, image.height, 1, image.values.size());
  encode_png(path, image.values.data(), image.width, image.height, 8, PNG_COLOR_TYPE_GRAY,
             static_cast<size_t>(image.width));
}

void write_color_png(const std::string& path, const ColorImage& image) {
  require_buffer(path, image.width, image.height, 3, image.rgb.size());
  encode_png(path, image.rgb.data(), image.width, image.height, 8, PNG_COLOR_TYPE_RGB,
             3 * static_cast<size_t>(image.width));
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
