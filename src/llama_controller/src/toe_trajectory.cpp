#include "llama_controller/toe_trajectory.h"

#include <algorithm>
#include <cmath>

namespace llama_controller {
namespace {

/// Value and derivative (per unit of the segment parameter) of a cubic Hermite
/// segment from p0 (slope m0) to p1 (slope m1), slopes already scaled to the segment.
struct Hermite {
  double value, slope;
};

Hermite hermite(double tau, double p0, double m0, double p1, double m1) {
  const double t2 = tau * tau, t3 = t2 * tau;
  return {(2 * t3 - 3 * t2 + 1) * p0 + (t3 - 2 * t2 + tau) * m0 + (-2 * t3 + 3 * t2) * p1 + (t3 - t2) * m1,
          (6 * t2 - 6 * tau) * p0 + (3 * t2 - 4 * tau + 1) * m0 + (-6 * t2 + 6 * tau) * p1 + (3 * t2 - 2 * tau) * m1};
}

double wrapPhase(double phase) {
  const double wrapped = phase - std::floor(phase);
  return wrapped >= 1.0 ? 0.0 : wrapped;  // floor rounding can give exactly 1
}

}  // namespace

ToeTrajectory::ToeTrajectory(const TrajectoryShape& shape) : shape_(shape) {}

TrajectorySample ToeTrajectory::sample(double leg_phase) const {
  const double theta = wrapPhase(leg_phase);
  const double dc = shape_.duty_cycle;
  const double stance_slope = -1.0 / dc;
  TrajectorySample s;
  if (theta < dc) {
    s.u = 0.5 + stance_slope * theta;
    s.du = stance_slope;
    s.stance = true;
    return s;
  }
  const double half = 0.5 * (1.0 - dc);  // phase length of each flight segment
  const double apex_slope = 1.0 / (1.0 - dc);
  const bool rising = theta < dc + half;
  const double tau = (theta - (rising ? dc : dc + half)) / half;
  const Hermite u = rising ? hermite(tau, -0.5, half * stance_slope, 0.0, half * apex_slope)
                           : hermite(tau, 0.0, half * apex_slope, 0.5, half * stance_slope);
  const Hermite h = rising ? hermite(tau, 0.0, 0.0, 1.0, 0.0) : hermite(tau, 1.0, 0.0, 0.0, 0.0);
  s.u = u.value;
  s.du = u.slope / half;
  s.h = h.value;
  s.dh = h.slope / half;
  return s;
}

Eigen::Vector3d ToeTrajectory::point(double u, double h, const Eigen::Vector2d& stroke, double lateral_offset) const {
  return {stroke.x() * u, lateral_offset + stroke.y() * u, -shape_.nominal_leg_length + shape_.flight_offset * h};
}

Eigen::Vector3d ToeTrajectory::standPoint(double lateral_offset) const {
  return point(0.0, 0.0, Eigen::Vector2d::Zero(), lateral_offset);
}

ToeTarget ToeTrajectory::target(double leg_phase, double frequency, const Eigen::Vector2d& stroke,
                                double lateral_offset) const {
  const TrajectorySample s = sample(leg_phase);
  ToeTarget t;
  t.position = point(s.u, s.h, stroke, lateral_offset);
  t.velocity = frequency * Eigen::Vector3d(stroke.x() * s.du, stroke.y() * s.du, shape_.flight_offset * s.dh);
  t.stance = s.stance;
  return t;
}

ToeTarget ToeTrajectory::target(double leg_phase, double frequency, double dy, double dy_sign, double lateral_offset,
                                double stroke_scale) const {
  return target(leg_phase, frequency, trotStroke(shape_, dy, dy_sign, stroke_scale), lateral_offset);
}

Eigen::Vector2d trotStroke(const TrajectoryShape& shape, double dy, double dy_sign, double stroke_scale) {
  // DY is a dimensionless turn gain: the toe moves DY metres sideways per metre of
  // fore-aft stroke (docs/gait_calibration.md, "Reading of DY").
  return {shape.stroke_length * stroke_scale, dy_sign * dy * shape.stroke_length};
}

Eigen::Vector2d legStroke(const TrajectoryShape& shape, const GaitCommand& command, Leg leg, const Eigen::Vector2d& toe,
                          double stroke_scale) {
  switch (command.gait) {
    case Gait::kTurn:
      return command.yaw * Eigen::Vector2d(-toe.y(), toe.x());
    case Gait::kSidestep:
      return {0.0, command.lateral};
    case Gait::kTrot:
      break;
  }
  return trotStroke(shape, command.dy, dySign(leg), stroke_scale);
}

double innerStrokeScale(const TrajectoryShape& shape, double frequency, double dy, double yaw_rate, double gain,
                        double toe_y, double hip_x) {
  if (gain == 0.0 || dy == 0.0 || toe_y * dy <= 0.0) return 1.0;  // outer side, or straight
  const double omega_dy = std::abs(dy) * shape.stroke_length * frequency / (shape.duty_cycle * std::abs(hip_x));
  const double omega = std::clamp(dy > 0.0 ? yaw_rate : -yaw_rate, 0.0, omega_dy);  // yaw towards DY
  return 1.0 - gain * 2.0 * omega * std::abs(toe_y) * shape.duty_cycle / (shape.stroke_length * frequency);
}

double dySign(Leg leg) { return (leg == Leg::kFrontLeft || leg == Leg::kFrontRight) ? 1.0 : -1.0; }

bool inPairA(Leg leg) { return leg == Leg::kFrontLeft || leg == Leg::kRearRight; }

double legPhase(Leg leg, double stride_phase, double duty_cycle) {
  return wrapPhase(stride_phase + 0.5 * duty_cycle + (inPairA(leg) ? 0.0 : 0.5));
}

}  // namespace llama_controller
