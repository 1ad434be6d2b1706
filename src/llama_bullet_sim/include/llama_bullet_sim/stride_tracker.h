#pragma once

#include <optional>

#include "llama_bullet_sim/world.h"
#include "llama_controller/controller.h"

namespace llama_bullet_sim {

/// Cuts the motion into strides at Controller::strideIndex() changes. A change to index 0 (a
/// controller that stopped striding, see StartStopController) closes the open stride and opens none.
///
/// Call update() once per physics step, after the controller ran on the
/// step's start state: a change of the stride index closes the open stride at
/// that state (time, pose) and opens the next; the step's power then counts
/// toward the new stride. Means are over the stride: vx, vy are the
/// displacement rotated into the start pose's frame over the duration, omega
/// the unwrapped yaw change over the duration, mean_power energy / duration.
class StrideTracker {
 public:
  /// @param time, pose  the step's start state; @param power  total power of the step [W];
  /// @param dt  step length [s]. Returns the stride that just finished, if any.
  std::optional<StrideRecord> update(double time, const Pose2D& pose, int stride_index,
                                     const llama_controller::GaitCommand& active, bool startup, double power,
                                     double dt);
  /// True between the first boundary and the end.
  bool striding() const { return open_; }
  double firstStrideStart() const { return first_start_; }  //!< [s], -1 before any stride

 private:
  bool open_ = false;
  bool seen_index_ = false;
  int last_index_ = 0;
  StrideRecord current_;
  double yaw_change_ = 0.0;
  double last_yaw_ = 0.0;
  double first_start_ = -1.0;
  bool has_previous_ = false;  //!< a non-start-up stride ran before this one without a stop
  llama_controller::GaitCommand previous_;
  int previous_since_change_ = 0;
};

/// Angle wrapped into (-pi, pi].
double wrapAngle(double a);

}  // namespace llama_bullet_sim
