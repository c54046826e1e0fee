// A tiny ray caster of oriented boxes, for end-to-end tests of the estimator
// that need depth images with exact ground truth but not the full renderer.
#pragma once

#include <cmath>
#include <limits>
#include <vector>

#include "artseg/artseg.h"
#include "geometry/camera.hpp"
#include "geometry/joint.hpp"
#include "support/test_camera.hpp"

namespace artseg::test {

struct Box {
  Vec3 centre;       // at state 0, camera frame
  Vec3 half_size_m;  // along the camera axes at state 0
  bool moving = false;
};

struct MiniScene {
  geometry::PinholeCamera camera;
  std::vector<Box> boxes;
  geometry::Joint joint;
  Vec3 handle_m;  // the grasp point at state 0

  // Depth (mm) and the part mask at state m.
  void render(double state, std::vector<uint16_t>& depth_mm, std::vector<uint8_t>& part) const {
    const size_t pixels = static_cast<size_t>(camera.width * camera.height);
    depth_mm.assign(pixels, 0);
    part.assign(pixels, 0);
    const geometry::RigidMotion motion = geometry::joint_motion(joint, state);
    const geometry::RigidMotion inverse = motion.inverse();
    for (int v = 0; v < camera.height; ++v) {
      for (int u = 0; u < camera.width; ++u) {
        const Vec3 ray = camera.back_project(u, v, 1.0);  // z = 1
        double best_z = std::numeric_limits<double>::infinity();
        bool best_moving = false;
        for (const Box& box : boxes) {
          // Intersect in the box's state-0 frame: moving boxes see the ray moved back.
          const Vec3 origin = box.moving ? inverse.apply(Vec3::Zero()) : Vec3::Zero();
          const Vec3 dir = box.moving ? inverse.apply_to_direction(ray) : ray;
          double t_near = 0.0, t_far = std::numeric_limits<double>::infinity();
          bool hit = true;
          for (int a = 0; a < 3 && hit; ++a) {
            const double lo = box.centre[a] - box.half_size_m[a] - origin[a];
            const double hi = box.centre[a] + box.half_size_m[a] - origin[a];
            if (std::abs(dir[a]) < 1e-12) {
              hit = lo <= 0.0 && hi >= 0.0;
              continue;
            }
            double t0 = lo / dir[a], t1 = hi / dir[a];
            if (t0 > t1) std::swap(t0, t1);
            t_near = std::max(t_near, t0);
            t_far = std::min(t_far, t1);
            hit = t_near <= t_far;
          }
          // t scales the z = 1 ray, so t is the depth.
          if (hit && t_near > 0.0 && t_near < best_z) {
            best_z = t_near;
            best_moving = box.moving;
          }
        }
        if (std::isfinite(best_z) && best_z < 8.0) {
          const size_t k = static_cast<size_t>(v * camera.width + u);
          depth_mm[k] = static_cast<uint16_t>(std::lround(best_z * 1000.0));
          part[k] = best_moving ? 255 : 0;
        }
      }
    }
  }

  // 21 keypoints (u, v, confidence) on a 3 x 7 grid around the handle at state m.
  std::vector<float> keypoints(double state) const {
    const geometry::RigidMotion motion = geometry::joint_motion(joint, state);
    std::vector<float> uvc;
    for (int k = 0; k < 21; ++k) {
      const Vec3 local = handle_m + Vec3(0.012 * (k % 7 - 3), 0.015 * (k / 7 - 1), -0.01);
      const Vec2 px = camera.project(motion.apply(local));
      uvc.push_back(static_cast<float>(px.x()));
      uvc.push_back(static_cast<float>(px.y()));
      uvc.push_back(0.8f);
    }
    return uvc;
  }
};

// Smooth ease-in/ease-out opening from 0 to `last` over `frames` frames.
inline std::vector<double> eased_profile(double last, int frames) {
  std::vector<double> states;
  for (int k = 0; k < frames; ++k) {
    const double t = static_cast<double>(k) / (frames - 1);
    states.push_back(last * 0.5 * (1.0 - std::cos(M_PI * t)));
  }
  return states;
}

// The C API's camera for a pinhole camera with millimetre depth.
inline artseg_camera_t to_c_camera(const geometry::PinholeCamera& p) {
  artseg_camera_t c{};
  c.width = static_cast<uint32_t>(p.width);
  c.height = static_cast<uint32_t>(p.height);
  c.fx = p.fx;
  c.fy = p.fy;
  c.cx = p.cx;
  c.cy = p.cy;
  c.depth_unit_m = 0.001;
  return c;
}

inline geometry::PinholeCamera mini_camera() { return centred_camera(192, 144, 170.0); }

// A drawer set flush in a large flat cabinet face (the authors' failure case),
// pulled along `pull` (toward the camera and a little sideways by default).
inline MiniScene flush_drawer(const Vec3& pull = Vec3(0.0, 0.0, -1.0)) {
  MiniScene s;
  s.camera = mini_camera();
  s.boxes.push_back({Vec3(0, 0, 3.0), Vec3(3, 3, 0.01), false});              // wall
  s.boxes.push_back({Vec3(0, 0.9, 2.0), Vec3(3, 0.01, 2), false});            // floor
  s.boxes.push_back({Vec3(-0.52, 0, 2.15), Vec3(0.3, 0.55, 0.15), false});    // cabinet face, left
  s.boxes.push_back({Vec3(0.52, 0, 2.15), Vec3(0.3, 0.55, 0.15), false});     // ... right
  s.boxes.push_back({Vec3(0, -0.35, 2.15), Vec3(0.22, 0.2, 0.15), false});    // ... above
  s.boxes.push_back({Vec3(0, 0.35, 2.15), Vec3(0.22, 0.2, 0.15), false});     // ... below
  s.boxes.push_back({Vec3(0, 0, 2.15), Vec3(0.22, 0.15, 0.15), true});        // drawer, flush
  s.boxes.push_back({Vec3(0, 0, 1.985), Vec3(0.06, 0.012, 0.015), true});     // handle
  s.joint = geometry::Joint::prismatic(pull);
  s.handle_m = Vec3(0, 0, 1.97);
  return s;
}

// A cabinet door on a vertical hinge at its left edge, opening toward the camera.
inline MiniScene cabinet_door() {
  MiniScene s;
  s.camera = mini_camera();
  s.boxes.push_back({Vec3(0, 0, 3.0), Vec3(3, 3, 0.01), false});            // wall
  s.boxes.push_back({Vec3(0, 0.9, 2.0), Vec3(3, 0.01, 2), false});          // floor
  s.boxes.push_back({Vec3(0, 0, 2.4), Vec3(0.32, 0.42, 0.2), false});       // carcass
  s.boxes.push_back({Vec3(0, 0, 2.19), Vec3(0.3, 0.4, 0.01), true});        // door panel
  s.boxes.push_back({Vec3(0.22, 0, 2.165), Vec3(0.012, 0.06, 0.015), true});  // handle
  // Hinge at the left edge (x = -0.3, z = 2.2). With the axis along +y (down),
  // (0, 1, 0) x (free edge - hinge) points to -z: opening toward the camera is
  // a positive angle by the right-hand rule.
  s.joint = geometry::Joint::revolute(Vec3(0, 1, 0), Vec3(-0.3, 0, 2.2));
  s.handle_m = Vec3(0.22, 0, 2.15);
  return s;
}

}  // namespace artseg::test
