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
    {"cabinet_door", 0, 2, {-0.00022812055248683336, 0.99999982153317113, -0.00055217265361316096}, {-0.29860462964590095, 0.0011484133494430847, 2.2031713986901238}},
    {"flush_drawer", 0, 1, {0.098697270733658082, -1.098090612811478e-09, -0.99511750499613216}, {0, 0, 0}},
};

}  // namespace artseg::test::golden
