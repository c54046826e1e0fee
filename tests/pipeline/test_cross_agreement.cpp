// Cross-platform agreement (issue 4: "the aarch64 build under qemu gives the
// same type and axis within 1e-4 on a fixture"): the estimator on two
// constructed scenes (tests/support/mini_scene.hpp, exact and deterministic)
// against golden values computed on x86-64 and committed in
// golden_cross_agreement.hpp.
//
// Regenerate the golden header (on x86-64, dev preset) whenever the
// estimator's numbers change on purpose:
//   ARTSEG_WRITE_GOLDEN=tests/pipeline/golden_cross_agreement.hpp build/dev/tests/pipeline/test_cross_agreement
// The run then writes the header (and still checks against what it wrote).
#include <catch2/catch.hpp>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <string>
#include <vector>

#include "artseg/artseg.h"
#include "golden_cross_agreement.hpp"
#include "support/mini_scene.hpp"

namespace {

constexpr double kTolerance = 1e-4;  // issue 4; per component, direction (unit) and point (m)

struct Scene {
  const char* name;
  artseg::test::MiniScene scene;
  double last_state;
  int frames;
};

std::vector<Scene> scenes() {
  return {{"cabinet_door", artseg::test::cabinet_door(), 1.0, 14},
          {"flush_drawer", artseg::test::flush_drawer(artseg::Vec3(0.1, 0.0, -1.0)), 0.25, 14}};
}

struct Estimate {
  artseg_status status = ARTSEG_ERR_INTERNAL;
  artseg_result_t result{};
};

Estimate estimate(const Scene& s) {
  const artseg_camera_t camera = artseg::test::to_c_camera(s.scene.camera);
  artseg_estimator* estimator = nullptr;
  REQUIRE(artseg_create(nullptr, &camera, nullptr, 0, &estimator) == ARTSEG_OK);
  std::vector<uint16_t> depth;
  std::vector<uint8_t> part;
  s.scene.render(0.0, depth, part);
  REQUIRE(artseg_set_background(estimator, depth.data(), camera.width) == ARTSEG_OK);
  for (double state : artseg::test::eased_profile(s.last_state, s.frames)) {
    s.scene.render(state, depth, part);
    const std::vector<float> keypoints = s.scene.keypoints(state);
    REQUIRE(artseg_push_frame(estimator, depth.data(), camera.width, keypoints.data(), nullptr, 0, 0.0) == ARTSEG_OK);
  }
  Estimate out;
  out.status = artseg_estimate(estimator, &out.result);
  artseg_destroy(estimator);
  return out;
}

void write_golden(const std::string& path, const std::vector<Scene>& all, const std::vector<Estimate>& results) {
  std::FILE* file = std::fopen(path.c_str(), "w");
  REQUIRE(file != nullptr);
  std::fprintf(file,
               "// Golden values of test_cross_agreement.cpp: the estimator's joint on its\n"
               "// constructed scenes, computed on x86-64. Generated, do not edit; regenerate with\n"
               "//   ARTSEG_WRITE_GOLDEN=tests/pipeline/golden_cross_agreement.hpp build/dev/tests/pipeline/test_cross_agreement\n"
               "#pragma once\n\nnamespace artseg::test::golden {\n\n"
               "struct CrossAgreementJoint {\n"
               "  const char* scene;\n"
               "  int status;  // artseg_status\n"
               "  int type;    // artseg_joint_type\n"
               "  double direction[3];\n"
               "  double point[3];\n"
               "};\n\n"
               "inline constexpr CrossAgreementJoint kCrossAgreement[] = {\n");
  for (size_t k = 0; k < all.size(); ++k) {
    const artseg_result_t& r = results[k].result;
    std::fprintf(file, "    {\"%s\", %d, %d, {%.17g, %.17g, %.17g}, {%.17g, %.17g, %.17g}},\n", all[k].name,
                 static_cast<int>(results[k].status), static_cast<int>(r.type), r.axis_direction[0],
                 r.axis_direction[1], r.axis_direction[2], r.axis_point[0], r.axis_point[1], r.axis_point[2]);
  }
  std::fprintf(file, "};\n\n}  // namespace artseg::test::golden\n");
  REQUIRE(std::fclose(file) == 0);
}

}  // namespace

TEST_CASE("cross agreement: type and axis on the constructed scenes match the x86-64 golden values") {
  const std::vector<Scene> all = scenes();
  std::vector<Estimate> results;
  for (const Scene& s : all) results.push_back(estimate(s));
  if (const char* path = std::getenv("ARTSEG_WRITE_GOLDEN")) {
    write_golden(path, all, results);
    WARN("wrote " << path << ": rebuild and rerun to compare against it");
    return;
  }
  const auto& golden = artseg::test::golden::kCrossAgreement;
  REQUIRE(std::size(golden) == all.size());
  for (size_t k = 0; k < all.size(); ++k) {
    const artseg_result_t& r = results[k].result;
    const auto& g = golden[k];
    INFO("scene " << all[k].name);
    REQUIRE(std::string(g.scene) == all[k].name);
    REQUIRE(static_cast<int>(results[k].status) == g.status);
    CHECK(static_cast<int>(r.type) == g.type);
    double direction_diff = 0.0, point_diff = 0.0;
    for (int a = 0; a < 3; ++a) {
      direction_diff = std::max(direction_diff, std::abs(r.axis_direction[a] - g.direction[a]));
      point_diff = std::max(point_diff, std::abs(r.axis_point[a] - g.point[a]));
    }
    // The measured agreement, for the record (ctest -V shows it).
    std::printf("cross agreement: %s: largest difference from golden: direction %.3g, point %.3g m\n", all[k].name,
                direction_diff, point_diff);
    for (int a = 0; a < 3; ++a) {
      INFO("axis component " << a << ": direction " << r.axis_direction[a] << " vs " << g.direction[a]
                             << ", point " << r.axis_point[a] << " vs " << g.point[a]);
      CHECK(std::abs(r.axis_direction[a] - g.direction[a]) <= kTolerance);
      CHECK(std::abs(r.axis_point[a] - g.point[a]) <= kTolerance);
    }
  }
}
