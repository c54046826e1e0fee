// artseg_config_default(): the one place where the method's constants live;
// artseg_config_validate(): the one place where their ranges are checked.
#include <cmath>
#include <cstdio>

#include "artseg/artseg.h"

namespace {

constexpr double kPi = 3.14159265358979323846;
constexpr double kDegToRad = kPi / 180.0;

// Range checks; the first failure's message names the field.
class Checker {
 public:
  Checker(char* message, size_t message_size) : message_(message), size_(message_size) {}

  void positive(const char* field, double value, double max_value) {
    if (!failed_ && !(std::isfinite(value) && value > 0.0 && value <= max_value)) {
      fail("%s must be > 0 and <= %g (got %g)", field, max_value, value);
    }
  }
  void fraction(const char* field, double value) {
    if (!failed_ && !(std::isfinite(value) && value > 0.0 && value <= 1.0)) {
      fail("%s must be in (0, 1] (got %g)", field, value);
    }
  }
  void in_range(const char* field, double value, double min_value, double max_value) {
    if (!failed_ && !(std::isfinite(value) && value >= min_value && value <= max_value)) {
      fail("%s must be in [%g, %g] (got %g)", field, min_value, max_value, value);
    }
  }
  void count(const char* field, uint32_t value, uint32_t min_value, uint32_t max_value) {
    if (!failed_ && (value < min_value || value > max_value)) {
      fail("%s must be in [%u, %u] (got %u)", field, static_cast<unsigned>(min_value),
           static_cast<unsigned>(max_value), static_cast<unsigned>(value));
    }
  }
  void less(const char* small_field, double small, const char* large_field, double large) {
    if (!failed_ && !(small < large)) {
      fail("%s (%g) must be less than %s (%g)", small_field, small, large_field, large);
    }
  }
  bool failed() const { return failed_; }

 private:
  template <typename... Args>
  void fail(const char* format, Args... args) {
    failed_ = true;
    if (message_ != nullptr && size_ > 0) std::snprintf(message_, size_, format, args...);
  }
  char* message_;
  size_t size_;
  bool failed_ = false;
};

}  // namespace

extern "C" void artseg_config_default(artseg_config_t* config) {
  if (config == nullptr) return;
  *config = artseg_config_t{};
  config->seed = 0x5eed0a27u;
  // ALGORITHM.md stage 2 (authors' values unless noted).
  config->ransac_iterations = 50;
  config->ransac_inlier_distance_m = 0.05;
  config->ransac_stop_inlier_fraction = 0.9;
  config->circle_loss_scale_m = 0.01;
  config->line_loss_scale_m = 0.01;
  config->revolute_min_swept_angle_rad = 30.0 * kDegToRad;  // paper SIII-A
  config->revolute_max_radius_m = 1.5;  // beyond any real door, lid or oven door
  config->revolute_min_radius_m = 0.03;
  config->min_motion_m = 0.02;
  // Type decision (ours, tuned on simulated tracks; see tests/fit/test_type_decision.cpp).
  config->revolute_bow_scale_m = 0.006;
  config->revolute_min_log_odds = 5.0;
}

extern "C" artseg_status artseg_config_validate(const artseg_config_t* config, char* message,
                                                size_t message_size) {
  if (message != nullptr && message_size > 0) message[0] = '\0';
  if (config == nullptr) {
    if (message != nullptr && message_size > 0) std::snprintf(message, message_size, "config is NULL");
    return ARTSEG_ERR_NULL_ARGUMENT;
  }
  Checker check(message, message_size);
  check.count("ransac_iterations", config->ransac_iterations, 1, 100000);
  check.positive("ransac_inlier_distance_m", config->ransac_inlier_distance_m, 10.0);
  check.fraction("ransac_stop_inlier_fraction", config->ransac_stop_inlier_fraction);
  check.positive("circle_loss_scale_m", config->circle_loss_scale_m, 10.0);
  check.positive("line_loss_scale_m", config->line_loss_scale_m, 10.0);
  check.positive("revolute_min_swept_angle_rad", config->revolute_min_swept_angle_rad, kPi);
  check.positive("revolute_max_radius_m", config->revolute_max_radius_m, 100.0);
  check.positive("revolute_min_radius_m", config->revolute_min_radius_m, 100.0);
  check.less("revolute_min_radius_m", config->revolute_min_radius_m, "revolute_max_radius_m",
             config->revolute_max_radius_m);
  check.positive("min_motion_m", config->min_motion_m, 100.0);
  check.positive("revolute_bow_scale_m", config->revolute_bow_scale_m, 10.0);
  check.in_range("revolute_min_log_odds", config->revolute_min_log_odds, 0.0, 100.0);
  return check.failed() ? ARTSEG_ERR_INVALID_CONFIG : ARTSEG_OK;
}
