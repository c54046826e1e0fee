// push_labels_ms counts a frame's whole labelling: in the proxy path (no
// person mask, PersonProxySettings::enabled) that is the proxy's own labels
// and growth as well as the person labels build_cloud adds.
#include <catch2/catch.hpp>

#include <vector>

#include "pipeline/estimator.hpp"
#include "pipeline/settings.hpp"
#include "support/mini_scene.hpp"

namespace {

// Every reading is 1 ms after the last: a stage's time is its clock readings' count.
double ticking_clock(void* user) {
  double& now_s = *static_cast<double*>(user);
  now_s += 0.001;
  return now_s;
}

// push_labels_ms over `frames` pushes of the flush drawer, without a person mask.
double labels_ms(bool proxy, int frames) {
  const artseg::test::MiniScene scene = artseg::test::flush_drawer();
  artseg_config_t config;
  artseg_config_default(&config);
  artseg::pipeline::EstimatorSettings settings = artseg::pipeline::make_settings(config);
  settings.person_proxy.enabled = proxy;
  const size_t bytes = artseg::pipeline::Estimator::arena_bytes(settings, scene.camera);
  std::vector<unsigned char> memory(bytes + 64);
  artseg::pipeline::Estimator estimator(settings, scene.camera, 0.001, artseg::Arena(memory.data(), memory.size()));
  double now_s = 0.0;
  estimator.set_clock(artseg::pipeline::Clock{&ticking_clock, &now_s});
  std::vector<uint16_t> depth;
  std::vector<uint8_t> part;
  scene.render(0.0, depth, part);
  REQUIRE(estimator.set_background(depth.data(), static_cast<size_t>(scene.camera.width)) == ARTSEG_OK);
  for (int f = 0; f < frames; ++f) {
    const double state = 0.01 * f;
    scene.render(state, depth, part);
    const std::vector<float> keypoints = scene.keypoints(state);
    REQUIRE(estimator.push_frame(depth.data(), static_cast<size_t>(scene.camera.width), keypoints.data(), nullptr, 0,
                                 0.0) == ARTSEG_OK);
  }
  artseg_result_t result{};
  estimator.estimate(result);
  return result.timing.push_labels_ms;
}

}  // namespace

TEST_CASE("push_labels_ms counts the person proxy's labelling") {
  const int frames = 4;
  const double without = labels_ms(false, frames);
  const double with_proxy = labels_ms(true, frames);
  // One labelling a frame (and the background's) without the proxy; the
  // proxy adds its own, one more tick a frame.
  CHECK(without > 0.0);
  CHECK(with_proxy == Approx(without + 1.0 * frames).margin(1e-6));
}
