// PNG files of the recording and result formats, through our own codec
// (png_decode.hpp / png_encode.hpp; no image library): 16-bit single-channel
// depth, 8-bit single-channel masks, 8-bit RGB colour (RGB in memory and on disk).
#pragma once

#include <string>

#include "io/recording.hpp"

namespace artseg::io {

// Each reader throws IoError naming the file when it is missing, not a PNG,
// truncated or corrupted ("PNG is truncated or corrupted: <what>"), of a kind
// the codec does not read (interlaced, palette, 1/2/4-bit), or of the wrong bit
// depth or channel count.
DepthImage read_depth_png(const std::string& path);
MaskImage read_mask_png(const std::string& path);
// 8-bit, 3 channels (an alpha channel, if present, is dropped).
ColorImage read_color_png(const std::string& path);

// Atomic writes (temporary + rename). IoError if the buffer does not match the
// stated size or the file cannot be written.
void write_depth_png(const std::string& path, const DepthImage& image);
void write_mask_png(const std::string& path, const MaskImage& image);
void write_color_png(const std::string& path, const ColorImage& image);

// IoError "<path>: image is WxH, the camera is WxH" unless the sizes agree.
void require_image_size(const std::string& path, int width, int height, int camera_width,
                        int camera_height);

}  // namespace artseg::io
