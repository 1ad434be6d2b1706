#pragma once

#include <string>

#include "llama_description/status.h"

namespace llama_description {

/// DC motor of Table I (identical for all 12 joints). Motor-side quantities.
struct MotorParams {
  double stall_torque = 26.667;      //!< T_stall [N m]
  double no_load_speed_rpm = 997.5;  //!< W_NL [rpm]
  double gear_ratio = 5.25;          //!< GR [-], joint torque = GR * motor torque
  double torque_constant = 1.95;     //!< K_t [N m / A]
  double winding_resistance = 10.8;  //!< R_m [ohm]
  bool regeneration = false;         //!< false: negative power clipped to 0 per motor

  double noLoadSpeed() const;         //!< W_NL [rad/s], motor side
  double jointEffortLimit() const;    //!< GR * T_stall [N m]
  double jointVelocityLimit() const;  //!< W_NL / GR [rad/s]
  /// Checks every value is finite and physically meaningful.
  Status validate() const;
};

/// Foot-ground contact of Table I.
struct ContactParams {
  double stiffness = 1.0e6;       //!< K_ground [N/m]
  double damping = 1.0e3;         //!< B_ground [N s/m]
  double static_friction = 1.0;   //!< Coulomb static coefficient [-]
  double kinetic_friction = 0.7;  //!< Coulomb kinetic coefficient [-]
  double stick_velocity = 0.01;   //!< stick/slip regularisation speed [m/s]

  Status validate() const;
};

/// Loads a YAML file into @p params (YamlReader's rules). Every key is required; unknown keys,
/// missing keys and non-finite or out-of-range values are errors naming the key.
/// @p params is left unchanged on failure.
Status loadMotorParams(const std::string& yaml_file, MotorParams* params);
Status loadContactParams(const std::string& yaml_file, ContactParams* params);

}  // namespace llama_description
