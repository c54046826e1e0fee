// libFuzzer target: the recording manifest parser (recording.json text).
// Contract (port/io/recording_reader.hpp): a manifest is accepted or refused
// with an IoError naming the source; nothing else may escape, nothing may crash.
#include <cmath>
#include <cstdint>
#include <cstdlib>
#include <string>

#include "io/io_error.hpp"
#include "io/recording_reader.hpp"

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  const std::string text(reinterpret_cast<const char*>(data), size);
  try {
    const artseg::io::RecordingManifest m = artseg::io::parse_manifest_text(text, "recording.json");
    // What was accepted is a usable camera.
    if (!(m.camera.width > 0 && m.camera.height > 0 && std::isfinite(m.camera.fx) && std::isfinite(m.camera.fy) &&
          std::isfinite(m.depth_unit_m) && m.depth_unit_m > 0.0)) {
      std::abort();
    }
    if (m.hand != "right" && m.hand != "left") std::abort();
  } catch (const artseg::io::IoError&) {
    // Refused, naming the source: fine.
  }
  return 0;
}
