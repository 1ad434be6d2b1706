// Virtual RRP leg: definitions, round trips and Jacobians at seeded random poses.
#include <gtest/gtest.h>

#include <cmath>
#include <random>

#include "llama_controller/leg_kinematics.h"
#include "test_util.h"

namespace llama_controller {
namespace {

using llama_description::jointIndex;
using llama_description::kAllLegs;
using llama_description::Leg;
using llama_description::LegJoint;

constexpr int kPosesPerLeg = 500;

class LegKinematicsTest : public ::testing::Test {
 protected:
  void SetUp() override { description_ = loadDescription(); }

  /// Joint angles uniformly inside the URDF limits.
  LegJointVector randomPose(const llama_description::LegGeometry& g) {
    auto draw = [this](const Eigen::Vector2d& lim) {
      return std::uniform_real_distribution<double>(lim(0), lim(1))(rng_);
    };
    return {draw(g.abad_limits), draw(g.pitch_limits), draw(g.knee_limits)};
  }
  Eigen::Vector3d randomVector(double scale) {
    std::uniform_real_distribution<double> u(-scale, scale);
    return {u(rng_), u(rng_), u(rng_)};
  }

  llama_description::RobotDescription description_;
  std::mt19937 rng_{20240601};
};

TEST_F(LegKinematicsTest, StandingPoseOfTheDescriptionIsStraightDownAtTheGivenLength) {
  const double length = 0.40;
  const llama_description::JointVector q = llama_description::standingPose(description_, length);
  for (Leg leg : kAllLegs) {
    const LegKinematics k(description_.legs[static_cast<int>(leg)]);
    const LegJointVector leg_q = q.segment<3>(jointIndex(leg, LegJoint::kHipAbad));
    const VirtualVector x = k.virtualCoordinates(leg_q);
    EXPECT_NEAR(x(kVirtualR), length, 1e-12);
    EXPECT_NEAR(x(kVirtualPhi), 0.0, 1e-12);
    EXPECT_NEAR(x(kVirtualPsi), 0.0, 1e-12);
    const Eigen::Vector3d toe = k.toePosition(leg_q);
    EXPECT_NEAR(toe.x(), 0.0, 1e-12);
    EXPECT_NEAR(toe.y(), k.geometry().abad_offset, 1e-12);
    EXPECT_NEAR(toe.z(), -length, 1e-12);
  }
}

TEST_F(LegKinematicsTest, SignConventions) {
  const LegKinematics left(description_.legs[static_cast<int>(Leg::kFrontLeft)]);
  const LegKinematics right(description_.legs[static_cast<int>(Leg::kFrontRight)]);
  ASSERT_GT(left.geometry().abad_offset, 0.0);
  ASSERT_LT(right.geometry().abad_offset, 0.0);
  // Positive phi puts the toe forward, positive psi swings it to +y (about +x).
  Eigen::Vector3d toe = left.toeFromVirtual({0.4, 0.2, 0.0});
  EXPECT_GT(toe.x(), 0.0);
  toe = left.toeFromVirtual({0.4, 0.0, 0.2});
  EXPECT_GT(toe.y(), left.geometry().abad_offset);
  // Straightening the (negative) knee lengthens the leg.
  EXPECT_GT(left.virtualCoordinates({0, 0, -0.5})(kVirtualR), left.virtualCoordinates({0, 0, -1.0})(kVirtualR));
  // Longest leg at the straightest knee limit, shortest at the most bent one.
  EXPECT_NEAR(left.maxLength(), left.virtualCoordinates({0, 0, left.geometry().knee_limits(1)})(kVirtualR), 1e-12);
  EXPECT_NEAR(left.minLength(), left.virtualCoordinates({0, 0, left.geometry().knee_limits(0)})(kVirtualR), 1e-12);
}

TEST_F(LegKinematicsTest, ForwardInverseRoundTripAtRandomPoses) {
  for (Leg leg : kAllLegs) {
    const LegKinematics k(description_.legs[static_cast<int>(leg)]);
    for (int i = 0; i < kPosesPerLeg; ++i) {
      const LegJointVector q = randomPose(k.geometry());
      const VirtualVector x = k.virtualCoordinates(q);
      LegJointVector back;
      const Status s = k.jointAngles(x, &back);
      ASSERT_TRUE(s.ok()) << s.error << " at q = " << q.transpose();
      EXPECT_LT((back - q).norm(), 1e-9) << q.transpose();
      // The virtual leg puts the toe where the serial leg does.
      EXPECT_LT((k.toeFromVirtual(x) - k.toePosition(q)).norm(), 1e-12) << q.transpose();
    }
  }
}

TEST_F(LegKinematicsTest, ToeToVirtualRoundTripBelowTheHip) {
  int checked = 0;
  for (Leg leg : kAllLegs) {
    const LegKinematics k(description_.legs[static_cast<int>(leg)]);
    for (int i = 0; i < kPosesPerLeg; ++i) {
      const LegJointVector q = randomPose(k.geometry());
      const VirtualVector x = k.virtualCoordinates(q);
      // virtualFromToe() is defined for toes below the hip pitch axis.
      if (std::abs(x(kVirtualPhi)) > M_PI / 2 - 0.05) continue;
      ++checked;
      EXPECT_LT((k.virtualFromToe(k.toePosition(q)) - x).norm(), 1e-9) << q.transpose();
    }
  }
  EXPECT_GT(checked, kPosesPerLeg);  // most of the 4 x 500 poses qualify
}

TEST_F(LegKinematicsTest, JacobianMatchesFiniteDifferences) {
  const double h = 1e-6;
  for (Leg leg : kAllLegs) {
    const LegKinematics k(description_.legs[static_cast<int>(leg)]);
    for (int i = 0; i < kPosesPerLeg; ++i) {
      const LegJointVector q = randomPose(k.geometry());
      Eigen::Matrix3d numeric;
      for (int j = 0; j < 3; ++j) {
        const LegJointVector dq = h * LegJointVector::Unit(j);
        numeric.col(j) = (k.virtualCoordinates(q + dq) - k.virtualCoordinates(q - dq)) / (2 * h);
      }
      EXPECT_LT((k.jacobian(q) - numeric).cwiseAbs().maxCoeff(), 1e-7) << q.transpose();
    }
  }
}

TEST_F(LegKinematicsTest, ToeVelocityMapsToTheJacobianRates) {
  // A toe moving as the joints move at qdot has virtual rates J qdot.
  const double h = 1e-6;
  for (Leg leg : kAllLegs) {
    const LegKinematics k(description_.legs[static_cast<int>(leg)]);
    for (int i = 0; i < kPosesPerLeg; ++i) {
      const LegJointVector q = randomPose(k.geometry());
      const VirtualVector x = k.virtualCoordinates(q);
      if (std::abs(x(kVirtualPhi)) > M_PI / 2 - 0.2) continue;  // R cos(phi) far from 0
      const LegJointVector qd = randomVector(5.0);
      const Eigen::Vector3d toe_velocity = (k.toePosition(q + h * qd) - k.toePosition(q - h * qd)) / (2 * h);
      EXPECT_LT((k.virtualRateFromToe(x, toe_velocity) - k.jacobian(q) * qd).norm(), 1e-6) << q.transpose();
    }
  }
}

TEST_F(LegKinematicsTest, JacobianTransposeTorquesDoTheVirtualWork) {
  // tau . qdot = F . xdot for every qdot: the torques realise the virtual force.
  for (Leg leg : kAllLegs) {
    const LegKinematics k(description_.legs[static_cast<int>(leg)]);
    for (int i = 0; i < kPosesPerLeg; ++i) {
      const LegJointVector q = randomPose(k.geometry());
      const VirtualVector force = randomVector(500.0);
      const LegJointVector qd = randomVector(5.0);
      const LegJointVector tau = k.jointTorques(q, force);
      EXPECT_NEAR(tau.dot(qd), force.dot(k.jacobian(q) * qd), 1e-9 * (1 + std::abs(tau.dot(qd))));
    }
  }
  // A pure radial push acts on the knee only; a pure phi torque is -tau on the
  // hip pitch plus its knee share; tau_psi is the ab/ad torque.
  const LegKinematics k(description_.legs[0]);
  const LegJointVector q(0.1, 0.5, -1.0);
  const LegJointVector radial = k.jointTorques(q, {100.0, 0.0, 0.0});
  EXPECT_EQ(radial(0), 0.0);
  EXPECT_EQ(radial(1), 0.0);
  EXPECT_GT(radial(2), 0.0);  // extending = straightening the negative knee
  EXPECT_NEAR(k.jointTorques(q, {0.0, 10.0, 0.0})(1), -10.0, 1e-12);
  EXPECT_NEAR(k.jointTorques(q, {0.0, 0.0, 7.0})(0), 7.0, 1e-12);
}

TEST_F(LegKinematicsTest, InverseRejectsUnreachableTargetsNamingTheProblem) {
  const LegKinematics k(description_.legs[0]);
  const LegJointVector before(0.1, 0.2, -0.3);
  LegJointVector q = before;
  Status s = k.jointAngles({k.maxLength() + 0.01, 0.0, 0.0}, &q);
  EXPECT_FALSE(s.ok());
  EXPECT_NE(s.error.find("leg length R"), std::string::npos) << s.error;
  s = k.jointAngles({k.minLength() - 0.01, 0.0, 0.0}, &q);
  EXPECT_NE(s.error.find("leg length R"), std::string::npos) << s.error;
  s = k.jointAngles({0.4, 0.0, k.geometry().abad_limits(1) + 0.1}, &q);
  EXPECT_NE(s.error.find("ab/ad"), std::string::npos) << s.error;
  s = k.jointAngles({0.4, 3.0, 0.0}, &q);
  EXPECT_NE(s.error.find("hip pitch"), std::string::npos) << s.error;
  s = k.jointAngles({std::nan(""), 0.0, 0.0}, &q);
  EXPECT_NE(s.error.find("not finite"), std::string::npos) << s.error;
  EXPECT_EQ(q, before);  // untouched on failure
  EXPECT_TRUE(k.jointAngles({k.maxLength(), 0.0, 0.0}, &q).ok());
  EXPECT_TRUE(k.jointAngles({k.minLength(), 0.0, 0.0}, &q).ok());
}

}  // namespace
}  // namespace llama_controller
