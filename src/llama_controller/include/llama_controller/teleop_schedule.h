#pragma once

#include <optional>

#include "llama_controller/gait_params.h"

namespace llama_controller {

/// When the twist_to_gait node sends a gait command (docs/teleop.md "When it sends"): the latest
/// twist's command at every stride boundary; at once when the robot starts from standing; the stand
/// command (f = 0) once, at once, when the twist asks to stand or when no twist came for the timeout.
/// Times are in seconds of one clock (the node's sim time). The robot is taken to stand at first.
class TeleopSchedule {
 public:
  /// @p timeout [s] without a twist after which the robot stands.
  explicit TeleopSchedule(double timeout) : timeout_(timeout) {}

  /// A twist mapped to @p command arrived at @p time: the command to send now, if any.
  std::optional<GaitCommand> onTwist(const GaitCommand& command, double time);
  /// A stride ended at @p time: the command for the stride after the next boundary, if any.
  std::optional<GaitCommand> onStride(double time);
  /// A periodic check at @p time: the stand command when the twist went stale, if it has not been sent.
  std::optional<GaitCommand> onTick(double time);

  /// The stand command was the last one sent (or nothing was sent yet).
  bool standing() const { return standing_; }

 private:
  bool stale(double time) const { return time - last_twist_ > timeout_; }
  std::optional<GaitCommand> stand();

  double timeout_;
  double last_twist_ = 0.0;
  GaitCommand latest_ = llama_world::kStandCommand;
  bool standing_ = true;
};

}  // namespace llama_controller
