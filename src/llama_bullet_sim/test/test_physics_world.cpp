// Bullet world built from URDF: kinematics against urdfdom, the ground contact
// law in the integrator (rest depth, free flight, impact damping), Coulomb
// friction on an incline.
#include <gtest/gtest.h>
#include <urdf_parser/urdf_parser.h>

#include <cmath>
#include <functional>
#include <map>
#include <random>

#include "llama_bullet_sim/physics_world.h"
#include "llama_description/robot_description.h"
#include "test_util.h"

namespace llama_bullet_sim {
namespace {

constexpr double kG = 9.81;

std::unique_ptr<PhysicsWorld> makeWorld(const std::string& urdf_text, const std::string& name,
                                        PhysicsParams params = PhysicsParams()) {
  std::unique_ptr<PhysicsWorld> w;
  const Status s = PhysicsWorld::create(test::writeTemp(name, urdf_text), params, &w);
  EXPECT_TRUE(s.ok()) << s.error;
  return w;
}

Eigen::Isometry3d at(double x, double y, double z) {
  Eigen::Isometry3d t = Eigen::Isometry3d::Identity();
  t.translation() = Eigen::Vector3d(x, y, z);
  return t;
}

Eigen::Isometry3d toEigen(const urdf::Pose& p) {
  Eigen::Isometry3d t = Eigen::Isometry3d::Identity();
  t.linear() = Eigen::Quaterniond(p.rotation.w, p.rotation.x, p.rotation.y, p.rotation.z).toRotationMatrix();
  t.translation() = Eigen::Vector3d(p.position.x, p.position.y, p.position.z);
  return t;
}

TEST(PhysicsWorld, LinkPosesMatchUrdfKinematicsAtRandomJointAngles) {
  const std::string file = llama_description::defaultUrdfFile();
  std::unique_ptr<PhysicsWorld> w;
  ASSERT_TRUE(PhysicsWorld::create(file, PhysicsParams(), &w).ok());
  urdf::ModelInterfaceSharedPtr model = urdf::parseURDFFile(file);
  ASSERT_TRUE(model);
  EXPECT_NEAR(w->totalMass(), 64.0, 1e-9);
  ASSERT_EQ(w->jointNames().size(), 12u);
  std::mt19937 rng(42);
  std::uniform_real_distribution<double> angle(-0.5, 0.5);
  for (int trial = 0; trial < 5; ++trial) {
    Eigen::VectorXd q(12);
    for (int i = 0; i < 12; ++i) q[i] = angle(rng);
    Eigen::Isometry3d base = at(0.3, -0.2, 0.8);
    base.linear() = Eigen::AngleAxisd(angle(rng), Eigen::Vector3d(0.3, 0.5, 0.8).normalized()).toRotationMatrix();
    w->setJointPositions(q);
    w->setBasePose(base);
    // Independent forward kinematics from urdfdom's joint transforms.
    std::function<Eigen::Isometry3d(const urdf::Link&)> fk = [&](const urdf::Link& link) -> Eigen::Isometry3d {
      if (!link.parent_joint) return base;
      const urdf::Joint& j = *link.parent_joint;
      Eigen::Isometry3d t = fk(*model->getLink(j.parent_link_name)) * toEigen(j.parent_to_joint_origin_transform);
      if (j.type == urdf::Joint::REVOLUTE) {
        t.rotate(Eigen::AngleAxisd(q[w->findJoint(j.name)], Eigen::Vector3d(j.axis.x, j.axis.y, j.axis.z)));
      }
      return t;
    };
    std::vector<urdf::LinkSharedPtr> links;
    model->getLinks(links);
    for (const auto& link : links) {
      const Eigen::Isometry3d expected = fk(*link);
      const Eigen::Isometry3d actual = w->linkPose(link->name);
      EXPECT_LT((expected.translation() - actual.translation()).norm(), 1e-12) << link->name;
      EXPECT_LT((expected.linear() - actual.linear()).norm(), 1e-12) << link->name;
    }
  }
}

TEST(PhysicsWorld, FreeFlightHasNoContactForce) {
  auto w = makeWorld(test::sphereUrdf(2.0, 0.05), "ball2.urdf");
  w->setBasePose(at(0, 0, 0.3));
  const double dt = w->params().time_step;
  for (int n = 1; n <= 200; ++n) {
    w->step();
    // Symplectic Euler under gravity alone: z_n = z_0 - g dt^2 n (n + 1) / 2.
    EXPECT_NEAR(w->basePose().translation().z(), 0.3 - kG * dt * dt * n * (n + 1) / 2, 1e-12);
    ASSERT_EQ(w->groundContacts().size(), 1u);
    EXPECT_FALSE(w->groundContacts()[0].touching);
    EXPECT_EQ(w->groundContacts()[0].force, Eigen::Vector3d::Zero());
  }
}

TEST(PhysicsWorld, DroppedSphereRestsAtTheStaticPenetration) {
  for (double mass : {1.0, 20.0}) {
    auto w = makeWorld(test::sphereUrdf(mass, 0.05), "ball.urdf");
    w->setBasePose(at(0, 0, 0.15));            // 0.1 m above the ground
    for (int i = 0; i < 4000; ++i) w->step();  // 2 s
    const GroundContactReport& c = w->groundContacts()[0];
    ASSERT_TRUE(c.touching);
    const double expected = mass * kG / 1.0e6;  // K delta = m g
    EXPECT_NEAR(c.depth, expected, 1e-3 * expected) << "mass " << mass;
    EXPECT_NEAR(c.force.z(), mass * kG, 1e-3 * mass * kG);
    EXPECT_NEAR(0.05 - w->basePose().translation().z(), expected, 1e-3 * expected);
    EXPECT_LT(w->baseLinearVelocity().norm(), 1e-5);
  }
}

/// Highest point of the sphere's centre after its first bounce [m].
double reboundApex(double damping) {
  PhysicsParams p;
  p.contact.damping = damping;
  auto w = makeWorld(test::sphereUrdf(0.5, 0.05), "bounce.urdf", p);
  w->setBasePose(at(0, 0, 0.1));  // 0.05 m drop
  bool touched = false;
  for (int i = 0; i < 2000; ++i) {
    w->step();
    if (w->groundContacts()[0].touching) touched = true;
    if (touched && w->baseLinearVelocity().z() <= 0.0 && !w->groundContacts()[0].touching) {
      return w->basePose().translation().z();
    }
  }
  return 0.05;
}

TEST(PhysicsWorld, DampingRemovesEnergyOnImpact) {
  // Without damping the explicit spring keeps the energy: it bounces back up.
  const double elastic = reboundApex(0.0);
  EXPECT_NEAR(elastic - 0.05, 0.05, 0.005);
  // Table I damping on a 0.5 kg sphere takes most of it.
  const double damped = reboundApex(1.0e3);
  EXPECT_LT(damped - 0.05, 0.25 * 0.05);
  EXPECT_GE(damped, 0.05 - 1e-4);
}

Eigen::Vector3d slopeGravity(double slope) { return kG * Eigen::Vector3d(std::sin(slope), 0.0, -std::cos(slope)); }

/// The sled resting on the level ground (with its static penetration).
std::unique_ptr<PhysicsWorld> sledAtRest(double slope) {
  PhysicsParams p;
  p.gravity = slopeGravity(slope);
  auto w = makeWorld(test::sledUrdf(), "sled.urdf", p);
  EXPECT_EQ(w->groundContactPoints().size(), 4u);
  w->setBasePose(at(0, 0, 0.02 - 10 * kG * std::cos(slope) / 4 / 1e6));
  return w;
}

TEST(PhysicsWorld, StaticFrictionHoldsBelowAtanMuS) {
  for (double slope : {0.3, 0.6, 0.75}) {  // tan = 0.31, 0.68, 0.93 < mu_s = 1
    // Tilt the plane slowly (gravity turns over 0.5 s), then hold for 1 s.
    auto w = sledAtRest(0.0);
    for (int i = 1; i <= 1000; ++i) {
      w->setGravity(slopeGravity(slope * std::min(1.0, i / 1000.0)));
      w->step();
    }
    const double x0 = w->basePose().translation().x();
    for (int i = 0; i < 2000; ++i) w->step();
    EXPECT_LT(std::abs(w->basePose().translation().x() - x0), 1e-5) << "slope " << slope;
    EXPECT_LT(std::abs(w->baseLinearVelocity().x()), 1e-4) << "slope " << slope;
    for (const GroundContactReport& c : w->groundContacts()) {
      EXPECT_EQ(c.mode, ContactMode::kStick);
      EXPECT_LE(c.force.head<2>().norm(), 1.0 * c.force.z());
    }
  }
}

TEST(PhysicsWorld, KineticFrictionAboveAtanMuS) {
  for (double slope : {0.82, 1.0}) {  // tan = 1.07, 1.56 > mu_s = 1
    auto w = sledAtRest(slope);
    double v_half = 0.0;
    for (int i = 1; i <= 2000; ++i) {
      w->step();
      if (i == 1000) v_half = w->baseLinearVelocity().x();
    }
    // Sliding: g sin - mu_k g cos along the slope.
    const double a = (w->baseLinearVelocity().x() - v_half) / 0.5;
    const double expected = kG * (std::sin(slope) - 0.7 * std::cos(slope));
    EXPECT_NEAR(a, expected, 0.01 * expected) << "slope " << slope;
    for (const GroundContactReport& c : w->groundContacts()) {
      EXPECT_EQ(c.mode, ContactMode::kSlip);
      EXPECT_NEAR(-c.force.x(), 0.7 * c.force.z(), 1e-9);
    }
  }
}

TEST(PhysicsWorld, SlidingBodyDeceleratesAtTheKineticRateThenSticks) {
  // Launched downhill at 2 m/s on tan = 0.36: decelerates at g (0.7 cos - sin) = 3.10 m/s^2.
  const double slope = 0.35;
  auto w = sledAtRest(slope);
  w->setBaseVelocity(Eigen::Vector3d(2.0, 0, 0), Eigen::Vector3d::Zero());
  for (int i = 0; i < 400; ++i) w->step();
  const double v1 = w->baseLinearVelocity().x();
  for (int i = 0; i < 400; ++i) w->step();
  const double v2 = w->baseLinearVelocity().x();
  const double expected = kG * (0.7 * std::cos(slope) - std::sin(slope));
  EXPECT_NEAR((v1 - v2) / 0.2, expected, 0.01 * expected);
  for (int i = 0; i < 2000; ++i) w->step();  // stops after ~0.65 s and stays
  EXPECT_LT(std::abs(w->baseLinearVelocity().x()), 1e-4);
  for (const GroundContactReport& c : w->groundContacts()) EXPECT_EQ(c.mode, ContactMode::kStick);
}

TEST(PhysicsWorld, RejectsUnsupportedModels) {
  std::unique_ptr<PhysicsWorld> w;
  Status s = PhysicsWorld::create("/nonexistent.urdf", PhysicsParams(), &w);
  EXPECT_FALSE(s.ok());
  PhysicsParams p;
  p.time_step = -1.0;
  s = PhysicsWorld::create(llama_description::defaultUrdfFile(), p, &w);
  EXPECT_NE(s.error.find("time_step"), std::string::npos) << s.error;
  const std::string massless =
      "<robot name='r'><link name='a'/><link name='b'><inertial><mass value='1'/>"
      "<inertia ixx='1' iyy='1' izz='1' ixy='0' ixz='0' iyz='0'/></inertial></link>"
      "<joint name='j' type='revolute'><parent link='a'/><child link='b'/><axis xyz='0 0 1'/>"
      "<limit lower='-1' upper='1' effort='1' velocity='1'/></joint></robot>";
  s = PhysicsWorld::create(test::writeTemp("massless.urdf", massless), PhysicsParams(), &w);
  EXPECT_NE(s.error.find("root link 'a' needs a positive mass"), std::string::npos) << s.error;
}

}  // namespace
}  // namespace llama_bullet_sim
