#pragma once

#include <cstdint>

#include "sbmpo_planner/model.h"
#include "sbmpo_planner/types.h"

namespace sbmpo_planner {

/// A control with everything an expansion needs, in the frame of the stride's start pose.
struct Primitive {
  GaitCommand u;
  Prediction prediction;
  double duration, energy, length, cost;
  double ex, ey, dtheta;          //!< end offset (dtheta not wrapped)
  double cos_dtheta, sin_dtheta;  //!< of dtheta: turn a heading's cosine and sine by the stride
  double reach;                   //!< largest distance of a checked position from the start [m]
  std::int32_t samples_begin, samples_count;
  bool valid;
};

struct PoseSample {
  double x, y, yaw;  // offset from the stride start, heading relative to it
};

}  // namespace sbmpo_planner
