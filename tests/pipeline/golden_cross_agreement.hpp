// Golden values of test_cross_agreement.cpp: the estimator's joint on its
// constructed scenes, computed on x86-64. Generated, do not edit; regenerate with
//   ARTSEG_WRITE_GOLDEN=tests/pipeline/golden_cross_agreement.hpp build/dev/tests/pipeline/test_cross_agreement
#pragma once

namespace artseg::test::golden {

struct CrossAgreementJoint {
  const char* scene;
  int status;  // artseg_status
  int type;    // artseg_joint_type
  double direction[3];
  double point[3];
};

inline constexpr CrossAgreementJoint kCrossAgreement[] = {
    {"cabinet_door", 0, 2, {-0.00086167666849241292, 0.99999777522504496, -0.0019253722443808995}, {-0.29239709697944521, 0.0040106418026691184, 2.2139015708447647}},
    {"flush_drawer", 0, 1, {0.099069636178112264, -1.85251465448668e-05, -0.99508050269531245}, {0, 0, 0}},
};

}  // namespace artseg::test::golden
