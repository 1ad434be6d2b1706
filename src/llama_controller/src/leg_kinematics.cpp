#include "llama_controller/leg_kinematics.h"

#include <algorithm>
#include <cmath>
#include <sstream>

namespace llama_controller {
namespace {

// Tolerance on reachability and joint limits, so that a pose computed from the
// limits themselves round-trips.
constexpr double kLimitTolerance = 1e-9;

Status outOfRange(const char* what, double value, double lower, double upper) {
  std::ostringstream os;
  os << what << " = " << value << " outside its range [" << lower << ", " << upper << "]";
  return Status::failure(os.str());
}

bool within(double value, const Eigen::Vector2d& limits) {
  return value >= limits(0) - kLimitTolerance && value <= limits(1) + kLimitTolerance;
}

}  // namespace

LegKinematics::LegKinematics(const llama_description::LegGeometry& geometry)
    : geometry_(geometry), l1_(geometry.thigh_length), l2_(geometry.shank_length), offset_(geometry.abad_offset) {
  // R grows monotonically as the knee straightens on the backward branch [-pi, 0].
  const double most_bent = std::max(geometry.knee_limits(0), -M_PI);
  const double straightest = std::min(geometry.knee_limits(1), 0.0);
  min_length_ = lengthAtKnee(most_bent);
  max_length_ = lengthAtKnee(straightest);
}

double LegKinematics::lengthAtKnee(double knee) const {
  return std::sqrt(l1_ * l1_ + l2_ * l2_ + 2.0 * l1_ * l2_ * std::cos(knee));
}

void LegKinematics::evaluate(const LegJointVector& q, VirtualVector* x, Eigen::Matrix3d* j) const {
  const double c2 = std::cos(q(2)), s2 = std::sin(q(2));
  const double r2 = l1_ * l1_ + l2_ * l2_ + 2.0 * l1_ * l2_ * c2;
  const double r = std::sqrt(r2);
  const double beta = std::atan2(l2_ * s2, l1_ + l2_ * c2);
  (*x)(kVirtualR) = r;
  (*x)(kVirtualPhi) = -(q(1) + beta);
  (*x)(kVirtualPsi) = q(0);
  // dR/dq2 = -l1 l2 sin q2 / R; dbeta/dq2 = (l2^2 + l1 l2 cos q2) / R^2.
  *j << 0.0, 0.0, -l1_ * l2_ * s2 / r, 0.0, -1.0, -(l2_ * l2_ + l1_ * l2_ * c2) / r2, 1.0, 0.0, 0.0;
}

VirtualVector LegKinematics::virtualCoordinates(const LegJointVector& q) const {
  VirtualVector x;
  Eigen::Matrix3d j;
  evaluate(q, &x, &j);
  return x;
}

Eigen::Matrix3d LegKinematics::jacobian(const LegJointVector& q) const {
  VirtualVector x;
  Eigen::Matrix3d j;
  evaluate(q, &x, &j);
  return j;
}

LegJointVector LegKinematics::jointTorques(const LegJointVector& q, const VirtualVector& force) const {
  return jacobian(q).transpose() * force;
}

Status LegKinematics::jointAngles(const VirtualVector& x, LegJointVector* q) const {
  if (!x.allFinite()) return Status::failure("virtual coordinates are not finite");
  const double r = x(kVirtualR);
  if (r < min_length_ - kLimitTolerance || r > max_length_ + kLimitTolerance) {
    return outOfRange("leg length R [m]", r, min_length_, max_length_);
  }
  const double c = std::clamp((r * r - l1_ * l1_ - l2_ * l2_) / (2.0 * l1_ * l2_), -1.0, 1.0);
  const double knee = -std::acos(c);
  const double beta = std::atan2(l2_ * std::sin(knee), l1_ + l2_ * std::cos(knee));
  const LegJointVector result(x(kVirtualPsi), -x(kVirtualPhi) - beta, knee);
  if (!within(result(0), geometry_.abad_limits)) {
    return outOfRange("hip ab/ad angle [rad]", result(0), geometry_.abad_limits(0), geometry_.abad_limits(1));
  }
  if (!within(result(1), geometry_.pitch_limits)) {
    return outOfRange("hip pitch angle [rad]", result(1), geometry_.pitch_limits(0), geometry_.pitch_limits(1));
  }
  if (!within(result(2), geometry_.knee_limits)) {
    return outOfRange("knee angle [rad]", result(2), geometry_.knee_limits(0), geometry_.knee_limits(1));
  }
  *q = result;
  return Status::success();
}

Eigen::Vector3d LegKinematics::toePosition(const LegJointVector& q) const {
  const double xs = -l1_ * std::sin(q(1)) - l2_ * std::sin(q(1) + q(2));
  const double zs = -l1_ * std::cos(q(1)) - l2_ * std::cos(q(1) + q(2));
  const double c0 = std::cos(q(0)), s0 = std::sin(q(0));
  return {xs, c0 * offset_ - s0 * zs, s0 * offset_ + c0 * zs};
}

Eigen::Vector3d LegKinematics::toeFromVirtual(const VirtualVector& x) const {
  const double r = x(kVirtualR), phi = x(kVirtualPhi), psi = x(kVirtualPsi);
  const double xs = r * std::sin(phi), zs = -r * std::cos(phi);
  const double c0 = std::cos(psi), s0 = std::sin(psi);
  return {xs, c0 * offset_ - s0 * zs, s0 * offset_ + c0 * zs};
}

VirtualVector LegKinematics::virtualFromToe(const Eigen::Vector3d& toe) const {
  // In the plane normal to the ab/ad axis the toe is the vector (o, z_s) rotated by psi.
  const double rho2 = toe.y() * toe.y() + toe.z() * toe.z();
  const double zs = -std::sqrt(std::max(rho2 - offset_ * offset_, 0.0));
  double psi = std::atan2(toe.z(), toe.y()) - std::atan2(zs, offset_);
  psi = std::remainder(psi, 2.0 * M_PI);
  return {std::hypot(toe.x(), zs), std::atan2(toe.x(), -zs), psi};
}

VirtualVector LegKinematics::virtualRateFromToe(const VirtualVector& x, const Eigen::Vector3d& toe_velocity) const {
  // toe = R a + o n with the orthonormal leg-plane basis a (along the leg),
  // b (d a / d phi) and n (the rotated y axis); d toe / d psi = e_x x toe.
  const double r = x(kVirtualR), sp = std::sin(x(kVirtualPhi)), cp = std::cos(x(kVirtualPhi));
  const double c0 = std::cos(x(kVirtualPsi)), s0 = std::sin(x(kVirtualPsi));
  const Eigen::Vector3d n(0.0, c0, s0);
  const Eigen::Vector3d a(sp, s0 * cp, -c0 * cp);
  const Eigen::Vector3d b(cp, -s0 * sp, c0 * sp);
  const double psi_rate = n.dot(toe_velocity) / (r * cp);
  const double r_rate = a.dot(toe_velocity) + offset_ * cp * psi_rate;
  const double phi_rate = (b.dot(toe_velocity) - offset_ * sp * psi_rate) / r;
  return {r_rate, phi_rate, psi_rate};
}

}  // namespace llama_controller
