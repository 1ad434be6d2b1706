#pragma once

#include <Eigen/Core>
#include <cmath>
#include <string>

#include "llama_description/params.h"

namespace sbmpo_planner {

using llama_description::Status;

/// Planar trunk pose, the SBMPO output space y of Fig. 1.
struct State {
  double x = 0.0;      //!< [m]
  double y = 0.0;      //!< [m]
  double theta = 0.0;  //!< yaw [rad], kept in (-pi, pi]
  Eigen::Vector2d position() const { return {x, y}; }
};

/// One stride's command, the SBMPO input u(k) of Section II-B-2.
struct Control {
  double f = 0.0;   //!< stride frequency [Hz]
  double dy = 0.0;  //!< turn gain DY [m]
};

/// Closed box of admissible controls (Section III-A: f in [2.5, 4.74] Hz, DY in [-0.12, 0.12] m).
struct ControlDomain {
  double f_min = 2.5;     //!< [Hz]
  double f_max = 4.74;    //!< [Hz]
  double dy_min = -0.12;  //!< [m]
  double dy_max = 0.12;   //!< [m]
  bool contains(const Control& u) const {
    return u.f >= f_min && u.f <= f_max && u.dy >= dy_min && u.dy <= dy_max;
  }
  /// Finite bounds, f_min > 0, min < max.
  Status validate() const;
  /// Maps (a, b) in [0, 1]^2 to the domain.
  Control fromUnit(double a, double b) const { return {f_min + a * (f_max - f_min), dy_min + b * (dy_max - dy_min)}; }
};

/// Goal region: the disc of radius tolerance around (x, y); the goal heading is free.
struct GoalRegion {
  double x = 0.0;          //!< [m]
  double y = 0.0;          //!< [m]
  double tolerance = 0.5;  //!< [m], > 0
  bool contains(double px, double py) const {
    // The squared distance first: hypot() is slow, and the planner asks once per expansion. The
    // margin keeps the prefilter from refusing a point hypot() accepts.
    const double dx = px - x, dy = py - y, r = tolerance * (1.0 + 1e-9) + 1e-12;
    return dx * dx + dy * dy <= r * r && std::hypot(dx, dy) <= tolerance;
  }
};

/// Wraps an angle to (-pi, pi].
inline double wrapAngle(double a) {
  a = std::remainder(a, 2.0 * M_PI);
  return a <= -M_PI ? a + 2.0 * M_PI : a;
}

}  // namespace sbmpo_planner
