#pragma once

#include <string>

#include "llama_controller/gait_params.h"

namespace llama_controller {

/// A planar velocity in base_link (REP 103: x forward, y left, z up), what geometry_msgs/Twist on
/// cmd_vel carries for a ground robot.
struct Twist2D {
  double vx = 0.0;  //!< forward speed [m/s]
  double vy = 0.0;  //!< lateral speed [m/s], + left
  double wz = 0.0;  //!< yaw rate [rad/s], + counter-clockwise (left)
};

/// How each gait's motion scales with its command, measured in the simulator on open ground; the
/// defaults are config/teleop.yaml's, which names the command behind each number (docs/teleop.md).
struct TwistGaitParams {
  double trot_speed_per_hz = 0.34;    //!< [m] trot: forward speed = this · f (at DY = 0)
  double trot_yaw_per_dy = 0.908;     //!< [rad] trot: yaw rate = this · DY · f
  double turn_yaw_rate_gain = 2.20;   //!< [-] turn in place: yaw rate = this · yaw · f
  double sidestep_speed_gain = 2.19;  //!< [-] sidestep: lateral speed = this · lateral · f
  double dead_band_speed = 0.02;      //!< [m/s] |vx| and |vy| below it count as 0
  double dead_band_yaw_rate = 0.05;   //!< [rad/s] |wz| below it counts as 0
  double yaw_rate_weight = 1.0;       //!< [m/s per rad/s] a yaw-rate error against a speed error when choosing the gait

  /// Every number finite, the gains positive and the dead bands not negative; the error names the key.
  Status validate() const;
};

/// Loads a teleop file: every key of TwistGaitParams as `key: number`. A missing or unknown key, a
/// non-number and a value validate() rejects are errors naming the key; @p params is unchanged then.
Status loadTwistGaitParams(const std::string& yaml_file, TwistGaitParams* params);
/// The installed config/teleop.yaml.
std::string defaultTeleopFile();

/// Maps a twist to the nearest gait command (docs/teleop.md "The mapping"):
///  - a component inside its dead band counts as 0; a backward vx (there is no backward gait)
///    counts as 0 and is reported; a twist that is then 0, or is not finite, gives kStandCommand;
///  - each gait with a share in the twist (the trot: vx > 0; the sidestep: vy; the turn: wz) gets
///    its command: the trot's f from vx and DY from wz; the sidestep and the turn at the slowest f
///    that reaches the speed, their parameter from it; each clamped into the control domain;
///  - the gait whose expected twist (expectedTwist()) lies nearest to the asked one wins, with yaw
///    rate errors weighted by yaw_rate_weight; the components the winner cannot give are dropped.
class TwistGait {
 public:
  /// @throws std::invalid_argument when @p params fails validate().
  explicit TwistGait(const TwistGaitParams& params);

  /// The nearest command to @p twist, inside the control domain. @p clamped (may be null) is set to
  /// a one-line description of what was clamped or dropped, empty when the command gives the twist.
  GaitCommand command(const Twist2D& twist, std::string* clamped) const;
  /// The twist @p command gives by the coefficients (0 for the stand command).
  Twist2D expectedTwist(const GaitCommand& command) const;

  const TwistGaitParams& params() const { return params_; }

 private:
  GaitCommand trot(const Twist2D& twist, std::string* clamped) const;
  GaitCommand sidestep(const Twist2D& twist, std::string* clamped) const;
  GaitCommand turn(const Twist2D& twist, std::string* clamped) const;
  double distance(const Twist2D& a, const Twist2D& b) const;

  TwistGaitParams params_;
};

}  // namespace llama_controller
