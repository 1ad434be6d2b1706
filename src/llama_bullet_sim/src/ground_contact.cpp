#include "llama_bullet_sim/ground_contact.h"

#include <Eigen/LU>
#include <algorithm>
#include <cmath>
#include <sstream>

namespace llama_bullet_sim {
namespace {

Status requirePositive(const char* key, double v) {
  if (std::isfinite(v) && v > 0.0) return Status::success();
  std::ostringstream os;
  os << "ground contact: " << key << " must be a positive finite number, got " << v;
  return Status::failure(os.str());
}

Status requireNonNegative(const char* key, double v) {
  if (std::isfinite(v) && v >= 0.0) return Status::success();
  std::ostringstream os;
  os << "ground contact: " << key << " must be a non-negative finite number, got " << v;
  return Status::failure(os.str());
}

}  // namespace

GroundContactParams GroundContactParams::fromTable(const llama_description::ContactParams& t) {
  GroundContactParams p;
  p.stiffness = t.stiffness;
  p.damping = t.damping;
  p.static_friction = t.static_friction;
  p.kinetic_friction = t.kinetic_friction;
  p.stick_velocity = t.stick_velocity;
  p.tangential_stiffness = t.stiffness;
  p.tangential_damping = t.damping;
  return p;
}

Status GroundContactParams::validate() const {
  for (const auto& [key, v] : {std::pair<const char*, double>{"stiffness", stiffness},
                               {"stick_velocity", stick_velocity},
                               {"damping_depth", damping_depth},
                               {"tangential_stiffness", tangential_stiffness}}) {
    Status s = requirePositive(key, v);
    if (!s.ok()) return s;
  }
  for (const auto& [key, v] : {std::pair<const char*, double>{"damping", damping},
                               {"static_friction", static_friction},
                               {"kinetic_friction", kinetic_friction},
                               {"tangential_damping", tangential_damping}}) {
    Status s = requireNonNegative(key, v);
    if (!s.ok()) return s;
  }
  if (kinetic_friction > static_friction) {
    return Status::failure("ground contact: kinetic_friction must not exceed static_friction");
  }
  return Status::success();
}

double GroundContactLaw::dampingAt(double depth) const {
  if (depth <= 0.0) return 0.0;
  return p_.damping * std::min(1.0, depth / p_.damping_depth);
}

double GroundContactLaw::normalForce(double depth, double depth_rate) const {
  if (depth <= 0.0) return 0.0;
  return std::max(0.0, p_.stiffness * depth + dampingAt(depth) * depth_rate);
}

Eigen::Vector3d GroundContactLaw::force(const ContactKinematics& kin, double dt, ContactPointState* state) const {
  const double depth = -kin.point.z();
  if (depth <= 0.0) {
    state->mode = ContactMode::kSeparated;
    return Eigen::Vector3d::Zero();
  }
  const Eigen::Vector2d p_t = kin.point.head<2>();
  const Eigen::Vector2d v_t = kin.velocity.head<2>();
  if (state->mode == ContactMode::kSeparated || (state->mode == ContactMode::kSlip && v_t.norm() < p_.stick_velocity)) {
    state->mode = ContactMode::kStick;
    state->anchor = p_t;
  }
  if (state->mode == ContactMode::kStick) {
    // Springs at the start-of-step position, dampers at the predicted end-of-step
    // velocity u+ = u_free + dt W F:  F = F_s - D u+  =>  (I + dt D W) F = F_s - D u_free.
    Eigen::Vector3d spring;
    spring << -p_.tangential_stiffness * (p_t - state->anchor), p_.stiffness * depth;
    const Eigen::Vector3d d(p_.tangential_damping, p_.tangential_damping, dampingAt(depth));
    const Eigen::Matrix3d a = Eigen::Matrix3d::Identity() + dt * d.asDiagonal() * kin.mobility;
    const Eigen::Vector3d f = a.partialPivLu().solve(spring - d.cwiseProduct(kin.free_velocity));
    if (f.z() <= 0.0) return Eigen::Vector3d::Zero();
    const double f_t = f.head<2>().norm();
    if (f_t <= p_.static_friction * f.z()) return f;
    state->mode = ContactMode::kSlip;
    const double v = v_t.norm();
    // The push exceeds static friction, so kinetic friction cannot reverse the motion.
    const Eigen::Vector2d dir = v > 1e-12 ? Eigen::Vector2d(v_t / v) : Eigen::Vector2d(-f.head<2>() / f_t);
    return slip(kin, dt, dir, depth, false);
  }
  return slip(kin, dt, v_t / v_t.norm(), depth, true);
}

Eigen::Vector3d GroundContactLaw::slip(const ContactKinematics& kin, double dt, const Eigen::Vector2d& dir,
                                       double depth, bool limit_to_stop) const {
  // Per unit normal force the contact pushes e = (-mu_k dir, 1); the normal damper
  // sees the normal velocity this produces by the end of the step.
  Eigen::Vector3d e;
  e << -p_.kinetic_friction * dir, 1.0;
  const double w_n = std::max(0.0, (kin.mobility * e).z());
  const double c = dampingAt(depth);
  const double f_n = (p_.stiffness * depth - c * kin.free_velocity.z()) / (1.0 + dt * c * w_n);
  if (f_n <= 0.0) return Eigen::Vector3d::Zero();
  double f_t = p_.kinetic_friction * f_n;
  if (limit_to_stop) {
    // Friction may stop the slip within the step but not reverse it:
    // t . (u_free + dt W F) >= 0 with F = (-f_t t, f_n).
    Eigen::Vector3d t;
    t << dir, 0.0;
    const double w_t = t.dot(kin.mobility * t);
    const double reach = t.dot(kin.free_velocity) + dt * f_n * t.dot(kin.mobility.col(2));
    if (w_t > 0.0) f_t = std::clamp(reach / (dt * w_t), 0.0, f_t);
  }
  Eigen::Vector3d f;
  f << -f_t * dir, f_n;
  return f;
}

}  // namespace llama_bullet_sim
