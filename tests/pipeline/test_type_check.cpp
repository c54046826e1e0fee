// When the depth alignment checks the hand track's joint type (type_check.hpp):
// up to the configured track confidence, and a revolute track only on frames
// that came with the caller's person mask.
#include <catch2/catch.hpp>

#include "artseg/artseg.h"
#include "pipeline/settings.hpp"
#include "pipeline/type_check.hpp"

using artseg::geometry::JointType;
using artseg::pipeline::depth_checks_type;
using artseg::pipeline::TypeCheckSettings;

TEST_CASE("the depth checks either type of a masked recording up to the confidence limit", "[type_check]") {
  TypeCheckSettings settings;
  settings.max_confidence = 0.999;
  for (const JointType type : {JointType::kPrismatic, JointType::kRevolute}) {
    CHECK(depth_checks_type(type, 0.5, true, settings));
    CHECK(depth_checks_type(type, 0.975, true, settings));
    CHECK(depth_checks_type(type, 0.999, true, settings));
    CHECK_FALSE(depth_checks_type(type, 0.9995, true, settings));
  }
}

TEST_CASE("without person masks a revolute track keeps its type, a prismatic one is checked", "[type_check]") {
  TypeCheckSettings settings;
  settings.max_confidence = 0.999;
  // However unsure the revolute track: the arm's evidence is for prismatic.
  CHECK_FALSE(depth_checks_type(JointType::kRevolute, 0.5, false, settings));
  CHECK_FALSE(depth_checks_type(JointType::kRevolute, 0.975, false, settings));
  // A prismatic track may still be overruled by a clearly better revolute joint.
  CHECK(depth_checks_type(JointType::kPrismatic, 0.5, false, settings));
  CHECK(depth_checks_type(JointType::kPrismatic, 0.975, false, settings));
  CHECK_FALSE(depth_checks_type(JointType::kPrismatic, 0.9995, false, settings));
  // Switched back on, the confidence limit alone decides.
  settings.revolute_without_person_masks = true;
  CHECK(depth_checks_type(JointType::kRevolute, 0.975, false, settings));
  CHECK_FALSE(depth_checks_type(JointType::kRevolute, 0.9995, false, settings));
}

TEST_CASE("the default configuration checks a revolute track only on masked frames", "[type_check]") {
  artseg_config_t config;
  artseg_config_default(&config);
  const artseg::pipeline::EstimatorSettings settings = artseg::pipeline::make_settings(config);
  CHECK(settings.type_check.max_confidence == config.type_depth_check_max_confidence);
  CHECK_FALSE(settings.type_check.revolute_without_person_masks);
  CHECK(depth_checks_type(JointType::kRevolute, 0.9, true, settings.type_check));
  CHECK_FALSE(depth_checks_type(JointType::kRevolute, 0.9, false, settings.type_check));
  CHECK(depth_checks_type(JointType::kPrismatic, 0.9, false, settings.type_check));
}
