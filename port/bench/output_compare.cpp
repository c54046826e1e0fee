#include "bench/output_compare.hpp"

#include <algorithm>
#include <cmath>
#include <filesystem>

#include <nlohmann/json.hpp>

#include "io/atomic_file.hpp"
#include "io/io_error.hpp"
#include "io/recording_paths.hpp"

namespace artseg::bench {
namespace {

// Walks a and b together: false when their shapes differ; max_difference
// grows to the largest difference of two numbers at the same place.
bool same_shape(const nlohmann::json& a, const nlohmann::json& b, double& max_difference) {
  if (a.is_number() && b.is_number()) {
    const double d = std::abs(a.get<double>() - b.get<double>());
    max_difference = std::max(max_difference, std::isnan(d) ? HUGE_VAL : d);
    return true;
  }
  if (a.type() != b.type() || a.size() != b.size()) return false;
  if (a.is_object()) {
    for (auto it = a.begin(); it != a.end(); ++it) {
      const auto other = b.find(it.key());
      if (other == b.end() || !same_shape(*it, *other, max_difference)) return false;
    }
    return true;
  }
  if (a.is_array()) {
    for (size_t k = 0; k < a.size(); ++k) {
      if (!same_shape(a[k], b[k], max_difference)) return false;
    }
    return true;
  }
  return a == b;
}

nlohmann::json read_json(const std::string& path) {
  try {
    return nlohmann::json::parse(io::read_file_text(path));
  } catch (const nlohmann::json::exception& e) {
    throw io::IoError(path, e.what());
  }
}

}  // namespace

OutputComparison compare_outputs(const std::string& dir_a, const std::string& dir_b) {
  OutputComparison c;
  const nlohmann::json a = read_json(io::join_path(dir_a, "result.json"));
  const nlohmann::json b = read_json(io::join_path(dir_b, "result.json"));
  c.result_same_shape = same_shape(a, b, c.result_max_difference);
  const std::filesystem::path masks_a = std::filesystem::path(dir_a) / "masks";
  std::error_code ec;
  for (const auto& entry : std::filesystem::directory_iterator(masks_a, ec)) {
    if (!entry.is_regular_file()) continue;
    ++c.masks;
    const std::string other = io::join_path(io::join_path(dir_b, "masks"), entry.path().filename().string());
    std::error_code exists_ec;
    if (!std::filesystem::exists(other, exists_ec)) continue;
    if (io::read_file_bytes(entry.path().string()) == io::read_file_bytes(other)) ++c.masks_identical;
  }
  return c;
}

}  // namespace artseg::bench
