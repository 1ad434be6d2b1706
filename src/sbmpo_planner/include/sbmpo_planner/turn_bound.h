#pragma once

#include <cmath>

namespace sbmpo_planner {

/// A lower bound of the length a robot travels into a goal disc when it must turn first: a robot
/// facing away from its goal walks a half circle before it makes any way towards it.
///
/// The control set's strides turn the heading by at most `curvature` rad per metre of their chord,
/// and each chord points at most `offset` rad off the heading at the stride's start. So after s
/// metres of chord every chord's direction lies within curvature * s + offset of the first
/// heading, and the way made along any direction gamma is at most the integral over s of
/// cos(max(0, gamma - curvature * s - offset)). length() is the least s at which that reaches the
/// distance to the disc along the direction of its centre (a relaxation: nothing else constrains
/// the path), in closed form:
///   A = bearing - offset (0 when the centre lies within offset of the heading: the straight line);
///   m = sin A - curvature * (D - r);
///   m >= 0: (A - asin m) / curvature  (reached while still turning);
///   m < 0:  (A - sin A) / curvature + D - r  (turned towards it, then straight).
struct TurnBound {
  double curvature = 0.0;  //!< [rad/m] largest |heading change| / chord of a stride; <= 0: no bound
  double offset = M_PI;    //!< [rad] largest |direction of a chord - heading at its start|

  /// [m] for the disc of radius @p tolerance whose centre lies at (@p dx, @p dy) from a robot with
  /// heading @p yaw.
  double length(double dx, double dy, double yaw, double tolerance) const {
    return length(dx, dy, std::cos(yaw), std::sin(yaw), tolerance);
  }
  /// The same from the heading's cosine and sine.
  double length(double dx, double dy, double cos_yaw, double sin_yaw, double tolerance) const {
    const double d = std::sqrt(dx * dx + dy * dy);
    const double need = d - tolerance;
    if (!(need > 0.0) || !(curvature > 0.0)) return need > 0.0 ? need : 0.0;
    // The cosine of the bearing first: most states head within offset of their goal.
    const double c = (dx * cos_yaw + dy * sin_yaw) / d;
    if (c >= std::cos(offset)) return need;
    const double cb = c > -1.0 ? c : -1.0;
    const double a = std::acos(cb) - offset;
    // sin(a) = sin(bearing) cos(offset) - cos(bearing) sin(offset), without another sine.
    const double sin_a = std::sqrt(1.0 - cb * cb) * std::cos(offset) - cb * std::sin(offset);
    const double m = sin_a - curvature * need;
    if (m >= 0.0) return (a - std::asin(m)) / curvature;
    return (a - sin_a) / curvature + need;
  }
};

}  // namespace sbmpo_planner
