// The PNG reader and writer against OpenCV (libpng + zlib) as the oracle: every
// kind the recording format uses, every filter type, random sizes, files
// written by OpenCV at several levels, and our files read back by OpenCV.
#include <catch2/catch.hpp>

#include <random>

#include "io/atomic_file.hpp"
#include "io/png_decode.hpp"
#include "io/png_encode.hpp"
#include "io/png_image.hpp"
#include "port_test_support.hpp"
#include "png_test_support.hpp"

namespace artseg {
namespace {

using test::Bytes;
namespace pf = io::png_format;

struct Kind {
  int bit_depth;
  int colour_type;
  int cv_type;
};
const Kind kKinds[] = {{8, pf::kGreyscale, CV_8UC1},
                       {16, pf::kGreyscale, CV_16UC1},
                       {8, pf::kTruecolour, CV_8UC3},
                       {8, pf::kTruecolourAlpha, CV_8UC4}};

// The rows of a random image of `kind` in PNG byte order (16-bit big-endian).
Bytes random_rows(std::mt19937_64& rng, const io::PngInfo& info) {
  return test::structured_bytes(rng, info.row_bytes() * info.height);
}

io::PngInfo info_of(const Kind& kind, uint32_t width, uint32_t height) {
  io::PngInfo info;
  info.width = width;
  info.height = height;
  info.bit_depth = kind.bit_depth;
  info.colour_type = kind.colour_type;
  return info;
}

// The decoded samples in PNG byte order, to compare with the rows.
Bytes png_order(const io::PngImage& png) {
  if (png.info.bit_depth == 8) return png.samples8;
  Bytes out;
  for (uint16_t s : png.samples16) {
    out.push_back(static_cast<uint8_t>(s >> 8));
    out.push_back(static_cast<uint8_t>(s & 0xFFu));
  }
  return out;
}

// OpenCV's decoding in PNG byte order.
Bytes opencv_png_order(const cv::Mat& m) {
  if (m.depth() == CV_8U) return test::mat_bytes_png_order(m);
  Bytes out;
  for (int v = 0; v < m.rows; ++v) {
    for (int u = 0; u < m.cols; ++u) {
      const uint16_t s = m.at<uint16_t>(v, u);
      out.push_back(static_cast<uint8_t>(s >> 8));
      out.push_back(static_cast<uint8_t>(s & 0xFFu));
    }
  }
  return out;
}

TEST_CASE("PNG reader: every kind and filter type, random sizes, many IDAT chunks; OpenCV agrees") {
  std::mt19937_64 rng(510);
  test::UniformInt<int> side(1, 70);
  const std::vector<std::vector<uint8_t>> filter_patterns = {{0}, {1}, {2}, {3}, {4}, {0, 1, 2, 3, 4}, {4, 3, 1}};
  for (const Kind& kind : kKinds) {
    for (const auto& filters : filter_patterns) {
      for (int trial = 0; trial < 3; ++trial) {
        const io::PngInfo info = info_of(kind, static_cast<uint32_t>(side(rng)), static_cast<uint32_t>(side(rng)));
        const Bytes rows = random_rows(rng, info);
        const size_t idat_chunk = trial == 0 ? 1u << 20 : static_cast<size_t>(side(rng));
        const Bytes file =
            test::png_with_filters(rows, info.width, info.height, kind.bit_depth, kind.colour_type, filters, idat_chunk);
        CAPTURE(kind.bit_depth, kind.colour_type, info.width, info.height, filters[0], idat_chunk);
        const io::PngImage png = io::decode_png(file.data(), file.size());
        CHECK(png.info.width == info.width);
        CHECK(png.info.height == info.height);
        CHECK(png_order(png) == rows);
        const cv::Mat oracle = test::opencv_decode(file);
        REQUIRE(oracle.type() == kind.cv_type);
        CHECK(opencv_png_order(oracle) == rows);
      }
    }
  }
}

TEST_CASE("PNG reader: files written by OpenCV (libpng's filters, zlib levels 0-9)") {
  std::mt19937_64 rng(511);
  test::UniformInt<int> side(1, 90);
  for (const Kind& kind : kKinds) {
    for (int level : {0, 1, 3, 6, 9}) {
      const int w = side(rng), h = side(rng);
      const io::PngInfo info = info_of(kind, static_cast<uint32_t>(w), static_cast<uint32_t>(h));
      Bytes samples = random_rows(rng, info);
      const cv::Mat image(h, w, kind.cv_type, samples.data());  // any bytes: both readers see the same file
      std::vector<uint8_t> file;
      REQUIRE(cv::imencode(".png", image, file, {cv::IMWRITE_PNG_COMPRESSION, level}));
      CAPTURE(kind.bit_depth, kind.colour_type, w, h, level);
      const io::PngImage png = io::decode_png(file.data(), file.size());
      CHECK(png_order(png) == opencv_png_order(test::opencv_decode(file)));
    }
  }
}

TEST_CASE("PNG reader: the bundled PNG (docs/perf/scaling.png, written by OpenCV)") {
  const Bytes file = io::read_file_bytes(ARTSEG_SOURCE_DIR "/docs/perf/scaling.png");
  const io::PngImage png = io::decode_png(file.data(), file.size());
  const cv::Mat oracle = test::opencv_decode(file);
  REQUIRE(oracle.cols == static_cast<int>(png.info.width));
  REQUIRE(oracle.rows == static_cast<int>(png.info.height));
  CHECK(png_order(png) == opencv_png_order(oracle));
}

TEST_CASE("PNG reader: ancillary chunks are skipped") {
  std::mt19937_64 rng(512);
  const io::PngInfo info = info_of(kKinds[0], 9, 7);
  const Bytes rows = random_rows(rng, info);
  const Bytes plain = test::png_with_filters(rows, 9, 7, 8, pf::kGreyscale, {0});
  // Insert a tEXt chunk after IHDR (8 + 25 bytes) and a tIME chunk before IEND.
  Bytes text;
  test::put_chunk(text, "tEXt", {'C', 'o', 'm', 'm', 'e', 'n', 't', 0, 'h', 'i'});
  Bytes file(plain.begin(), plain.begin() + 33);
  file.insert(file.end(), text.begin(), text.end());
  file.insert(file.end(), plain.begin() + 33, plain.end() - 12);
  test::put_chunk(file, "tIME", {7, 234, 12, 14, 9, 0, 0});
  file.insert(file.end(), plain.end() - 12, plain.end());
  CHECK(io::decode_png(file.data(), file.size()).samples8 == rows);
}

TEST_CASE("PNG writer: OpenCV reads back exactly what we wrote") {
  std::mt19937_64 rng(513);
  test::UniformInt<int> side(1, 120);
  for (int trial = 0; trial < 12; ++trial) {
    const uint32_t w = static_cast<uint32_t>(side(rng)), h = static_cast<uint32_t>(side(rng));
    CAPTURE(trial, w, h);
    const Bytes grey = test::structured_bytes(rng, size_t{w} * h);
    const Bytes rgb = test::structured_bytes(rng, size_t{3} * w * h);
    std::vector<uint16_t> depth(size_t{w} * h);
    const Bytes depth_bytes = test::structured_bytes(rng, 2 * depth.size());
    for (size_t i = 0; i < depth.size(); ++i) depth[i] = static_cast<uint16_t>(depth_bytes[2 * i] << 8 | depth_bytes[2 * i + 1]);

    const Bytes grey_png = io::encode_png8(grey.data(), w, h, 1);
    const cv::Mat grey_cv = test::opencv_decode(grey_png);
    REQUIRE(grey_cv.type() == CV_8UC1);
    CHECK(test::mat_bytes_png_order(grey_cv) == grey);

    const Bytes rgb_png = io::encode_png8(rgb.data(), w, h, 3);
    const cv::Mat rgb_cv = test::opencv_decode(rgb_png);
    REQUIRE(rgb_cv.type() == CV_8UC3);
    CHECK(test::mat_bytes_png_order(rgb_cv) == rgb);

    const Bytes depth_png = io::encode_png16(depth.data(), w, h);
    const cv::Mat depth_cv = test::opencv_decode(depth_png);
    REQUIRE(depth_cv.type() == CV_16UC1);
    bool same = true;
    for (uint32_t v = 0; v < h; ++v) {
      for (uint32_t u = 0; u < w; ++u) same = same && depth_cv.at<uint16_t>(static_cast<int>(v), static_cast<int>(u)) == depth[v * w + u];
    }
    CHECK(same);
    // And our reader reads our files.
    CHECK(io::decode_png(depth_png.data(), depth_png.size()).samples16 == depth);
  }
}

// A mask like the CLI's: a filled ellipse of 255 on 0.
Bytes ellipse_mask(uint32_t w, uint32_t h) {
  Bytes m(size_t{w} * h, 0);
  for (uint32_t v = 0; v < h; ++v) {
    for (uint32_t u = 0; u < w; ++u) {
      const double x = (u - 0.55 * w) / (0.2 * w), y = (v - 0.4 * h) / (0.15 * h);
      if (x * x + y * y < 1.0) m[v * w + u] = 255;
    }
  }
  return m;
}

TEST_CASE("PNG writer: masks come out small (no more than OpenCV's size)") {
  for (auto [w, h] : {std::pair<uint32_t, uint32_t>{512, 424}, {640, 576}, {33, 17}}) {
    const Bytes mask = ellipse_mask(w, h);
    const Bytes ours = io::encode_png8(mask.data(), w, h, 1);
    std::vector<uint8_t> theirs;
    REQUIRE(cv::imencode(".png", cv::Mat(static_cast<int>(h), static_cast<int>(w), CV_8UC1, const_cast<uint8_t*>(mask.data())),
                         theirs));
    CAPTURE(w, h, ours.size(), theirs.size());
    CHECK(ours.size() <= theirs.size());
    CHECK(test::mat_bytes_png_order(test::opencv_decode(ours)) == mask);
  }
}

TEST_CASE("png_image: the recording's readers on our files and OpenCV's") {
  test::ScratchDir dir("png-image");
  std::mt19937_64 rng(514);
  const io::DepthImage depth = test::random_depth(rng, 31, 17);
  io::write_depth_png(dir / "d.png", depth);
  CHECK(io::read_depth_png(dir / "d.png").counts == depth.counts);
  // An RGBA file from OpenCV: the alpha is dropped, BGR on disk becomes RGB.
  const cv::Mat bgra(2, 3, CV_8UC4, cv::Scalar(10, 20, 30, 40));
  REQUIRE(cv::imwrite(dir / "a.png", bgra));
  const io::ColorImage colour = io::read_color_png(dir / "a.png");
  CHECK(colour.width == 3);
  CHECK(colour.rgb == std::vector<uint8_t>{30, 20, 10, 30, 20, 10, 30, 20, 10, 30, 20, 10, 30, 20, 10, 30, 20, 10});
}

}  // namespace
}  // namespace artseg
