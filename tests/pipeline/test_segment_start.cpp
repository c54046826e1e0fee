#include <catch2/catch.hpp>

#include <vector>

#include "pipeline/segment_start.hpp"

using artseg::align::JointEstimate;
using artseg::pipeline::segment_or_start_over;

namespace {

// Two joints told apart by their first frame's state: the aligned one (pulled
// off, 0.12 m) and the one the alignment started from (0.0 m).
JointEstimate joint_at(double state_m) {
  JointEstimate e;
  e.frame_count = 2;
  e.states_m_or_rad[1] = state_m;
  return e;
}

// Keeps 40 points from the start's state and `aligned_kept` from any other;
// records the states it was called with.
struct FakeSegment {
  size_t aligned_kept = 0;
  std::vector<double>* calls = nullptr;
  size_t operator()(const JointEstimate& e) const {
    calls->push_back(e.states_m_or_rad[1]);
    return e.states_m_or_rad[1] == 0.0 ? 40u : aligned_kept;
  }
};

}  // namespace

TEST_CASE("segment_or_start_over: an empty segmentation starts over from the alignment's start") {
  std::vector<double> calls;
  JointEstimate joint = joint_at(0.12);
  const JointEstimate start = joint_at(0.0);
  const size_t kept = segment_or_start_over(joint, start, true, FakeSegment{0, &calls});
  CHECK(kept == 40);
  CHECK(joint.states_m_or_rad[1] == 0.0);  // the start's joint goes on to the refinement
  REQUIRE(calls.size() == 2);
  CHECK(calls[0] == 0.12);
  CHECK(calls[1] == 0.0);
}

TEST_CASE("segment_or_start_over: a segmentation that keeps points keeps the aligned joint") {
  std::vector<double> calls;
  JointEstimate joint = joint_at(0.12);
  const size_t kept = segment_or_start_over(joint, joint_at(0.0), true, FakeSegment{25, &calls});
  CHECK(kept == 25);
  CHECK(joint.states_m_or_rad[1] == 0.12);
  CHECK(calls.size() == 1);
}

TEST_CASE("segment_or_start_over: switched off, an empty segmentation stays empty") {
  std::vector<double> calls;
  JointEstimate joint = joint_at(0.12);
  const size_t kept = segment_or_start_over(joint, joint_at(0.0), false, FakeSegment{0, &calls});
  CHECK(kept == 0);
  CHECK(joint.states_m_or_rad[1] == 0.12);
  CHECK(calls.size() == 1);
}
