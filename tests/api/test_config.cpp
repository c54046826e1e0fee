#include <catch2/catch.hpp>

#include <cmath>
#include <limits>
#include <string>

#include "artseg/artseg.h"

namespace {

std::string validate_message(const artseg_config_t& config, artseg_status* status) {
  char message[256];
  *status = artseg_config_validate(&config, message, sizeof message);
  return message;
}

}  // namespace

TEST_CASE("the default config holds the paper's constants and validates") {
  artseg_config_t config;
  artseg_config_default(&config);
  CHECK(config.ransac_iterations == 50);
  CHECK(config.ransac_inlier_distance_m == 0.05);
  CHECK(config.ransac_stop_inlier_fraction == 0.9);
  CHECK(config.circle_loss_scale_m == 0.01);
  CHECK(config.revolute_min_swept_angle_rad == Approx(30.0 * M_PI / 180.0));
  CHECK(config.revolute_bow_scale_m == 0.0015);
  CHECK(config.revolute_min_log_odds == 5.0);
  artseg_status status;
  CHECK(validate_message(config, &status).empty());
  CHECK(status == ARTSEG_OK);
  artseg_config_default(nullptr);  // ignored
}

TEST_CASE("each out-of-range field is named in the message") {
  const double nan = std::numeric_limits<double>::quiet_NaN();
  struct Case {
    const char* field;
    void (*spoil)(artseg_config_t&);
  };
  const Case cases[] = {
      {"ransac_iterations", [](artseg_config_t& c) { c.ransac_iterations = 0; }},
      {"ransac_inlier_distance_m", [](artseg_config_t& c) { c.ransac_inlier_distance_m = -1; }},
      {"ransac_stop_inlier_fraction", [](artseg_config_t& c) { c.ransac_stop_inlier_fraction = 1.5; }},
      {"circle_loss_scale_m", [](artseg_config_t& c) {
         c.circle_loss_scale_m = std::numeric_limits<double>::quiet_NaN();
       }},
      {"line_loss_scale_m", [](artseg_config_t& c) { c.line_loss_scale_m = 0; }},
      {"revolute_min_swept_angle_rad", [](artseg_config_t& c) { c.revolute_min_swept_angle_rad = 4; }},
      {"revolute_max_radius_m", [](artseg_config_t& c) {
         c.revolute_max_radius_m = std::numeric_limits<double>::infinity();
       }},
      {"revolute_min_radius_m", [](artseg_config_t& c) { c.revolute_min_radius_m = 2.0; }},
      {"min_motion_m", [](artseg_config_t& c) { c.min_motion_m = -0.1; }},
      {"revolute_bow_scale_m", [](artseg_config_t& c) { c.revolute_bow_scale_m = 0.0; }},
      // Positive but so small that its square is 0 in double (the fuzzer's NaN alignment cost).
      {"icp_loss_scale_m", [](artseg_config_t& c) { c.icp_loss_scale_m = 1e-207; }},
      {"hand_loss_scale_m", [](artseg_config_t& c) { c.hand_loss_scale_m = 1e-7; }},
      {"hand_weight_c_m", [](artseg_config_t& c) { c.hand_weight_c_m = 1e-50; }},
      {"revolute_min_log_odds", [](artseg_config_t& c) { c.revolute_min_log_odds = -1.0; }},
  };
  (void)nan;
  for (const Case& c : cases) {
    artseg_config_t config;
    artseg_config_default(&config);
    c.spoil(config);
    artseg_status status;
    const std::string message = validate_message(config, &status);
    INFO(c.field << ": " << message);
    CHECK(status == ARTSEG_ERR_INVALID_CONFIG);
    CHECK(message.find(c.field) != std::string::npos);
  }
}

TEST_CASE("validate handles NULL config and NULL or tiny message buffers") {
  CHECK(artseg_config_validate(nullptr, nullptr, 0) == ARTSEG_ERR_NULL_ARGUMENT);
  artseg_config_t config;
  artseg_config_default(&config);
  config.ransac_iterations = 0;
  CHECK(artseg_config_validate(&config, nullptr, 0) == ARTSEG_ERR_INVALID_CONFIG);
  char tiny[4] = {'x', 'x', 'x', 'x'};
  CHECK(artseg_config_validate(&config, tiny, sizeof tiny) == ARTSEG_ERR_INVALID_CONFIG);
  CHECK(tiny[3] == '\0');
}

TEST_CASE("the smallest loss scales, static thresholds and hand-weight C are accepted, just below them refused") {
  artseg_config_t config;
  artseg_config_default(&config);
  config.icp_loss_scale_m = 1e-6;
  config.circle_loss_scale_m = 1e-6;
  config.line_loss_scale_m = 1e-6;
  config.hand_loss_scale_m = 1e-6;
  config.revolute_bow_scale_m = 1e-6;
  config.hand_weight_c_m = 0.001;
  CHECK(artseg_config_validate(&config, nullptr, 0) == ARTSEG_OK);
  config.static_min_threshold_m = 1e-4;
  config.static_sigma_factor = 0.01;
  CHECK(artseg_config_validate(&config, nullptr, 0) == ARTSEG_OK);
  for (double artseg_config_t::*scale : {&artseg_config_t::icp_loss_scale_m, &artseg_config_t::circle_loss_scale_m,
                                         &artseg_config_t::line_loss_scale_m, &artseg_config_t::hand_loss_scale_m,
                                         &artseg_config_t::revolute_bow_scale_m, &artseg_config_t::static_min_threshold_m,
                                         &artseg_config_t::static_sigma_factor, &artseg_config_t::hand_weight_c_m}) {
    artseg_config_t below = config;
    below.*scale *= 0.99;
    CHECK(artseg_config_validate(&below, nullptr, 0) == ARTSEG_ERR_INVALID_CONFIG);
    below.*scale = 5e-324;  // the smallest subnormal
    CHECK(artseg_config_validate(&below, nullptr, 0) == ARTSEG_ERR_INVALID_CONFIG);
  }
  config.revolute_bow_scale_m = 0.99e-6;
  CHECK(artseg_config_validate(&config, nullptr, 0) == ARTSEG_ERR_INVALID_CONFIG);
  config.revolute_bow_scale_m = 1e-6;
  config.hand_weight_c_m = 0.00099;
  CHECK(artseg_config_validate(&config, nullptr, 0) == ARTSEG_ERR_INVALID_CONFIG);
}
