// The Hunt-Crossley / Coulomb contact law on its own (no Bullet).
#include <gtest/gtest.h>

#include "llama_bullet_sim/ground_contact.h"

namespace llama_bullet_sim {
namespace {

ContactKinematics pointMass(double mass, double z, const Eigen::Vector3d& v) {
  ContactKinematics k;
  k.point = Eigen::Vector3d(0.3, -0.2, z);
  k.velocity = v;
  k.free_velocity = v;
  k.mobility = Eigen::Matrix3d::Identity() / mass;
  return k;
}

TEST(GroundContactLaw, NormalLawIsHuntCrossleyWithSaturatedDamping) {
  const GroundContactLaw law{GroundContactParams()};
  EXPECT_DOUBLE_EQ(law.normalForce(-1e-6, 1.0), 0.0);
  EXPECT_DOUBLE_EQ(law.normalForce(0.0, 5.0), 0.0) << "continuous at touch-down";
  // Below the 1e-4 m ramp: K d + (B / d_ref) d dd.
  EXPECT_NEAR(law.normalForce(5e-5, 0.2), 1e6 * 5e-5 + 1e3 * 0.5 * 0.2, 1e-9);
  // Beyond it: K d + B dd.
  EXPECT_NEAR(law.normalForce(3e-4, 0.2), 1e6 * 3e-4 + 1e3 * 0.2, 1e-9);
  // Never pulls: separating fast.
  EXPECT_DOUBLE_EQ(law.normalForce(3e-4, -10.0), 0.0);
}

TEST(GroundContactLaw, NoForceWhenNotTouching) {
  const GroundContactLaw law{GroundContactParams()};
  ContactPointState state;
  EXPECT_EQ(law.force(pointMass(1.0, 1e-9, Eigen::Vector3d(1, 0, -3)), 5e-4, &state), Eigen::Vector3d::Zero());
  EXPECT_EQ(state.mode, ContactMode::kSeparated);
}

TEST(GroundContactLaw, NeverAdhesive) {
  const GroundContactLaw law{GroundContactParams()};
  ContactPointState state;
  // Penetrating but leaving at 5 m/s: the damper would pull, the law clips to zero.
  const Eigen::Vector3d f = law.force(pointMass(0.2, -1e-4, Eigen::Vector3d(0, 0, 5.0)), 5e-4, &state);
  EXPECT_GE(f.z(), 0.0);
  EXPECT_EQ(f, Eigen::Vector3d::Zero());
}

TEST(GroundContactLaw, StaticFrictionHoldsUpToMuSThenKineticSlides) {
  GroundContactParams p;
  const GroundContactLaw law{p};
  const double dt = 5e-4, mass = 1.0;
  // At rest at the equilibrium depth under gravity (which alone would move it
  // dt g down by the end of the step): the implicit damper leaves F_n = K d = m g.
  ContactPointState state;
  ContactKinematics k = pointMass(mass, -mass * 9.81 / p.stiffness, Eigen::Vector3d::Zero());
  k.free_velocity = Eigen::Vector3d(0, 0, -9.81 * dt);
  Eigen::Vector3d f = law.force(k, dt, &state);
  EXPECT_EQ(state.mode, ContactMode::kStick);
  EXPECT_NEAR(f.z(), 9.81, 1e-9);
  k.point.x() += 1e-5;
  f = law.force(k, dt, &state);
  EXPECT_EQ(state.mode, ContactMode::kStick);
  EXPECT_LT(f.x(), 0.0);
  EXPECT_LE(f.head<2>().norm(), p.static_friction * f.z());
  // Dragged 1 mm: the anchor spring would need 1000 N > mu_s F_n, so it slips at mu_k F_n.
  k.point.x() += 1e-3;
  k.velocity.x() = 0.5;
  k.free_velocity.x() = 0.5;
  f = law.force(k, dt, &state);
  EXPECT_EQ(state.mode, ContactMode::kSlip);
  EXPECT_NEAR(f.x(), -p.kinetic_friction * f.z(), 1e-12);
  EXPECT_NEAR(f.y(), 0.0, 1e-12);
  // Still sliding fast: kinetic, opposite the slip velocity.
  k.velocity = k.free_velocity = Eigen::Vector3d(0.0, -0.3, 0.0);
  f = law.force(k, dt, &state);
  EXPECT_EQ(state.mode, ContactMode::kSlip);
  EXPECT_NEAR(f.y(), p.kinetic_friction * f.z(), 1e-12);
  // Below the stick speed it grips again at a new anchor.
  k.velocity = k.free_velocity = Eigen::Vector3d(0.0, -0.5 * p.stick_velocity, 0.0);
  f = law.force(k, dt, &state);
  EXPECT_EQ(state.mode, ContactMode::kStick);
  EXPECT_EQ(state.anchor, k.point.head<2>());
}

TEST(GroundContactLaw, KineticFrictionStopsButDoesNotReverseASlip) {
  const GroundContactLaw law{GroundContactParams()};
  ContactPointState state;
  state.mode = ContactMode::kSlip;
  // A light foot (0.05 kg) slipping at 2 cm/s under 100 N: mu_k F_n dt / m = 0.7 m/s would
  // reverse it; the law only takes the 2 cm/s out.
  const double mass = 0.05, dt = 5e-4;
  const ContactKinematics k = pointMass(mass, -1e-4, Eigen::Vector3d(0.02, 0, 0));
  const Eigen::Vector3d f = law.force(k, dt, &state);
  EXPECT_NEAR(k.velocity.x() + dt * f.x() / mass, 0.0, 1e-12);
}

TEST(GroundContactParams, ValidationNamesTheField) {
  GroundContactParams p;
  EXPECT_TRUE(p.validate().ok());
  p.kinetic_friction = 1.5;
  EXPECT_NE(p.validate().error.find("kinetic_friction"), std::string::npos);
  p = GroundContactParams();
  p.damping_depth = 0.0;
  EXPECT_NE(p.validate().error.find("damping_depth"), std::string::npos);
}

}  // namespace
}  // namespace llama_bullet_sim
