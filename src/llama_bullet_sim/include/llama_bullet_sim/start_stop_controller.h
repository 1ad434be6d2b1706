#pragma once

#include <memory>
#include <string>

#include "llama_bullet_sim/simulator.h"
#include "llama_controller/gait_params.h"
#include "llama_controller/trot_controller.h"

namespace llama_bullet_sim {

/// The command that means "stand": f = 0 (GaitCommand convention of the navigation stack; every
/// other command is a stride command and is clamped into the control domain).
inline bool isStandCommand(const GaitCommand& c) { return c.f == 0.0; }

/// The trot controller made startable and stoppable, for navigation.
///
/// Standing: a StandController holds the trot's standing pose (every toe at L_nom below its hip,
/// the pose the trot's own start-up holds). A stride command while standing starts a new trot:
/// its standing start-up (GaitParams::startup_duration), then the first stride runs that command
/// (it is the trot's initial command; a command that follows during the start-up is kept for the
/// second stride). A stride command while trotting is latched for the next stride boundary.
/// requestStand() stops within two strides: the running stride ends, one slowest straight stride
/// (f_min, DY = 0) follows, and at its end the robot holds the standing pose (at once during the
/// start-up). Standing straight from full speed leaves the trunk rocking onto its front feet for
/// seconds; from the slow stride it settles within about a second. A stride command before the
/// robot stands cancels the request.
///
/// strideIndex() is 0 while standing and the running trot's index while trotting (every start
/// counts again from 1), so a stride tracker closes the last stride at the stop boundary and opens
/// none while the robot stands.
class StartStopController : public Controller {
 public:
  /// @throws std::invalid_argument when @p gait fails validate().
  StartStopController(const llama_description::RobotDescription& description, const llama_controller::GaitParams& gait,
                      bool start_trotting = false);

  /// Standing (or, with start_trotting, a trot started with the gait's initial command).
  void reset(const RobotState& state) override;
  JointVector update(const RobotState& state, double dt) override;
  /// Starts a trot whose first stride runs @p command (standing), or latches @p command for the
  /// next stride boundary (trotting). Clamped into the control domain like TrotController does.
  void setCommand(const GaitCommand& command) override;
  /// Stands from the next stride boundary on.
  void requestStand();

  GaitCommand activeCommand() const override;
  int strideIndex() const override;
  /// Standing, or the trot's start-up.
  bool inStartup() const override;
  std::string name() const override { return "trot"; }

  bool standing() const { return !trot_; }
  bool standRequested() const { return stop_ != Stop::kNone; }
  /// Joint angles of the standing pose.
  const JointVector& standingPose() const { return stand_.pose(); }

 private:
  llama_description::RobotDescription description_;
  llama_controller::GaitParams gait_;
  llama_controller::StandController stand_;
  std::unique_ptr<llama_controller::TrotController> trot_;  //!< null while standing
  enum class Stop { kNone, kNow, kSlowing, kLastStride };
  RobotState last_state_;  //!< of the last reset() or update()
  bool start_trotting_;
  bool started_by_command_ = false;  //!< the running trot's first stride is a command's
  bool queued_ = false;              //!< second_ waits for the end of the start-up
  GaitCommand second_;
  Stop stop_ = Stop::kNone;
  int stop_index_ = 0;  //!< trot stride index when the stop stage began
};

/// Applies a navigation command: kStandCommand (f = 0) asks a hosted StartStopController to stand
/// (an error for any other controller); every other command goes through Simulator::setCommand()
/// (clamped; @p warning says what was clamped).
Status applyNavigationCommand(Simulator* sim, const GaitCommand& command, std::string* warning = nullptr);

}  // namespace llama_bullet_sim
