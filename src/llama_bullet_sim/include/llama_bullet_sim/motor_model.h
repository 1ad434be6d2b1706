#pragma once

#include "llama_description/params.h"

namespace llama_bullet_sim {

/// One motor's operating point for one physics step. Motor-side quantities
/// unless named joint_*.
struct MotorSample {
  double torque = 0.0;        //!< motor torque after the Eq. 3 limit [N m]
  double speed = 0.0;         //!< motor speed = gear_ratio * joint speed [rad/s]
  double joint_torque = 0.0;  //!< gear_ratio * torque, what acts on the joint [N m]
  double raw_power = 0.0;     //!< Eq. 4 before the regeneration rule [W] (may be negative)
  double power = 0.0;         //!< electrical power drawn, regeneration rule applied [W]
};

/// The DC motor of Table I behind its gearbox (Eq. 3 and Eq. 4 of the paper).
///
/// Torque-speed limit (Eq. 3, both directions): at motor speed w the motor can
/// produce a torque tau with
///   tau <= clamp(T_stall * (1 - w / W_NL), 0, T_stall)   (driving forwards)
///   tau >= -clamp(T_stall * (1 + w / W_NL), 0, T_stall)  (driving backwards),
/// so |tau| never exceeds T_stall, the motor cannot push past no-load speed,
/// and it can brake with up to T_stall.
///
/// Power (Eq. 4): P = w * tau + (tau / K_t)^2 * R_m. Regeneration rule, the one
/// used everywhere in the stack: with MotorParams::regeneration == false a
/// motor's negative P (braking) is clipped to 0 per motor before summing; with
/// true it is kept (the drive recovers the energy).
class MotorModel {
 public:
  explicit MotorModel(const llama_description::MotorParams& params);

  /// Largest motor torque available at motor speed @p w [N m].
  double maxTorque(double w) const;
  /// Smallest (most negative) motor torque available at motor speed @p w [N m].
  double minTorque(double w) const;
  /// @p tau clamped into [minTorque(w), maxTorque(w)].
  double saturate(double tau, double w) const;
  /// Eq. 4 as written [W].
  double electricalPower(double tau, double w) const;
  /// Eq. 4 with the regeneration rule applied [W].
  double drawnPower(double tau, double w) const;
  /// Full motor step: a desired joint torque [N m] and the joint speed [rad/s]
  /// in, the saturated torque and the power out.
  MotorSample drive(double joint_torque_command, double joint_speed) const;

  const llama_description::MotorParams& params() const { return params_; }

 private:
  llama_description::MotorParams params_;
  double no_load_speed_;  //!< W_NL [rad/s]
};

}  // namespace llama_bullet_sim
