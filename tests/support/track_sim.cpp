#include "support/track_sim.hpp"

#include <cmath>

#include "util/random.hpp"

namespace artseg::test {

namespace {

constexpr double kPi = 3.14159265358979323846;
constexpr int kWobbleHarmonics = 3;
constexpr int kWobbleGridSteps = 200;  // resolution of the amplitude normalisation

// The simulator's draws, one per statement (argument order is unspecified,
// util/random.hpp): vectors are drawn x, y, z; quaternions w, x, y, z.
class Draw {
 public:
  explicit Draw(uint64_t seed) : rng_(seed, 0x7ac5) {}
  double uniform(const SimRange& r) { return util::uniform(rng_, r.lo, r.hi); }
  size_t integer(const SimRange& r) {  // uniform in [lo, hi]
    const auto lo = static_cast<size_t>(r.lo);
    const auto hi = static_cast<size_t>(r.hi);
    return lo + util::below(rng_, hi - lo + 1);
  }
  size_t below(size_t n) { return util::below(rng_, n); }
  double normal() { return normal_(rng_); }
  Vec3 normal3() {
    const double x = normal();
    const double y = normal();
    const double z = normal();
    return Vec3(x, y, z);
  }
  Vec3 uniform3(const SimRange& r) {
    const double x = uniform(r);
    const double y = uniform(r);
    const double z = uniform(r);
    return Vec3(x, y, z);
  }
  Vec3 unit3() {
    Vec3 v;
    do {
      v = normal3();
    } while (v.norm() < 1e-6);
    return v.normalized();
  }
  Mat3 rotation() {  // uniform: a normalised 4-D Gaussian quaternion
    const double w = normal();
    const Vec3 xyz = normal3();
    Eigen::Quaterniond q(w, xyz.x(), xyz.y(), xyz.z());
    q.normalize();
    return q.toRotationMatrix();
  }

 private:
  util::Xoshiro256ss rng_;
  util::StandardNormal normal_;
};

struct Wobble {
  Vec3 amplitude[kWobbleHarmonics];
  Vec3 phase[kWobbleHarmonics];
  double scale = 1.0;

  Vec3 raw(double t) const {
    Vec3 w = Vec3::Zero();
    for (int k = 0; k < kWobbleHarmonics; ++k) {
      for (int a = 0; a < 3; ++a) {
        w(a) += amplitude[k](a) * std::sin((k + 1) * kPi * t + phase[k](a));
      }
    }
    return w;
  }
  Vec3 at(double t) const { return scale * (raw(t) - raw(0.0)); }
};

Wobble draw_wobble(Draw& draw, double max_drift_m) {
  Wobble w;
  for (int k = 0; k < kWobbleHarmonics; ++k) {
    w.amplitude[k] = draw.normal3() / static_cast<double>(k + 1);
    w.phase[k] = draw.uniform3({0, 2 * kPi});
  }
  double max_norm = 0.0;
  for (int i = 0; i <= kWobbleGridSteps; ++i) {
    const double t = static_cast<double>(i) / kWobbleGridSteps;
    max_norm = std::max(max_norm, (w.raw(t) - w.raw(0.0)).norm());
  }
  w.scale = max_norm > 0.0 ? max_drift_m / max_norm : 0.0;
  return w;
}

}  // namespace

const char* sim_kind_name(SimKind kind) {
  switch (kind) {
    case SimKind::kDoorArc: return "door arc";
    case SimKind::kDrawerPull: return "drawer pull";
    case SimKind::kNearlyStraight: return "nearly straight";
  }
  return "?";
}

std::vector<double> interleaved(const std::vector<Vec3>& points) {
  std::vector<double> xyz;
  xyz.reserve(3 * points.size());
  for (const Vec3& p : points) {
    xyz.push_back(p.x());
    xyz.push_back(p.y());
    xyz.push_back(p.z());
  }
  return xyz;
}

SimTrack simulate_track(const SimSpec& spec, uint64_t seed) {
  Draw draw(seed);
  SimTrack track;
  track.kind = spec.kind;
  const size_t n = draw.integer(spec.samples);
  track.still_samples = std::min(draw.integer(spec.still_samples), n - 2);
  const double ease = draw.uniform(spec.ease);
  track.noise_sigma_m = draw.uniform(spec.noise_sigma_m);
  track.wobble_m = draw.uniform(spec.wobble_m);

  // The path in the object's frame: hinge on the z axis / pull along x.
  double state_scale = 1.0;  // state at full progress (rad or m)
  switch (spec.kind) {
    case SimKind::kDoorArc:
      track.radius_m = draw.uniform(spec.door_radius_m);
      track.sweep_rad = draw.uniform(spec.door_sweep_deg) * kPi / 180.0;
      track.length_m = track.radius_m * track.sweep_rad;
      state_scale = track.sweep_rad;
      break;
    case SimKind::kDrawerPull:
      track.length_m = draw.uniform(spec.pull_length_m);
      state_scale = track.length_m;
      break;
    case SimKind::kNearlyStraight:
      track.length_m = draw.uniform(spec.pull_length_m);
      track.radius_m = draw.uniform(spec.straight_radius_m);
      track.sweep_rad = track.length_m / track.radius_m;
      state_scale = track.length_m;
      break;
  }
  auto path = [&](double s) -> Vec3 {
    if (spec.kind == SimKind::kDoorArc) {
      const double a = s * track.sweep_rad;
      return track.radius_m * Vec3(std::cos(a), std::sin(a), 0.0);
    }
    if (spec.kind == SimKind::kNearlyStraight) {
      // Starts at the origin heading along +x, curving toward +y.
      const double a = s * track.sweep_rad;
      return track.radius_m * Vec3(std::sin(a), 1.0 - std::cos(a), 0.0);
    }
    return Vec3(s * track.length_m, 0.0, 0.0);
  };
  const Wobble wobble = draw_wobble(draw, track.wobble_m);

  const Mat3 R_cam_obj = draw.rotation();
  const double x_cam_m = draw.uniform({-0.5, 0.5});
  const double y_cam_m = draw.uniform({-0.5, 0.5});
  const double z_cam_m = draw.uniform({1.0, 3.0});
  const Vec3 t_cam_obj(x_cam_m, y_cam_m, z_cam_m);
  if (spec.kind == SimKind::kDoorArc) {
    track.truth = geometry::Joint::revolute(R_cam_obj * Vec3::UnitZ(), t_cam_obj);
  } else {
    track.truth = geometry::Joint::prismatic(R_cam_obj * Vec3::UnitX());
  }

  const size_t moving = n - track.still_samples;
  track.points.resize(n);
  track.states.resize(n);
  track.is_outlier.assign(n, false);
  for (size_t i = 0; i < n; ++i) {
    const double t = i < track.still_samples
                         ? 0.0
                         : static_cast<double>(i - track.still_samples) / static_cast<double>(moving - 1);
    const double s = (1.0 - ease) * t + ease * 0.5 * (1.0 - std::cos(kPi * t));
    const Vec3 p_obj = path(s) + wobble.at(t) + track.noise_sigma_m * draw.normal3();
    track.points[i] = R_cam_obj * p_obj + t_cam_obj;
    track.states[i] = s * state_scale;
  }
  track.outliers = draw.integer(spec.outliers);
  for (size_t k = 0; k < track.outliers && n > 1; ++k) {
    const size_t i = 1 + draw.below(n - 1);
    const double jump_m = draw.uniform(spec.outlier_jump_m);  // then the direction
    track.points[i] += jump_m * draw.unit3();
    track.is_outlier[i] = true;
  }
  return track;
}

}  // namespace artseg::test
