#pragma once

#include "llama_controller/leg_kinematics.h"

namespace llama_controller {

/// Stiffness and damping of the PD law on (R, phi, psi) (Table II).
struct VirtualGains {
  /// (K_R [N/m], K_phi [N m/rad], K_psi [N m/rad])
  VirtualVector stiffness = VirtualVector(16000.0, 695.0, 500.0);
  /// (B_R [N s/m], B_phi [N m s/rad], B_psi [N m s/rad])
  VirtualVector damping = VirtualVector(500.0, 13.25, 49.8);
};

/// Virtual force F = K (x_des - x) + B (xdot_des - xdot), element-wise: a spring
/// to the target and a damper on the tracking-error rate in each coordinate.
/// Joint torques are then LegKinematics::jointTorques(q, F) = J^T F.
inline VirtualVector virtualPdForce(const VirtualGains& gains, const VirtualVector& x_des,
                                    const VirtualVector& xdot_des, const VirtualVector& x, const VirtualVector& xdot) {
  return gains.stiffness.cwiseProduct(x_des - x) + gains.damping.cwiseProduct(xdot_des - xdot);
}

}  // namespace llama_controller
