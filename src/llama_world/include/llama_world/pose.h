#pragma once

#include <Eigen/Core>
#include <cmath>

namespace llama_world {

/// Planar pose of the trunk in a fixed frame (REP-103: x forward, y left, yaw CCW from x).
struct Pose2D {
  double x = 0.0;    //!< [m]
  double y = 0.0;    //!< [m]
  double yaw = 0.0;  //!< [rad]
  Eigen::Vector2d position() const { return {x, y}; }
  bool operator==(const Pose2D& o) const { return x == o.x && y == o.y && yaw == o.yaw; }
};

/// Wraps an angle to (-pi, pi].
inline double wrapAngle(double a) {
  a = std::remainder(a, 2.0 * M_PI);
  return a <= -M_PI ? a + 2.0 * M_PI : a;
}

}  // namespace llama_world
