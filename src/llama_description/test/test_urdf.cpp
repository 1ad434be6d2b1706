// The committed URDF, read with urdfdom: mass, joints, limits, feet, inertia validity.
#include <gtest/gtest.h>
#include <urdf_model/model.h>
#include <urdf_parser/urdf_parser.h>

#include <Eigen/Eigenvalues>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <fstream>
#include <sstream>

#include "llama_description/params.h"
#include "llama_description/robot_description.h"

namespace llama_description {
namespace {

std::string readFile(const std::string& path) {
  std::ifstream in(path);
  std::stringstream s;
  s << in.rdbuf();
  return s.str();
}

class UrdfTest : public ::testing::Test {
 protected:
  void SetUp() override {
    model_ = urdf::parseURDF(readFile(defaultUrdfFile()));
    ASSERT_TRUE(model_) << defaultUrdfFile();
    ASSERT_TRUE(loadMotorParams(defaultMotorsFile(), &motors_).ok());
  }
  urdf::ModelInterfaceSharedPtr model_;
  MotorParams motors_;
};

TEST_F(UrdfTest, TotalMassIs64kg) {
  std::vector<urdf::LinkSharedPtr> links;
  model_->getLinks(links);
  double mass = 0.0;
  for (const auto& l : links) mass += l->inertial ? l->inertial->mass : 0.0;
  EXPECT_NEAR(mass, 64.0, 1e-9);
}

TEST_F(UrdfTest, TwelveActuatedRevoluteJointsWithMotorLimits) {
  int revolute = 0;
  for (const auto& [name, joint] : model_->joints_) {
    if (joint->type == urdf::Joint::FIXED) continue;
    ASSERT_EQ(joint->type, urdf::Joint::REVOLUTE) << name;
    ++revolute;
    ASSERT_TRUE(joint->limits) << name;
    // Effort and speed of Table I's motor seen through the gear ratio.
    EXPECT_NEAR(joint->limits->effort, motors_.jointEffortLimit(), 1e-2) << name;
    EXPECT_NEAR(joint->limits->velocity, motors_.jointVelocityLimit(), 1e-3) << name;
    EXPECT_LT(joint->limits->lower, joint->limits->upper) << name;
  }
  EXPECT_EQ(revolute, kNumJoints);
  for (int i = 0; i < kNumJoints; ++i) EXPECT_TRUE(model_->getJoint(jointName(i))) << jointName(i);
}

TEST_F(UrdfTest, FourSphericalFeet) {
  for (Leg leg : kAllLegs) {
    auto foot = model_->getLink(footLinkName(leg));
    ASSERT_TRUE(foot) << footLinkName(leg);
    ASSERT_TRUE(foot->collision);
    auto sphere = std::dynamic_pointer_cast<urdf::Sphere>(foot->collision->geometry);
    ASSERT_TRUE(sphere) << footLinkName(leg);
    EXPECT_GT(sphere->radius, 0.0);
  }
}

TEST_F(UrdfTest, InertiasArePhysicallyValid) {
  std::vector<urdf::LinkSharedPtr> links;
  model_->getLinks(links);
  for (const auto& l : links) {
    ASSERT_TRUE(l->inertial) << l->name;
    const auto& in = *l->inertial;
    EXPECT_GT(in.mass, 0.0) << l->name;
    Eigen::Matrix3d I;
    I << in.ixx, in.ixy, in.ixz, in.ixy, in.iyy, in.iyz, in.ixz, in.iyz, in.izz;
    Eigen::SelfAdjointEigenSolver<Eigen::Matrix3d> es(I);
    const Eigen::Vector3d p = es.eigenvalues();
    EXPECT_GT(p.minCoeff(), 0.0) << l->name;
    // Triangle inequality on the principal moments.
    EXPECT_LE(p(0), p(1) + p(2)) << l->name;
    EXPECT_LE(p(1), p(0) + p(2)) << l->name;
    EXPECT_LE(p(2), p(0) + p(1)) << l->name;
  }
}

TEST_F(UrdfTest, StandingEnvelopeIs07x04x05) {
  RobotDescription d;
  Status s = loadRobotDescription(defaultUrdfFile(), &d);
  ASSERT_TRUE(s.ok()) << s.error;
  EXPECT_NEAR(d.total_mass, 64.0, 1e-9);
  EXPECT_NEAR(d.trunk_size.x(), 0.7, 1e-9);
  // Standing at the nominal leg length of Table II (0.40 m hip-to-toe), feet under the hips.
  const LegGeometry& g = d.legs[0];
  const double hip_height = 0.40 + g.foot_radius;
  EXPECT_NEAR(hip_height + d.trunk_size.z() / 2, 0.5, 0.01);
  const double width = 2 * (g.abad_origin.y() + g.abad_offset + g.foot_radius);
  EXPECT_NEAR(width, 0.4, 0.01);
  EXPECT_GE(g.thigh_length + g.shank_length, 0.45) << "must reach L_nom's upper bound";
}

TEST(UrdfGenerator, CommittedFileMatchesGenerator) {
  const std::string out = testing::TempDir() + "/llama_generated.urdf";
  const std::string cmd =
      std::string("/usr/bin/python3 ") + LLAMA_DESCRIPTION_SOURCE_DIR + "/scripts/generate_urdf.py " + out;
  ASSERT_EQ(std::system(cmd.c_str()), 0) << cmd;
  EXPECT_EQ(readFile(out), readFile(std::string(LLAMA_DESCRIPTION_SOURCE_DIR) + "/urdf/llama.urdf"))
      << "urdf/llama.urdf is stale: rerun scripts/generate_urdf.py urdf/llama.urdf";
  std::remove(out.c_str());
}

TEST(RobotDescription, MissingFileIsAnError) {
  RobotDescription d;
  Status s = loadRobotDescription("/nonexistent/llama.urdf", &d);
  EXPECT_FALSE(s.ok());
  EXPECT_NE(s.error.find("cannot open"), std::string::npos) << s.error;
}

}  // namespace
}  // namespace llama_description
