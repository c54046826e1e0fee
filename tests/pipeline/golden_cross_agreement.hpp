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
    {"cabinet_door", 0, 2, {-0.0001692317259492165, 0.99999991136625632, -0.00038552315423179371}, {-0.29870188637432332, 0.00079874790407351466, 2.2029744769681865}},
    {"flush_drawer", 0, 1, {0.074809944734237535, -0.0017076182760004514, -0.99719634787171374}, {0, 0, 0}},
};

}  // namespace artseg::test::golden
