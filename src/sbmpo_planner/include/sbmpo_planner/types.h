#pragma once

#include <Eigen/Core>
#include <cmath>
#include <string>

#include "llama_description/params.h"
#include "llama_world/goal_region.h"
#include "llama_world/pose.h"

namespace sbmpo_planner {

using llama_description::Status;
using llama_world::GoalRegion;
using llama_world::wrapAngle;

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
  double dy = 0.0;  //!< turn gain DY [-]
};

/// Closed box of admissible controls (Section III-A: f in [2.5, 4.74] Hz, DY in [-0.12, 0.12]).
struct ControlDomain {
  double f_min = 2.5;     //!< [Hz]
  double f_max = 4.74;    //!< [Hz]
  double dy_min = -0.12;  //!< [-]
  double dy_max = 0.12;   //!< [-]
  bool contains(const Control& u) const {
    return u.f >= f_min && u.f <= f_max && u.dy >= dy_min && u.dy <= dy_max;
  }
  /// Finite bounds, f_min > 0, min < max.
  Status validate() const;
  /// Maps (a, b) in [0, 1]^2 to the domain.
  Control fromUnit(double a, double b) const { return {f_min + a * (f_max - f_min), dy_min + b * (dy_max - dy_min)}; }
};

}  // namespace sbmpo_planner
