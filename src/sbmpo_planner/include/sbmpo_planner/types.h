#pragma once

#include <Eigen/Core>
#include <cmath>
#include <string>

#include "llama_description/params.h"
#include "llama_world/gait_command.h"
#include "llama_world/goal_region.h"
#include "llama_world/pose.h"

namespace sbmpo_planner {

using llama_description::Status;
// The shared world types: a planar trunk pose is the SBMPO output y (Fig. 1, yaw kept in (-pi, pi]),
// a gait command the input u(k) (Section II-B-2).
using llama_world::GaitCommand;
using llama_world::GoalRegion;
using llama_world::Pose2D;
using llama_world::wrapAngle;

/// Closed box of admissible controls (Section III-A: f in [2.5, 4.74] Hz, DY in [-0.12, 0.12]).
struct ControlDomain {
  double f_min = 2.5;     //!< [Hz]
  double f_max = 4.74;    //!< [Hz]
  double dy_min = -0.12;  //!< [-]
  double dy_max = 0.12;   //!< [-]
  bool contains(const GaitCommand& u) const { return u.f >= f_min && u.f <= f_max && u.dy >= dy_min && u.dy <= dy_max; }
  /// Finite bounds, f_min > 0, min < max.
  Status validate() const;
  /// Maps (a, b) in [0, 1]^2 to the domain.
  GaitCommand fromUnit(double a, double b) const {
    return {f_min + a * (f_max - f_min), dy_min + b * (dy_max - dy_min)};
  }
};

}  // namespace sbmpo_planner
