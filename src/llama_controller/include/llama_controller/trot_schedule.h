#pragma once

#include "llama_controller/controller.h"
#include "llama_description/params.h"

namespace llama_controller {

using llama_description::Status;

/// Stride timing of the trot: a standing start-up, then strides of duration
/// 1/f. A stride is one full gait cycle; its phase runs from 0 to 1. Commands
/// requested with setCommand() are latched and take effect only at the next
/// stride boundary (Section III-B). Time is an argument, never a clock.
///
/// Stride index: 0 during start-up; the end of start-up is the first boundary
/// (index 1, first trot stride); every later boundary adds one. A boundary at
/// time T is seen by the first advance() with time >= T (within 1 ns). The
/// boundary instants are exact (T_k+1 = T_k + 1/f_k), independent of the step.
class TrotSchedule {
 public:
  TrotSchedule(double startup_duration, const GaitCommand& initial);

  /// Restarts at @p time: start-up begins, the initial command is active, no command pending.
  void reset(double time);
  /// Moves to @p time (>= the previous time); returns the number of stride
  /// boundaries passed (0 on most steps; more than 1 only for a step longer than a stride).
  int advance(double time);
  /// Latches @p command for the next boundary; a later call before that boundary
  /// replaces it. Fails (and latches nothing) unless f > 0 and both are finite;
  /// the control domain is the caller's business (see clampToDomain()).
  Status setCommand(const GaitCommand& command);

  const GaitCommand& activeCommand() const { return active_; }
  bool hasPendingCommand() const { return has_pending_; }
  int strideIndex() const { return stride_index_; }
  bool inStartup() const { return stride_index_ == 0; }
  /// Phase in the current stride [0, 1); 0 during start-up.
  double stridePhase() const { return phase_; }
  /// Start time of the current stride (end of start-up for stride 1) [s].
  double strideStartTime() const { return stride_start_; }
  /// Time of the next boundary [s].
  double nextBoundaryTime() const;

 private:
  void startStride(double start_time);

  double startup_duration_;
  GaitCommand initial_;
  GaitCommand active_;
  GaitCommand pending_;
  bool has_pending_ = false;
  int stride_index_ = 0;
  double reset_time_ = 0.0;
  double stride_start_ = 0.0;
  double phase_ = 0.0;
};

}  // namespace llama_controller
