#include <catch2/catch.hpp>

#include "track/hand_gate.hpp"

using artseg::Vec3;
using artseg::track::HandGate;

TEST_CASE("the gate rejects a one-frame jump and keeps a steady motion") {
  HandGate gate(0.3);
  for (int k = 0; k < 10; ++k) CHECK(gate.accept(Vec3(0.02 * k, 0.0, 2.0)));
  CHECK_FALSE(gate.accept(Vec3(0.6, 0.0, 2.9)));  // the detector jumped to the wall
  CHECK(gate.accept(Vec3(0.2, 0.0, 2.0)));        // and came back
}

TEST_CASE("a run of rejections restarts the gate (the track began on an outlier)") {
  HandGate gate(0.3);
  CHECK(gate.accept(Vec3(1.0, 1.0, 3.0)));  // outlier first
  CHECK(gate.accept(Vec3(1.0, 1.0, 3.0)));
  CHECK_FALSE(gate.accept(Vec3(0.0, 0.0, 2.0)));
  CHECK_FALSE(gate.accept(Vec3(0.01, 0.0, 2.0)));
  CHECK(gate.accept(Vec3(0.02, 0.0, 2.0)));  // third in a row: accepted, gate restarted
  CHECK(gate.accept(Vec3(0.03, 0.0, 2.0)));
  CHECK(gate.accept(Vec3(0.04, 0.0, 2.0)));
  CHECK_FALSE(gate.accept(Vec3(1.0, 1.0, 3.0)));
}
