#pragma once

#include <Eigen/Core>

#include "llama_description/params.h"

namespace llama_bullet_sim {

using llama_description::Status;

/// Ground contact of Table I plus the two numbers the paper leaves open.
struct GroundContactParams {
  double stiffness = 1.0e6;             //!< K [N/m] (Table I)
  double damping = 1.0e3;               //!< B [N s/m] (Table I)
  double static_friction = 1.0;         //!< mu_s (Table I)
  double kinetic_friction = 0.7;        //!< mu_k (Table I)
  double stick_velocity = 0.01;         //!< below this slip speed a sliding contact sticks again [m/s]
  double damping_depth = 1.0e-4;        //!< Hunt-Crossley ramp: damping reaches B at this depth [m]
  double tangential_stiffness = 1.0e6;  //!< stick anchor spring [N/m] (= K)
  double tangential_damping = 1.0e3;    //!< stick anchor damper [N s/m] (= B)

  /// Table I values (K, B, mu_s, mu_k, stick speed); the anchor spring and damper take K and B.
  static GroundContactParams fromTable(const llama_description::ContactParams& table);
  Status validate() const;
};

enum class ContactMode { kSeparated, kStick, kSlip };

/// What a contact point remembers between steps.
struct ContactPointState {
  ContactMode mode = ContactMode::kSeparated;
  Eigen::Vector2d anchor = Eigen::Vector2d::Zero();  //!< ground point the sticking contact is tied to [m]
};

/// Kinematics of one body point against the ground plane z = 0 for one step.
struct ContactKinematics {
  Eigen::Vector3d point = Eigen::Vector3d::Zero();     //!< lowest point of the sphere, world [m]
  Eigen::Vector3d velocity = Eigen::Vector3d::Zero();  //!< velocity of that material point, world [m/s]
  /// Velocity the point would have at the end of the step without this
  /// contact's force (gravity, joint torques, other contacts) [m/s].
  Eigen::Vector3d free_velocity = Eigen::Vector3d::Zero();
  /// Mobility W = J M^-1 J^T of the point [1/kg]: velocity change per unit impulse.
  Eigen::Matrix3d mobility = Eigen::Matrix3d::Zero();
};

/// Hunt-Crossley normal force with Coulomb stick/slip friction against z = 0.
///
/// Normal law, penetration d = -point.z, rate dd = -velocity.z:
///   F_n = max(0, K d + B min(1, d / d_ref) dd)    for d > 0, else 0.
/// Below d_ref this is Hunt-Crossley's K d + lambda d dd with lambda = B / d_ref; above it the
/// damper saturates at Table I's B. The force is continuous at touch-down and never pulls.
///
/// Friction: on touch-down the contact sticks to an anchor on the ground; while sticking
/// F_t = -k_t (p - anchor) - b_t v_t as long as |F_t| <= mu_s F_n, otherwise it slips with
/// F_t = -mu_k F_n v_t / |v_t|. A slipping contact sticks again (new anchor) once its slip
/// speed falls below stick_velocity.
///
/// Integration: the springs use the start-of-step position (symplectic Euler, as Bullet
/// integrates everything else); the dampers use the end-of-step velocity
/// u+ = free_velocity + dt W F, solved for F, which keeps light feet stable and leaves
/// the static equilibrium at K d = load (docs/simulator.md). Kinetic friction never
/// reverses the slip velocity within one step.
class GroundContactLaw {
 public:
  explicit GroundContactLaw(const GroundContactParams& params) : p_(params) {}

  /// Normal force of the law evaluated explicitly [N].
  double normalForce(double depth, double depth_rate) const;
  /// Damping coefficient at penetration @p depth [N s/m].
  double dampingAt(double depth) const;
  /// Force on the body at the contact point for a step of @p dt [s]; updates @p state.
  Eigen::Vector3d force(const ContactKinematics& kin, double dt, ContactPointState* state) const;

  const GroundContactParams& params() const { return p_; }

 private:
  Eigen::Vector3d slip(const ContactKinematics& kin, double dt, const Eigen::Vector2d& direction, double depth,
                       bool limit_to_stop) const;
  GroundContactParams p_;
};

}  // namespace llama_bullet_sim
