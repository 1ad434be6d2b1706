#pragma once

#include <cmath>

namespace llama_world {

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

}  // namespace llama_world
