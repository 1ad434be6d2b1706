// DC motor model: Eq. 3 torque-speed limits in both directions, Eq. 4 power, regeneration rule.
#include <gtest/gtest.h>

#include <cmath>
#include <random>

#include "llama_bullet_sim/motor_model.h"

namespace llama_bullet_sim {
namespace {

llama_description::MotorParams tableOne() { return llama_description::MotorParams(); }

TEST(MotorModel, TorqueNeverExceedsTheTorqueSpeedLine) {
  const MotorModel motor(tableOne());
  const double t_stall = 26.667;
  const double w_nl = 997.5 * 2.0 * M_PI / 60.0;
  std::mt19937 rng(7);
  std::uniform_real_distribution<double> speed(-2.5 * w_nl, 2.5 * w_nl), torque(-4 * t_stall, 4 * t_stall);
  for (int i = 0; i < 20000; ++i) {
    const double w = speed(rng), command = torque(rng);
    const double tau = motor.saturate(command, w);
    // Driving torque stays under the line, braking torque above its mirror image
    // (beyond no-load speed the motor can still coast at zero torque).
    if (tau > 0.0) {
      EXPECT_LE(tau, t_stall * (1.0 - w / w_nl) + 1e-12) << "w=" << w << " cmd=" << command;
    }
    if (tau < 0.0) {
      EXPECT_GE(tau, -t_stall * (1.0 + w / w_nl) - 1e-12) << "w=" << w << " cmd=" << command;
    }
    EXPECT_LE(std::abs(tau), t_stall);
    EXPECT_EQ(tau > 0.0, command > 0.0 && motor.maxTorque(w) > 0.0) << "never reverses the command";
    // Inside the envelope the command passes unchanged; outside it lands on the boundary.
    if (command <= motor.maxTorque(w) && command >= motor.minTorque(w)) {
      EXPECT_EQ(tau, command);
    } else {
      EXPECT_TRUE(tau == motor.maxTorque(w) || tau == motor.minTorque(w));
    }
  }
}

TEST(MotorModel, LimitsAreExactAtStallAndNoLoad) {
  const MotorModel motor(tableOne());
  const double w_nl = 997.5 * 2.0 * M_PI / 60.0;
  EXPECT_DOUBLE_EQ(motor.maxTorque(0.0), 26.667);
  EXPECT_DOUBLE_EQ(motor.minTorque(0.0), -26.667);
  EXPECT_DOUBLE_EQ(motor.maxTorque(w_nl), 0.0);
  EXPECT_DOUBLE_EQ(motor.minTorque(-w_nl), 0.0);
  EXPECT_DOUBLE_EQ(motor.maxTorque(2 * w_nl), 0.0) << "no forward torque beyond no-load speed";
  // Braking against the motion is limited by the stall torque, not by the line.
  EXPECT_DOUBLE_EQ(motor.minTorque(w_nl), -26.667);
  EXPECT_DOUBLE_EQ(motor.maxTorque(-w_nl), 26.667);
  // Half way along the line.
  EXPECT_NEAR(motor.maxTorque(0.5 * w_nl), 13.3335, 1e-12);
  EXPECT_NEAR(motor.minTorque(-0.5 * w_nl), -13.3335, 1e-12);
  EXPECT_DOUBLE_EQ(motor.saturate(100.0, 0.0), 26.667);
  EXPECT_DOUBLE_EQ(motor.saturate(-100.0, 0.0), -26.667);
}

TEST(MotorModel, PowerMatchesEquationFourByHand) {
  llama_description::MotorParams p = tableOne();
  const MotorModel motor(p);
  // P = w tau + (tau / K_t)^2 R_m with tau = 10 N m, w = 50 rad/s:
  // 500 + (10 / 1.95)^2 * 10.8 = 500 + 284.0236686390533 = 784.0236686390533 W.
  EXPECT_NEAR(motor.electricalPower(10.0, 50.0), 784.0236686390533, 1e-9);
  // Stall: all copper loss, (26.667 / 1.95)^2 * 10.8 = 187.01614 * 10.8 = 2019.7744 W.
  EXPECT_NEAR(motor.electricalPower(26.667, 0.0), 2019.7744, 1e-3);
  // No load: no torque, no power.
  EXPECT_DOUBLE_EQ(motor.electricalPower(0.0, 104.0), 0.0);
  // Braking: -500 + 284.02 = -215.976 W; clipped to 0 without regeneration.
  EXPECT_NEAR(motor.electricalPower(-10.0, 50.0), -215.9763313609467, 1e-9);
  EXPECT_DOUBLE_EQ(motor.drawnPower(-10.0, 50.0), 0.0);
  p.regeneration = true;
  EXPECT_NEAR(MotorModel(p).drawnPower(-10.0, 50.0), -215.9763313609467, 1e-9);
}

TEST(MotorModel, DriveWorksThroughTheGearbox) {
  const MotorModel motor(tableOne());
  // 2 rad/s at the joint is 10.5 rad/s at the motor; 100 N m at the joint is 19.05 N m at the motor.
  MotorSample s = motor.drive(100.0, 2.0);
  EXPECT_DOUBLE_EQ(s.speed, 10.5);
  EXPECT_NEAR(s.torque, 100.0 / 5.25, 1e-12);
  EXPECT_NEAR(s.joint_torque, 100.0, 1e-12);
  EXPECT_NEAR(s.power, 10.5 * s.torque + std::pow(s.torque / 1.95, 2) * 10.8, 1e-9);
  // 200 N m asks 38.1 N m of the motor: the line allows 26.667 (1 - 10.5 / 104.458) = 23.986 N m.
  s = motor.drive(200.0, 2.0);
  const double w_nl = 997.5 * 2.0 * M_PI / 60.0;
  EXPECT_NEAR(s.torque, 26.667 * (1.0 - 10.5 / w_nl), 1e-12);
  EXPECT_NEAR(s.joint_torque, 5.25 * 26.667 * (1.0 - 10.5 / w_nl), 1e-12);
  EXPECT_NEAR(s.joint_torque, 125.93, 0.01);
  // At the URDF velocity limit (W_NL / GR) the motor has nothing left forwards.
  s = motor.drive(50.0, w_nl / 5.25);
  EXPECT_NEAR(s.joint_torque, 0.0, 1e-9);
}

}  // namespace
}  // namespace llama_bullet_sim
