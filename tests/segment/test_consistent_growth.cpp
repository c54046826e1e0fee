#include <catch2/catch.hpp>

#include <cmath>
#include <limits>
#include <vector>

#include "geometry/joint.hpp"
#include "segment/consistent_growth.hpp"
#include "support/cloud_builder.hpp"
#include "support/mini_scene.hpp"
#include "support/test_camera.hpp"

using artseg::Mat3;
using artseg::Span;
using artseg::Vec3;
using artseg::cloud::Vec3f;
using namespace artseg::segment;

namespace {

// What a pixel sees: its depth (0 = nothing) and the id of what it hit.
struct Hit {
  double depth_m = 0.0;
  int id = -1;
};

// Primitives of a swivel chair in world coordinates (z up, the turning axis
// is the z axis): vertical cylinders (a disc seat, a gas column) and boxes.
struct Primitive {
  enum Kind { kCylinder, kBox } kind;
  Vec3 low, high;  // a box's corners; a cylinder: (r, 0, z0) .. (r, 0, z1)
  bool moving;
};

// The entry distance t > 0 of the ray o + t d into the primitive, or infinity.
double intersect(const Primitive& p, const Vec3& o, const Vec3& d) {
  const double none = std::numeric_limits<double>::infinity();
  if (p.kind == Primitive::kBox) {
    double t_near = 0.0, t_far = none;
    for (int a = 0; a < 3; ++a) {
      if (std::abs(d[a]) < 1e-12) {
        if (o[a] < p.low[a] || o[a] > p.high[a]) return none;
        continue;
      }
      double t0 = (p.low[a] - o[a]) / d[a], t1 = (p.high[a] - o[a]) / d[a];
      if (t0 > t1) std::swap(t0, t1);
      t_near = std::max(t_near, t0);
      t_far = std::min(t_far, t1);
      if (t_near > t_far) return none;
    }
    return t_near > 0.0 ? t_near : none;
  }
  const double r = p.low.x(), z0 = p.low.z(), z1 = p.high.z();
  double best = none;
  // The side.
  const double a = d.x() * d.x() + d.y() * d.y();
  const double b = 2.0 * (o.x() * d.x() + o.y() * d.y());
  const double c = o.x() * o.x() + o.y() * o.y() - r * r;
  const double disc = b * b - 4.0 * a * c;
  if (a > 1e-12 && disc >= 0.0) {
    const double t = (-b - std::sqrt(disc)) / (2.0 * a);
    const double z = o.z() + t * d.z();
    if (t > 0.0 && z >= z0 && z <= z1) best = t;
  }
  // The caps.
  for (double zc : {z0, z1}) {
    if (std::abs(d.z()) < 1e-12) continue;
    const double t = (zc - o.z()) / d.z();
    const Vec3 q = o + t * d;
    if (t > 0.0 && q.x() * q.x() + q.y() * q.y() <= r * r) best = std::min(best, t);
  }
  return best;
}

// A camera looking at the scene from `eye`, with depth images of the scene
// turned about the world z axis, and the clouds the growth works on.
struct TurningScene {
  std::vector<Primitive> primitives;
  // 0.55 cm a pixel at 1.9 m: the seat top, seen 30 degrees off its plane, is
  // sampled finer than the clustering tolerance.
  artseg::geometry::PinholeCamera camera = artseg::test::centred_camera(384, 288, 340.0);
  Mat3 R_cam_world;
  Vec3 eye_world;
  artseg::geometry::Joint joint;  // camera frame
  std::vector<double> states = {0.0, 0.3, 0.6, 0.9, 1.2, 1.4};
  std::vector<std::vector<uint16_t>> depth_mm;
  std::vector<artseg::test::OwnedCloud> clouds;  // one per state
  std::vector<int> reference_id;                 // per reference point, what it lies on
  artseg::align::JointEstimate estimate;

  void look(const Vec3& eye, const Vec3& target) {
    eye_world = eye;
    const Vec3 z = (target - eye).normalized();
    const Vec3 x = z.cross(Vec3::UnitZ()).normalized();
    const Vec3 y = z.cross(x);
    R_cam_world.row(0) = x.transpose();
    R_cam_world.row(1) = y.transpose();
    R_cam_world.row(2) = z.transpose();
    joint = artseg::geometry::Joint::revolute(R_cam_world * Vec3::UnitZ(), R_cam_world * (-eye));
  }

  Hit cast(int u, int v, double state) const {
    const Vec3 ray_cam = camera.back_project(u, v, 1.0);  // z = 1: t is the depth
    const artseg::geometry::RigidMotion back = artseg::geometry::joint_motion(joint, state).inverse();
    Hit hit;
    double best = std::numeric_limits<double>::infinity();
    for (size_t i = 0; i < primitives.size(); ++i) {
      const Primitive& p = primitives[i];
      // A moving primitive sees the ray moved back (in the camera frame, then to the world).
      const Vec3 o_cam = p.moving ? back.apply(Vec3::Zero()) : Vec3::Zero();
      const Vec3 d_cam = p.moving ? back.apply_to_direction(ray_cam) : ray_cam;
      const double t = intersect(p, R_cam_world.transpose() * o_cam + eye_world, R_cam_world.transpose() * d_cam);
      if (t < best) {
        best = t;
        hit.id = static_cast<int>(i);
      }
    }
    if (std::isfinite(best) && best < 8.0) hit.depth_m = best;
    return hit;
  }

  // Renders every state; the clouds hold every pixel's point with its normal
  // from the depth image (the neighbour of the smaller depth step on each side).
  void render() {
    const int w = camera.width, h = camera.height;
    for (double state : states) {
      std::vector<Hit> hits(static_cast<size_t>(w * h));
      depth_mm.emplace_back(hits.size(), 0);
      for (int v = 0; v < h; ++v) {
        for (int u = 0; u < w; ++u) {
          const size_t k = static_cast<size_t>(v * w + u);
          hits[k] = cast(u, v, state);
          depth_mm.back()[k] = static_cast<uint16_t>(std::lround(hits[k].depth_m * 1000.0));
        }
      }
      const std::vector<uint16_t>& depth = depth_mm.back();
      const auto point = [&](int u, int v) {
        return camera.back_project(u, v, depth[static_cast<size_t>(v * w + u)] * 1e-3);
      };
      const auto step = [&](int u, int v, int du, int dv) {
        const auto at = [&](int a, int b) {
          return a >= 0 && b >= 0 && a < w && b < h && depth[static_cast<size_t>(b * w + a)] != 0;
        };
        const bool plus = at(u + du, v + dv), minus = at(u - du, v - dv);
        if (!plus && !minus) return Vec3(Vec3::Zero());
        const Vec3 p = point(u, v);
        const Vec3 forward = plus ? Vec3(point(u + du, v + dv) - p) : Vec3(Vec3::Zero());
        const Vec3 backward = minus ? Vec3(p - point(u - du, v - dv)) : Vec3(Vec3::Zero());
        if (!minus) return forward;
        if (!plus) return backward;
        return std::abs(forward.z()) <= std::abs(backward.z()) ? forward : backward;
      };
      clouds.emplace_back();
      for (int v = 0; v < h; ++v) {
        for (int u = 0; u < w; ++u) {
          const size_t k = static_cast<size_t>(v * w + u);
          if (depth[k] == 0) continue;
          const Vec3 p = point(u, v);
          Vec3 n = step(u, v, 1, 0).cross(step(u, v, 0, 1));
          n = n.norm() > 1e-12 ? Vec3(n.normalized()) : Vec3(Vec3::Zero());
          if (n.dot(p) > 0.0) n = -n;  // toward the camera
          clouds.back().add(p.cast<float>(), n.cast<float>(), false);
          if (state == 0.0) reference_id.push_back(hits[k].id);
        }
      }
    }
    for (auto& c : clouds) c.finish(0.01f);
    estimate.joint = joint;
    estimate.frame_count = static_cast<int>(states.size());
    for (size_t k = 0; k < states.size(); ++k) estimate.states_m_or_rad[k] = states[k];
  }

  // Reference point k in world coordinates.
  Vec3 world(size_t k) const {
    return R_cam_world.transpose() * clouds[0].positions[k].cast<double>() + eye_world;
  }

  std::vector<uint8_t> seeds(int id) const {
    std::vector<uint8_t> flags(reference_id.size(), 0);
    for (size_t k = 0; k < flags.size(); ++k) flags[k] = reference_id[k] == id ? 1 : 0;
    return flags;
  }

  size_t grow(std::vector<uint8_t>& flags, const ConsistentGrowSettings& settings = {}) const {
    std::vector<FrameImage> images(states.size());
    std::vector<const artseg::cloud::FrameCloud*> frames;
    for (size_t f = 0; f < states.size(); ++f) {
      images[f].depth = artseg::cloud::DepthView{depth_mm[f].data(), camera.width, camera.height,
                                                 static_cast<size_t>(camera.width), 0.001};
      frames.push_back(&clouds[f].cloud);
    }
    std::vector<int32_t> decided(flags.size());
    std::vector<uint32_t> queue(flags.size());
    return grow_consistent_with_motion(
        Span<const artseg::cloud::FrameCloud* const>(frames.data(), frames.size()), estimate,
        Visibility{&camera, Span<const FrameImage>(images.data(), images.size())}, artseg::cloud::LabelSettings{},
        ClusterSettings{}, settings, 0.035,
        ClusterScratch{Span<int32_t>(decided.data(), decided.size()), Span<uint32_t>(queue.data(), queue.size())},
        Span<uint8_t>(flags.data(), flags.size()));
  }

  // How many reference points on `id`, and how many of them flags holds.
  std::pair<size_t, size_t> count(const std::vector<uint8_t>& flags, int id) const {
    size_t total = 0, taken = 0;
    for (size_t k = 0; k < flags.size(); ++k) {
      if (reference_id[k] != id) continue;
      ++total;
      taken += flags[k];
    }
    return {total, taken};
  }
};

// The chair: a floor, a static gas column of radius 5 cm (within the column
// bound), a disc seat of radius 25 cm on it and a back rest standing on the
// seat's rim, turned about the column's axis.
enum ChairPart { kFloor = 0, kColumn = 1, kSeat = 2, kBackRest = 3 };

TurningScene swivel_chair(const Vec3& eye, const Vec3& target = Vec3(0, 0, 0.45)) {
  TurningScene s;
  s.primitives = {
      {Primitive::kBox, Vec3(-3, -3, -0.01), Vec3(3, 3, 0.0), false},
      {Primitive::kCylinder, Vec3(0.05, 0, 0.0), Vec3(0.05, 0, 0.40), false},
      {Primitive::kCylinder, Vec3(0.25, 0, 0.40), Vec3(0.25, 0, 0.48), true},
      {Primitive::kBox, Vec3(-0.2, 0.17, 0.48), Vec3(0.2, 0.22, 0.9), true},
  };
  s.look(eye, target);
  s.render();
  return s;
}

// The chair with an armrest: a bar 8 cm above the seat's top and 7 cm in
// front of the back rest, joined to neither (the posts the 1.5 cm voxels miss).
constexpr int kArmrest = 4;

TurningScene chair_with_armrest(const Vec3& eye) {
  TurningScene s;
  s.primitives = {
      {Primitive::kBox, Vec3(-3, -3, -0.01), Vec3(3, 3, 0.0), false},
      {Primitive::kCylinder, Vec3(0.05, 0, 0.0), Vec3(0.05, 0, 0.40), false},
      {Primitive::kCylinder, Vec3(0.25, 0, 0.40), Vec3(0.25, 0, 0.48), true},
      {Primitive::kBox, Vec3(-0.2, 0.17, 0.48), Vec3(0.2, 0.22, 0.9), true},
      {Primitive::kBox, Vec3(0.16, -0.15, 0.56), Vec3(0.22, 0.10, 0.59), true},
  };
  s.look(eye, Vec3(0, 0, 0.45));
  s.render();
  return s;
}

// Renders the mini scene at each of the states into depth_mm and calls
// visit(f, p, on_part) for every pixel of frame f that measured
// something: p its point (camera frame, metres), on_part whether it is the part.
template <typename Visit>
void render_frames(const artseg::test::MiniScene& scene, const std::vector<double>& states,
                   std::vector<std::vector<uint16_t>>& depth_mm, const Visit& visit) {
  depth_mm.assign(states.size(), {});
  for (size_t f = 0; f < states.size(); ++f) {
    std::vector<uint8_t> part;
    scene.render(states[f], depth_mm[f], part);
    for (int v = 0; v < scene.camera.height; ++v) {
      for (int u = 0; u < scene.camera.width; ++u) {
        const size_t k = static_cast<size_t>(v * scene.camera.width + u);
        if (depth_mm[f][k] == 0) continue;
        visit(f, scene.camera.back_project(u, v, depth_mm[f][k] * 1e-3), part[k] != 0);
      }
    }
  }
}

}  // namespace

TEST_CASE("growth consistent with the motion: across a gap to an armrest, not to the floor") {
  const TurningScene chair = chair_with_armrest(Vec3(0.6, -1.8, 1.5));
  const std::vector<uint8_t> seeds = chair.seeds(kBackRest);
  REQUIRE(chair.count(seeds, kBackRest).second > 100);
  REQUIRE(chair.count(seeds, kArmrest).first > 100);
  // Connected points only: the seat, not the armrest.
  ConsistentGrowSettings connected;
  connected.gap_m = 0.0;
  std::vector<uint8_t> flags = seeds;
  chair.grow(flags, connected);
  CAPTURE(chair.count(flags, kArmrest).first, chair.count(flags, kSeat).first);
  CHECK(chair.count(flags, kSeat).second >= (chair.count(flags, kSeat).first * 9) / 10);
  CHECK(chair.count(flags, kArmrest).second == 0);
  // Across the gap: the armrest's points, which the frames judge, too (most
  // of them: its top and front; 212 of 278, the rest on its narrow sides and
  // outline, where the normals from the depth image are off); still not the
  // column or the floor (40 cm under the seat).
  flags = seeds;
  chair.grow(flags);
  CAPTURE(chair.count(flags, kArmrest).second);
  CHECK(chair.count(flags, kArmrest).second >= (chair.count(flags, kArmrest).first * 2) / 3);
  CHECK(chair.count(flags, kSeat).second >= (chair.count(flags, kSeat).first * 9) / 10);
  CHECK(chair.count(flags, kColumn).second == 0);
  CHECK(chair.count(flags, kFloor).second == 0);
}

TEST_CASE("growth consistent with the motion: a turning seat, not its column or the floor") {
  // From above and in front: the seat's top and front rim are seen, the back rest behind them.
  const TurningScene chair = swivel_chair(Vec3(0.6, -1.8, 1.5));
  std::vector<uint8_t> flags = chair.seeds(kBackRest);
  const auto [back_total, back_seeds] = chair.count(flags, kBackRest);
  REQUIRE(back_seeds > 100);
  const size_t added = chair.grow(flags);
  const auto [seat_total, seat_taken] = chair.count(flags, kSeat);
  const auto [column_total, column_taken] = chair.count(flags, kColumn);
  const auto [floor_total, floor_taken] = chair.count(flags, kFloor);
  REQUIRE(seat_total > 500);
  REQUIRE(floor_total > 1000);
  CHECK(added == seat_taken);
  // The rest: the seat's outline, where the normals from the depth image are
  // off (2824 of 3054 taken).
  CHECK(seat_taken >= (seat_total * 9) / 10);
  // The middle, within 2.3 cm of the axis, that no frame moved 3 cm, is taken
  // too: it continues the seat's top.
  size_t middle_total = 0, middle_taken = 0;
  for (size_t k = 0; k < flags.size(); ++k) {
    const Vec3 w = chair.world(k);
    if (chair.reference_id[k] != kSeat || std::hypot(w.x(), w.y()) > 0.02) continue;
    ++middle_total;
    middle_taken += flags[k];
  }
  CHECK(middle_total > 5);
  CHECK(middle_taken == middle_total);
  CHECK(column_taken == 0);
  CHECK(floor_taken == 0);
  (void)back_total;
  (void)column_total;
}

TEST_CASE("growth consistent with the motion: the coaxial column is bounded by its radius") {
  // From low down and close (the underside seen 30 degrees off its plane):
  // the seat's rim, its underside and the column under it, connected where
  // they meet; the column maps onto itself like the seat. The seed: the rim.
  const TurningScene chair = swivel_chair(Vec3(0.7, 0.0, 0.05), Vec3(0, 0, 0.35));
  std::vector<uint8_t> flags(chair.reference_id.size(), 0);
  for (size_t k = 0; k < flags.size(); ++k) {
    const Vec3 w = chair.world(k);
    flags[k] = chair.reference_id[k] == kSeat && std::hypot(w.x(), w.y()) > 0.23 ? 1 : 0;
  }
  REQUIRE(chair.count(flags, kSeat).second > 100);
  std::vector<uint8_t> bounded = flags;
  chair.grow(bounded);
  CAPTURE(chair.count(bounded, kSeat).first, chair.count(bounded, kColumn).first);
  CHECK(chair.count(bounded, kSeat).second >= chair.count(bounded, kSeat).first / 2);
  CHECK(chair.count(bounded, kColumn).second == 0);
  CHECK(chair.count(bounded, kFloor).second == 0);
  // Without the column bound the growth goes down the column: the bound is what stops it.
  ConsistentGrowSettings unbounded;
  unbounded.column_max_radius_m = 0.0;
  std::vector<uint8_t> leaked = flags;
  chair.grow(leaked, unbounded);
  CAPTURE(chair.count(leaked, kSeat).second, chair.count(leaked, kColumn).second);
  CHECK(chair.count(leaked, kColumn).second > 20);
}

TEST_CASE("growth consistent with the motion: a door takes nothing of its wall") {
  artseg::test::MiniScene scene = artseg::test::cabinet_door();
  const std::vector<double> states = {0.0, 0.3, 0.6, 0.9, 1.2};
  std::vector<std::vector<uint16_t>> depth_mm;
  std::vector<artseg::test::OwnedCloud> clouds(states.size()), turned(states.size());
  std::vector<bool> on_door;
  render_frames(scene, states, depth_mm, [&](size_t f, const Vec3& p, bool on_part) {
    // Box faces seen from the camera: the door, carcass and wall face it.
    clouds[f].add(p.cast<float>(), Vec3f(0, 0, -1), false);
    // The same with the door's normal turned by its state.
    const Vec3 door_normal = artseg::geometry::joint_motion(scene.joint, states[f]).rotation * Vec3(0, 0, -1);
    turned[f].add(p.cast<float>(), on_part ? door_normal.cast<float>() : Vec3f(0, 0, -1), false);
    if (f == 0) on_door.push_back(on_part);
  });
  for (size_t f = 0; f < states.size(); ++f) {
    clouds[f].finish(0.01f);
    turned[f].finish(0.01f);
  }
  artseg::align::JointEstimate estimate;
  estimate.joint = scene.joint;
  estimate.frame_count = static_cast<int>(states.size());
  for (size_t k = 0; k < states.size(); ++k) estimate.states_m_or_rad[k] = states[k];
  // The whole door is the seed: the growth can only go beyond it.
  std::vector<uint8_t> seeds(on_door.size(), 0);
  for (size_t k = 0; k < seeds.size(); ++k) seeds[k] = on_door[k] ? 1 : 0;

  std::vector<FrameImage> images(states.size());
  std::vector<const artseg::cloud::FrameCloud*> frames, turned_frames;
  for (size_t f = 0; f < states.size(); ++f) {
    images[f].depth = artseg::cloud::DepthView{depth_mm[f].data(), scene.camera.width, scene.camera.height,
                                               static_cast<size_t>(scene.camera.width), 0.001};
    frames.push_back(&clouds[f].cloud);
    turned_frames.push_back(&turned[f].cloud);
  }
  const auto grow = [&](std::vector<uint8_t>& flags, const ConsistentGrowSettings& settings,
                        bool turned_normals = false) {
    const std::vector<const artseg::cloud::FrameCloud*>& used = turned_normals ? turned_frames : frames;
    std::vector<int32_t> decided(flags.size());
    std::vector<uint32_t> queue(flags.size());
    return grow_consistent_with_motion(
        Span<const artseg::cloud::FrameCloud* const>(used.data(), used.size()), estimate,
        Visibility{&scene.camera, Span<const FrameImage>(images.data(), images.size())},
        artseg::cloud::LabelSettings{}, ClusterSettings{}, settings, 0.035,
        ClusterScratch{Span<int32_t>(decided.data(), decided.size()), Span<uint32_t>(queue.data(), queue.size())},
        Span<uint8_t>(flags.data(), flags.size()));
  };
  // A hinged part gets only its rim: here none (the carcass and the wall
  // around the door move off themselves).
  std::vector<uint8_t> flags = seeds;
  CHECK(grow(flags, ConsistentGrowSettings{}) == 0);
  CHECK(flags == seeds);
  {
    // The door without its outline (a 3 cm band), its normals turned with it
    // in the frames: one ring of the band, the points within the clustering
    // tolerance (1.6 cm) of the seeds, comes back; not the rest of the band,
    // nor the carcass. The whole door as the seed takes nothing either.
    std::vector<uint8_t> whole = seeds;
    CHECK(grow(whole, ConsistentGrowSettings{}, true) == 0);
    std::vector<uint8_t> inner(seeds.size(), 0);
    const auto door_distance = [&](size_t k) {  // from the seeds' rectangle, in the door's plane
      const Vec3f& p = clouds[0].positions[k];
      return std::max({std::abs(p.x()) - 0.27f, std::abs(p.y()) - 0.37f, 0.0f});
    };
    for (size_t k = 0; k < seeds.size(); ++k) inner[k] = on_door[k] && door_distance(k) == 0.0f ? 1 : 0;
    std::vector<uint8_t> rim = inner;
    const size_t added = grow(rim, ConsistentGrowSettings{}, true);
    size_t near_total = 0, near_taken = 0, far_taken = 0, off_door = 0;
    for (size_t k = 0; k < seeds.size(); ++k) {
      if (inner[k] != 0) continue;
      if (!on_door[k]) {
        off_door += rim[k];
        continue;
      }
      const float distance = door_distance(k);
      if (distance > 0.0f && distance < 0.012f && clouds[0].positions[k].x() > -0.15f) {  // away from the hinge
        ++near_total;
        near_taken += rim[k];
      }
      if (distance > 0.02f) far_taken += rim[k];
    }
    CAPTURE(added, near_total, near_taken, far_taken, off_door);
    CHECK(near_total > 20);
    CHECK(near_taken >= (near_total * 9) / 10);
    CHECK(far_taken == 0);
    CHECK(off_door == 0);
    // Without the rim rule a hinged part is not grown at all.
    ConsistentGrowSettings no_rim;
    no_rim.hinged_rim = false;
    rim = inner;
    CHECK(grow(rim, no_rim, true) == 0);
    CHECK(rim == inner);
  }
  // Nor, with that rule off, into the carcass or the wall: they move off themselves.
  ConsistentGrowSettings ungated;
  ungated.hinged_min_fraction = 2.0;
  flags = seeds;
  CHECK(grow(flags, ungated) == 0);
  CHECK(flags == seeds);
}

TEST_CASE("growth consistent with the motion: nothing without a seed, a frame that moved, or (faces off) a revolute joint") {
  const TurningScene chair = swivel_chair(Vec3(0.6, -1.8, 1.5));
  const std::vector<uint8_t> seeds = chair.seeds(kBackRest);
  {
    std::vector<uint8_t> flags(seeds.size(), 0);
    CHECK(chair.grow(flags) == 0);
  }
  {
    TurningScene still = chair;
    for (size_t f = 1; f < still.states.size(); ++f) still.estimate.states_m_or_rad[f] = 0.01;  // under min_motion
    std::vector<uint8_t> flags = seeds;
    CHECK(still.grow(flags) == 0);
  }
  {
    TurningScene slid = chair;
    slid.estimate.joint = artseg::geometry::Joint::prismatic(chair.joint.direction);
    std::vector<uint8_t> flags = seeds;
    ConsistentGrowSettings faces_off;
    faces_off.prismatic_faces = false;
    CHECK(slid.grow(flags, faces_off) == 0);
    CHECK(flags == seeds);
  }
}

TEST_CASE("growth consistent with the motion: the seat's side that the turn takes from the camera") {
  // From in front, a little above the seat: its rim is seen from 75 degrees
  // left to 75 degrees right of the view. The turn (positive, about +z) takes
  // the rim's right part away from the camera: a point within ~35 degrees of
  // its right silhouette is seen by at most one frame that moved it (0.3 rad
  // later), by none that far on; the rest lands in two frames or more.
  const TurningScene chair = swivel_chair(Vec3(0.0, -1.5, 1.1));
  const std::vector<uint8_t> seeds = chair.seeds(kBackRest);
  REQUIRE(chair.count(seeds, kBackRest).second > 100);
  // The rim's right part: azimuth (from +x, counter-clockwise) -50 .. -15
  // degrees; the camera looks from -90.
  const auto right_rim = [&](const std::vector<uint8_t>& flags) {
    size_t total = 0, taken = 0;
    for (size_t k = 0; k < flags.size(); ++k) {
      const Vec3 w = chair.world(k);
      if (chair.reference_id[k] != kSeat || std::hypot(w.x(), w.y()) < 0.24 || w.z() > 0.475) continue;
      const double azimuth_deg = std::atan2(w.y(), w.x()) * 180.0 / M_PI;
      if (azimuth_deg < -50.0 || azimuth_deg > -15.0) continue;
      ++total;
      taken += flags[k];
    }
    return std::make_pair(total, taken);
  };
  ConsistentGrowSettings judged_only;
  judged_only.continue_unjudged = false;
  std::vector<uint8_t> before = seeds;
  chair.grow(before, judged_only);
  std::vector<uint8_t> after = seeds;
  chair.grow(after);
  const auto [rim_total, rim_before] = right_rim(before);
  const auto rim_after = right_rim(after).second;
  CAPTURE(rim_total, rim_before, rim_after, chair.count(before, kSeat).second, chair.count(after, kSeat).second,
          chair.count(after, kSeat).first);
  REQUIRE(rim_total > 50);
  // Without the rule none of it (0 of 212), with it nearly all (205).
  CHECK(rim_before < rim_total / 2);
  CHECK(rim_after >= (rim_total * 9) / 10);
  CHECK(chair.count(after, kColumn).second == 0);
  CHECK(chair.count(after, kFloor).second == 0);
}

TEST_CASE("growth consistent with the motion: a pulled drawer's front rim, not the cabinet face around it") {
  // The flush drawer pulled straight toward the camera; every surface the
  // camera sees faces it (normal -z). The seed is the front without a 3 cm
  // band along its outline (where the segmentation leaves a front's rim out).
  const artseg::test::MiniScene scene = artseg::test::flush_drawer();
  const std::vector<double> states = {0.0, 0.05, 0.1, 0.15, 0.2};
  std::vector<std::vector<uint16_t>> depth_mm;
  std::vector<artseg::test::OwnedCloud> clouds(states.size());
  std::vector<bool> on_drawer;
  render_frames(scene, states, depth_mm, [&](size_t f, const Vec3& p, bool on_part) {
    clouds[f].add(p.cast<float>(), Vec3f(0, 0, -1), false);
    if (f == 0) on_drawer.push_back(on_part);
  });
  for (auto& cloud : clouds) cloud.finish(0.01f);
  artseg::align::JointEstimate estimate;
  estimate.joint = scene.joint;
  estimate.frame_count = static_cast<int>(states.size());
  for (size_t k = 0; k < states.size(); ++k) estimate.states_m_or_rad[k] = states[k];
  std::vector<FrameImage> images(states.size());
  std::vector<const artseg::cloud::FrameCloud*> frames;
  for (size_t f = 0; f < states.size(); ++f) {
    images[f].depth = artseg::cloud::DepthView{depth_mm[f].data(), scene.camera.width, scene.camera.height,
                                               static_cast<size_t>(scene.camera.width), 0.001};
    frames.push_back(&clouds[f].cloud);
  }
  const auto grow = [&](std::vector<uint8_t>& flags, const ConsistentGrowSettings& settings) {
    std::vector<int32_t> decided(flags.size());
    std::vector<uint32_t> queue(flags.size());
    return grow_consistent_with_motion(
        Span<const artseg::cloud::FrameCloud* const>(frames.data(), frames.size()), estimate,
        Visibility{&scene.camera, Span<const FrameImage>(images.data(), images.size())},
        artseg::cloud::LabelSettings{}, ClusterSettings{}, settings, 0.035,
        ClusterScratch{Span<int32_t>(decided.data(), decided.size()), Span<uint32_t>(queue.data(), queue.size())},
        Span<uint8_t>(flags.data(), flags.size()));
  };
  std::vector<uint8_t> seeds(on_drawer.size(), 0);
  size_t rim_total = 0;
  for (size_t k = 0; k < seeds.size(); ++k) {
    const Vec3f& p = clouds[0].positions[k];
    const bool inner = std::abs(p.x()) <= 0.19f && std::abs(p.y()) <= 0.12f;
    seeds[k] = on_drawer[k] && inner ? 1 : 0;
    if (on_drawer[k] && !inner) ++rim_total;
  }
  REQUIRE(rim_total > 100);
  std::vector<uint8_t> flags = seeds;
  const size_t added = grow(flags, ConsistentGrowSettings{});
  // The cabinet face, moved toward the camera with the front, stands in the
  // air beside the front's outline, where the frames see the face behind it;
  // a face point within a pixel (1.2 cm at 2 m) of the outline lands on the
  // front's edge pixel (its pixel cannot tell), none farther out.
  size_t rim_taken = 0, outline_taken = 0, face_taken = 0;
  for (size_t k = 0; k < flags.size(); ++k) {
    if (seeds[k] != 0 || flags[k] == 0) continue;
    const Vec3f& p = clouds[0].positions[k];
    if (on_drawer[k]) {
      ++rim_taken;
    } else if (std::abs(p.x()) <= 0.232f && std::abs(p.y()) <= 0.162f) {
      ++outline_taken;
    } else {
      ++face_taken;
    }
  }
  CAPTURE(added, rim_total, rim_taken, outline_taken, face_taken);
  CHECK(added == rim_taken + outline_taken + face_taken);
  CHECK(rim_taken >= (rim_total * 9) / 10);
  CHECK(outline_taken <= rim_total / 2);
  CHECK(face_taken == 0);
  {
    // Voting for a landing within search_px of the moved point's pixel, as
    // a turning part does, takes a second ring of the face.
    ConsistentGrowSettings beside;
    beside.prismatic_own_pixel = false;
    std::vector<uint8_t> wider = seeds;
    CHECK(grow(wider, beside) > added + 50);
  }
  // Off, nothing is added.
  ConsistentGrowSettings off;
  off.prismatic_faces = false;
  flags = seeds;
  CHECK(grow(flags, off) == 0);
  CHECK(flags == seeds);
  // A motion along the face (a sliding panel): no face faces it, none judges.
  estimate.joint = artseg::geometry::Joint::prismatic(Vec3(1, 0, 0));
  flags = seeds;
  CHECK(grow(flags, ConsistentGrowSettings{}) == 0);
  CHECK(flags == seeds);
}
