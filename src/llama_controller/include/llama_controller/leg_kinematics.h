#pragma once

#include <Eigen/Core>

#include "llama_description/params.h"
#include "llama_description/robot_description.h"

namespace llama_controller {

using llama_description::Status;

/// Joint angles (or speeds, torques) of one leg: (hip ab/ad, hip pitch, knee),
/// the order of llama_description::LegJoint.
using LegJointVector = Eigen::Vector3d;
/// Generalized coordinates of the virtual RRP leg (or their rates, or the
/// generalized forces (F_R [N], tau_phi [N m], tau_psi [N m])), indexed by
/// kVirtualR, kVirtualPhi, kVirtualPsi.
using VirtualVector = Eigen::Vector3d;

constexpr int kVirtualR = 0;    //!< R [m]: hip pitch joint -> toe (foot sphere centre)
constexpr int kVirtualPhi = 1;  //!< phi [rad]: sagittal angle of the hip-toe line, + = toe forward
constexpr int kVirtualPsi = 2;  //!< psi [rad]: abduction angle = hip ab/ad joint angle

/// Kinematics of one serial 3-DoF LLAMA leg seen as the virtual RRP manipulator
/// of Fig. 3a (Section II-B-2).
///
/// Frames: the "hip frame" has base_link's axes and its origin at the leg's
/// ab/ad joint (LegGeometry::abad_origin). At zero angles the hip pitch joint is
/// at (0, o, 0) (o = abad_offset, signed) and the toe at (0, o, -(l1 + l2)).
/// With q = (q0, q1, q2) = (ab/ad about x, pitch about y, knee about y):
///   toe = Rx(q0) * (x_s, o, z_s),
///   x_s = -l1 sin q1 - l2 sin(q1 + q2),  z_s = -l1 cos q1 - l2 cos(q1 + q2).
/// The virtual leg is  toe = Rx(psi) * (R sin phi, o, -R cos phi), so
///   R   = sqrt(l1^2 + l2^2 + 2 l1 l2 cos q2)         (depends on the knee only),
///   phi = -(q1 + beta(q2)),  beta = atan2(l2 sin q2, l1 + l2 cos q2),
///   psi = q0.
/// The knee bends backwards (q2 < 0); the inverse map uses that branch.
class LegKinematics {
 public:
  explicit LegKinematics(const llama_description::LegGeometry& geometry);

  /// (R, phi, psi) of joint angles @p q.
  VirtualVector virtualCoordinates(const LegJointVector& q) const;
  /// J = d(R, phi, psi)/dq (3x3). Virtual rates are J * qdot; joint torques
  /// realising a virtual force F are J^T * F.
  Eigen::Matrix3d jacobian(const LegJointVector& q) const;
  /// Coordinates and Jacobian together, sharing the trigonometry (hot path).
  void evaluate(const LegJointVector& q, VirtualVector* x, Eigen::Matrix3d* jacobian) const;

  /// Inverse map (R, phi, psi) -> joint angles on the backward-knee branch.
  /// Fails, leaving @p q unchanged, when R is outside [minLength(), maxLength()]
  /// or a joint would leave its URDF limits (the message names the joint).
  Status jointAngles(const VirtualVector& x, LegJointVector* q) const;

  /// tau = J(q)^T * F for a virtual force F = (F_R [N], tau_phi [N m], tau_psi [N m]).
  LegJointVector jointTorques(const LegJointVector& q, const VirtualVector& force) const;

  /// Toe position in the hip frame [m] from joint angles.
  Eigen::Vector3d toePosition(const LegJointVector& q) const;
  /// Toe position in the hip frame [m] from virtual coordinates.
  Eigen::Vector3d toeFromVirtual(const VirtualVector& x) const;
  /// Virtual coordinates of a toe position in the hip frame. Uses the branch
  /// with the toe below the hip pitch axis (z_s < 0).
  /// @pre the toe is farther than |o| from the ab/ad axis.
  VirtualVector virtualFromToe(const Eigen::Vector3d& toe) const;
  /// Virtual rates of a toe moving at @p toe_velocity [m/s] while at virtual
  /// coordinates @p x. @pre R cos(phi) != 0 (toe not level with the hip).
  VirtualVector virtualRateFromToe(const VirtualVector& x, const Eigen::Vector3d& toe_velocity) const;

  /// Shortest and longest reachable R [m] within the knee limits.
  double minLength() const { return min_length_; }
  double maxLength() const { return max_length_; }
  const llama_description::LegGeometry& geometry() const { return geometry_; }

 private:
  double lengthAtKnee(double knee) const;

  llama_description::LegGeometry geometry_;
  double l1_, l2_, offset_;
  double min_length_, max_length_;
};

}  // namespace llama_controller
