#include "llama_bullet_sim/motor_model.h"

#include <algorithm>

namespace llama_bullet_sim {

MotorModel::MotorModel(const llama_description::MotorParams& params)
    : params_(params), no_load_speed_(params.noLoadSpeed()) {}

double MotorModel::maxTorque(double w) const {
  const double t = params_.stall_torque;
  return std::clamp(t * (1.0 - w / no_load_speed_), 0.0, t);
}

double MotorModel::minTorque(double w) const {
  const double t = params_.stall_torque;
  return -std::clamp(t * (1.0 + w / no_load_speed_), 0.0, t);
}

double MotorModel::saturate(double tau, double w) const { return std::clamp(tau, minTorque(w), maxTorque(w)); }

double MotorModel::electricalPower(double tau, double w) const {
  const double current = tau / params_.torque_constant;
  return w * tau + current * current * params_.winding_resistance;
}

double MotorModel::drawnPower(double tau, double w) const {
  const double p = electricalPower(tau, w);
  return params_.regeneration ? p : std::max(p, 0.0);
}

MotorSample MotorModel::drive(double joint_torque_command, double joint_speed) const {
  MotorSample s;
  s.speed = params_.gear_ratio * joint_speed;
  s.torque = saturate(joint_torque_command / params_.gear_ratio, s.speed);
  s.joint_torque = params_.gear_ratio * s.torque;
  s.raw_power = electricalPower(s.torque, s.speed);
  s.power = params_.regeneration ? s.raw_power : std::max(s.raw_power, 0.0);
  return s;
}

}  // namespace llama_bullet_sim
