#include "llama_controller/teleop_schedule.h"

namespace llama_controller {

std::optional<GaitCommand> TeleopSchedule::stand() {
  standing_ = true;
  latest_ = llama_world::kStandCommand;
  return llama_world::kStandCommand;
}

std::optional<GaitCommand> TeleopSchedule::onTwist(const GaitCommand& command, double time) {
  last_twist_ = time;
  const bool stand_asked = command.f == 0.0;
  if (stand_asked) return standing_ ? std::nullopt : stand();
  latest_ = command;
  if (!standing_) return std::nullopt;  // the next stride boundary takes it
  // Standing, no stride reports come: start now.
  standing_ = false;
  return command;
}

std::optional<GaitCommand> TeleopSchedule::onStride(double time) {
  // The strides of a stop still report; nothing to send for them.
  if (standing_) return std::nullopt;
  if (stale(time)) return stand();
  return latest_;
}

std::optional<GaitCommand> TeleopSchedule::onTick(double time) {
  if (standing_ || !stale(time)) return std::nullopt;
  return stand();
}

}  // namespace llama_controller
