// Small fixed-size types shared by every stage of the core.
#pragma once

#include <Eigen/Core>
#include <Eigen/Geometry>

namespace artseg {

using Vec2 = Eigen::Vector2d;
using Vec3 = Eigen::Vector3d;
using Mat3 = Eigen::Matrix3d;
using Mat32 = Eigen::Matrix<double, 3, 2>;

}  // namespace artseg
