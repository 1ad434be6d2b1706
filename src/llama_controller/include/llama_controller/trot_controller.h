#pragma once

#include <array>
#include <string>

#include "llama_controller/controller.h"
#include "llama_controller/gait_params.h"
#include "llama_controller/leg_kinematics.h"
#include "llama_controller/toe_trajectory.h"
#include "llama_controller/trot_schedule.h"
#include "llama_controller/virtual_pd.h"
#include "llama_description/robot_description.h"

namespace llama_controller {

/// What the controller did for one leg in the last update() (for logging,
/// plots and the simulator's stride bookkeeping).
struct LegStatus {
  double phase = 0.0;    //!< leg phase [0, 1), 0 = touchdown (start-up: where stride 1 starts)
  bool stance = true;    //!< desired phase is stance (true in start-up)
  bool clamped = false;  //!< target R clamped to the reachable range
  Eigen::Vector3d toe_target = Eigen::Vector3d::Zero();           //!< hip frame [m]
  Eigen::Vector3d toe_target_velocity = Eigen::Vector3d::Zero();  //!< [m/s]
  VirtualVector desired = VirtualVector::Zero();                  //!< (R, phi, psi) target
  VirtualVector desired_rate = VirtualVector::Zero();             //!< its rate
  VirtualVector measured = VirtualVector::Zero();                 //!< (R, phi, psi) of the joint state
  VirtualVector measured_rate = VirtualVector::Zero();            //!< J * qdot
  VirtualVector force = VirtualVector::Zero();                    //!< (F_R [N], tau_phi, tau_psi [N m])
};

/// Roll, pitch and velocities of the trunk in its own frame (from a RobotState).
struct TrunkMotion {
  double roll = 0.0;                                           //!< [rad], + lifts the left side
  double pitch = 0.0;                                          //!< [rad], + lowers the nose
  Eigen::Vector3d angular_velocity = Eigen::Vector3d::Zero();  //!< base_link frame [rad/s]
  Eigen::Vector3d linear_velocity = Eigen::Vector3d::Zero();   //!< base_link frame [m/s]
};
TrunkMotion trunkMotion(const RobotState& state);

/// The trunk feedback's change of one leg's toe target (hip frame) [m], beyond the paper, with the
/// gains of @p params: the toe moves sideways by lateral_velocity_gain x the lateral velocity (a Raibert-style foot
/// placement: a stance foot ahead of the sideways motion brakes it, a swing foot lands there), and down by
/// attitude_gain x (the height error of the leg's hip from roll and pitch) plus attitude_damping x
/// its rate (the leg lengthens under a hip that is low). @p hip: the leg's ab/ad joint in base_link.
Eigen::Vector3d trunkFeedbackOffset(const GaitParams& params, const Eigen::Vector3d& hip, const TrunkMotion& motion,
                                    double lateral_reference = 0.0);

/// The lateral velocity the trunk feedback holds the trunk to under @p command [m/s]: 0, except in a sidestep,
/// where it is the speed of a trunk carried by the planted toes without slip, two sweeps per stride
/// (2 lateral f); the feedback then damps the sway about that speed instead of braking the step.
double lateralReference(const GaitCommand& command);

/// The trot controller of Section II-B-2: per leg a virtual RRP leg with PD
/// on (R, phi, psi) (Table II gains) mapped to joint torques by J^T, tracking
/// the 3-point toe trajectory of Fig. 3b; diagonal pairs FL+RR and FR+RL half a
/// cycle apart; a standing start-up at L_nom; (f, DY) commands applied at
/// stride boundaries. The first trot stride ramps the trajectory amplitude
/// (stroke, lift and DY) linearly from 0 to 1 so the targets leave the
/// standing point continuously. After the start-up, trunkFeedbackOffset() corrects every toe target
/// (all three gains 0 is the paper's open-loop trot). In a turn the inner legs' fore-aft stroke is
/// scaled by innerStrokeScale() with the trunk's mean yaw rate over the previous stride
/// (inner_stroke_gain; 0 is the paper's trajectory). update() allocates nothing.
class TrotController : public Controller {
 public:
  /// @throws std::invalid_argument when params.validate() fails (message = its error).
  TrotController(const llama_description::RobotDescription& description, const GaitParams& params);
  /// The same with @p initial as the first stride's command instead of params.initialCommand() (e.g. a
  /// turn, which a gait file cannot name).
  TrotController(const llama_description::RobotDescription& description, const GaitParams& params,
                 const GaitCommand& initial);

  /// Starts the start-up phase at state.time with the initial command.
  void reset(const RobotState& state) override;
  /// Joint torques [N m] for state at state.time (dt is not integrated: the
  /// clock is state.time). Calls reset() itself on the first call.
  JointVector update(const RobotState& state, double dt) override;
  /// Latches a command for the next stride boundary, clamped into the control
  /// domain (clampToDomain()); see lastCommandWarning().
  void setCommand(const GaitCommand& command) override;
  GaitCommand activeCommand() const override { return schedule_.activeCommand(); }
  int strideIndex() const override { return schedule_.strideIndex(); }
  bool inStartup() const override { return schedule_.inStartup(); }
  std::string name() const override { return "trot"; }

  /// What the last setCommand() clamped, empty when nothing.
  const std::string& lastCommandWarning() const { return command_warning_; }
  /// Mean yaw rate of the trunk (its own z axis) over the previous stride [rad/s], 0 in stride 0 and
  /// after reset(); the inner stroke of the current stride uses it.
  double strideYawRate() const { return stride_yaw_rate_; }
  /// Fore-aft stroke added to every leg's in a turn or sidestep [m] (0 in the trot): a stride-to-stride
  /// integrator that removes half the previous stride's mean forward velocity, at most L_stroke / 4.
  double driftCorrection() const { return drift_correction_; }
  /// Phase of the current stride [0, 1), 0 during start-up.
  double stridePhase() const { return schedule_.stridePhase(); }
  const TrotSchedule& schedule() const { return schedule_; }
  const GaitParams& params() const { return params_; }
  const LegKinematics& legKinematics(Leg leg) const { return legs_[static_cast<int>(leg)]; }
  const LegStatus& legStatus(Leg leg) const { return status_[static_cast<int>(leg)]; }
  /// Joint angles of the start-up stance (every toe at the standing point); also
  /// a good initial pose for the simulator. @pre checkWorkspace() succeeded.
  JointVector standingJointAngles() const;

  /// Checks that the standing point and the whole trajectory, at the bounds of every gait's control domain
  /// (trot DY with the outer and the shortest inner stroke, turn yaw, sidestep lateral), are reachable by
  /// every leg within its joint limits (targets that are not get clamped in R at run time).
  static Status checkWorkspace(const llama_description::RobotDescription& description, const GaitParams& params);

 private:
  ToeTarget legTarget(Leg leg, double leg_phase, const LegKinematics& kinematics) const;
  /// At a stride boundary: the fore-aft stroke of a turn or sidestep, from the last stride's mean forward velocity.
  void updateDriftCorrection(double forward_velocity);

  GaitParams params_;
  VirtualGains gains_;
  ToeTrajectory trajectory_;
  TrotSchedule schedule_;
  std::array<LegKinematics, llama_description::kNumLegs> legs_;
  std::array<LegStatus, llama_description::kNumLegs> status_;
  std::string command_warning_;
  bool started_ = false;
  // Means per stride: the integrals of the yaw rate and the forward velocity over the current stride so
  // far, its duration, the last update's time.
  double yaw_integral_ = 0.0;
  double forward_integral_ = 0.0;
  double stride_duration_ = 0.0;
  double last_time_ = 0.0;
  double stride_yaw_rate_ = 0.0;
  double drift_correction_ = 0.0;  // fore-aft stroke added in a turn or sidestep [m]
  // lateralReference() at the start of the current stride and of its command.
  double reference_start_ = 0.0;
  double reference_end_ = 0.0;
};

}  // namespace llama_controller
