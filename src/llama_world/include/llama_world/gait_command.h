#pragma once

namespace llama_world {

/// One stride's command u = (f, DY) (paper Section III-A; llama_msgs/GaitCommand): what a planner
/// sends and the trot controller applies at the next stride boundary.
struct GaitCommand {
  double f = 4.74;  //!< stride frequency [Hz]; 0 asks the robot to stand (kStandCommand)
  double dy = 0.0;  //!< turn gain DY [-]: lateral toe motion per metre of stroke, positive turns left
};

/// f = 0: one slowest straight stride, then stand (docs/navigation.md).
constexpr GaitCommand kStandCommand{0.0, 0.0};

}  // namespace llama_world
