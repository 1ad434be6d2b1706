// 3-point toe trajectory: the points, continuity, stance timing, DY rule, leg phasing.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>

#include "llama_controller/gait_params.h"
#include "llama_controller/toe_trajectory.h"

namespace llama_controller {
namespace {

using llama_description::kAllLegs;

constexpr double kOffset = 0.08;  // a left leg's lateral offset [m]
constexpr double kDy = 0.1;
constexpr double kF = 4.74;

TrajectoryShape tableII() { return GaitParams().shape(); }

Eigen::Vector3d positionAt(const ToeTrajectory& t, double phase, double dy_sign = 1.0) {
  return t.target(phase, kF, kDy, dy_sign, kOffset).position;
}

TEST(ToeTrajectoryTest, PassesThroughTheThreePoints) {
  const ToeTrajectory t(tableII());
  const TrajectoryShape& s = t.shape();
  // DY is the lateral displacement per unit of stroke: +-DY L_stroke / 2 at the stance ends.
  const double lateral = kDy * s.stroke_length / 2;
  const Eigen::Vector3d touchdown(s.stroke_length / 2, kOffset + lateral, -s.nominal_leg_length);
  const Eigen::Vector3d liftoff(-s.stroke_length / 2, kOffset - lateral, -s.nominal_leg_length);
  const Eigen::Vector3d apex(0.0, kOffset, -s.nominal_leg_length + s.flight_offset);
  EXPECT_LT((positionAt(t, t.touchdownPhase()) - touchdown).norm(), 1e-12);
  EXPECT_LT((positionAt(t, t.liftoffPhase()) - liftoff).norm(), 1e-12);
  EXPECT_LT((positionAt(t, t.apexPhase()) - apex).norm(), 1e-12);
  EXPECT_LT((positionAt(t, 1.0) - touchdown).norm(), 1e-12);  // wraps
  EXPECT_NEAR(t.apexPhase(), 0.5 * (1.0 + s.duty_cycle), 1e-15);
}

TEST(ToeTrajectoryTest, PositionAndVelocityContinuousThroughThePointsAndTheWrap) {
  for (double dc : {0.30, 0.40, 0.55, 0.70}) {
    TrajectoryShape shape = tableII();
    shape.duty_cycle = dc;
    const ToeTrajectory t(shape);
    for (double phase : {t.touchdownPhase(), t.liftoffPhase(), t.apexPhase(), 1.0}) {
      const double e = 1e-9;
      const ToeTarget before = t.target(phase - e, kF, kDy, 1.0, kOffset);
      const ToeTarget after = t.target(phase + e, kF, kDy, 1.0, kOffset);
      EXPECT_LT((before.position - after.position).norm(), 1e-7) << "dc " << dc << " at " << phase;
      EXPECT_LT((before.velocity - after.velocity).norm(), 1e-5) << "dc " << dc << " at " << phase;
    }
    // Everywhere: consecutive fine samples differ by no more than speed * step.
    const int n = 20000;
    double max_speed = 0.0;
    for (int i = 0; i < n; ++i) {
      max_speed = std::max(max_speed, t.target(i / double(n), kF, kDy, 1.0, kOffset).velocity.norm());
    }
    for (int i = 0; i < n; ++i) {
      const Eigen::Vector3d a = positionAt(t, i / double(n)), b = positionAt(t, (i + 1) / double(n));
      EXPECT_LE((b - a).norm(), 1.01 * max_speed / (kF * n)) << "dc " << dc << " at " << i;
    }
  }
}

TEST(ToeTrajectoryTest, VelocityIsTheTimeDerivativeOfPosition) {
  const ToeTrajectory t(tableII());
  const double h = 1e-7;  // in phase
  for (int i = 1; i < 1000; ++i) {
    const double phase = i / 1000.0;
    const Eigen::Vector3d numeric = (positionAt(t, phase + h) - positionAt(t, phase - h)) / (2 * h) * kF;
    EXPECT_LT((t.target(phase, kF, kDy, 1.0, kOffset).velocity - numeric).norm(), 1e-5) << phase;
  }
}

TEST(ToeTrajectoryTest, StanceLastsTheDutyCycleOnTheGroundLine) {
  for (double dc : {0.30, 0.40, 0.55, 0.70}) {
    TrajectoryShape shape = tableII();
    shape.duty_cycle = dc;
    const ToeTrajectory t(shape);
    const int n = 10000;
    int stance = 0, switches = 0;
    bool previous = t.sample((n - 0.5) / n).stance;  // counts the switch at the wrap
    for (int i = 0; i < n; ++i) {
      const double phase = (i + 0.5) / n;
      const ToeTarget target = t.target(phase, kF, kDy, 1.0, kOffset);
      if (target.stance) {
        ++stance;
        // Ground line at L_nom, toe moving backwards at the constant stroke speed.
        EXPECT_NEAR(target.position.z(), -shape.nominal_leg_length, 1e-12);
        EXPECT_NEAR(target.velocity.x(), -shape.stroke_length * kF / dc, 1e-9);
        EXPECT_NEAR(target.velocity.z(), 0.0, 1e-12);
      } else {
        EXPECT_GE(target.position.z(), -shape.nominal_leg_length - 1e-12);  // never below ground
      }
      switches += target.stance != previous;
      previous = target.stance;
    }
    EXPECT_NEAR(stance / double(n), dc, 1.0 / n) << "dc " << dc;
    EXPECT_EQ(switches, 2) << "one stance interval per cycle, dc " << dc;
  }
}

TEST(ToeTrajectoryTest, PositiveDyYawsTheBodyLeft) {
  // A planted toe at body position r moving at v relative to the body means the
  // body yaws at omega = -v_y / r_x (front: r_x > 0, rear: r_x < 0).
  const ToeTrajectory t(tableII());
  const double hip_x[2] = {0.25, -0.25};
  for (double dy : {0.12, 0.05, -0.05, -0.12}) {
    for (Leg leg : kAllLegs) {
      const bool front = dySign(leg) > 0;
      const ToeTarget stance = t.target(0.1, kF, dy, dySign(leg), kOffset);
      ASSERT_TRUE(stance.stance);
      const double omega = -stance.velocity.y() / hip_x[front ? 0 : 1];
      EXPECT_GT(omega * dy, 0.0) << "dy " << dy << " leg " << static_cast<int>(leg);
    }
  }
  EXPECT_EQ(dySign(Leg::kFrontLeft), 1.0);
  EXPECT_EQ(dySign(Leg::kFrontRight), 1.0);
  EXPECT_EQ(dySign(Leg::kRearLeft), -1.0);
  EXPECT_EQ(dySign(Leg::kRearRight), -1.0);
}

TEST(ToeTrajectoryTest, TheTrotsStrokeVectorGivesBitForBitTheTrotsTarget) {
  const ToeTrajectory t(tableII());
  const Eigen::Vector2d toe(0.3, 0.18);
  for (double phase : {0.0, 0.13, 0.4, 0.77}) {
    for (double k : {1.0, 0.8}) {
      const ToeTarget trot = t.target(phase, kF, kDy, -1.0, kOffset, k);
      const ToeTarget general = t.target(phase, kF, trotStroke(tableII(), kDy, -1.0, k), kOffset);
      EXPECT_EQ(trot.position, general.position);
      EXPECT_EQ(trot.velocity, general.velocity);
      EXPECT_EQ(legStroke(tableII(), GaitCommand::trot(kF, kDy), Leg::kRearLeft, toe, k),
                trotStroke(tableII(), kDy, -1.0, k));
    }
  }
}

TEST(ToeTrajectoryTest, TurnStrokesRotateEveryPlantedToeAboutTheTrunkCentre) {
  // In stance a toe moves by -stroke relative to the trunk: a rotation by +yaw of the trunk about its centre.
  const ToeTrajectory t(tableII());
  for (double yaw : {0.3, 0.1, -0.2}) {
    for (Leg leg : kAllLegs) {
      const bool front = dySign(leg) > 0, left = leg == Leg::kFrontLeft || leg == Leg::kRearLeft;
      const Eigen::Vector2d toe(front ? 0.3 : -0.3, left ? 0.18 : -0.18);
      const Eigen::Vector2d stroke = legStroke(tableII(), GaitCommand::turn(kF, yaw), leg, toe);
      EXPECT_NEAR(stroke.dot(toe), 0.0, 1e-15);  // tangential
      EXPECT_NEAR(stroke.norm(), std::abs(yaw) * toe.norm(), 1e-15);
      const double rotation = toe.x() * stroke.y() - toe.y() * stroke.x();  // trunk point's motion about the centre
      EXPECT_GT(rotation * yaw, 0.0) << "yaw " << yaw << " leg " << static_cast<int>(leg);
      // The toe sweeps from +stroke/2 at touchdown to -stroke/2 at lift-off, on the ground line.
      const Eigen::Vector3d td = t.target(t.touchdownPhase(), kF, stroke, kOffset).position;
      const Eigen::Vector3d lo = t.target(t.liftoffPhase() - 1e-12, kF, stroke, kOffset).position;
      EXPECT_NEAR((td - lo).head<2>().x(), stroke.x(), 1e-9);
      EXPECT_NEAR((td - lo).head<2>().y(), stroke.y(), 1e-9);
      EXPECT_NEAR(td.z(), lo.z(), 1e-12);
    }
  }
}

TEST(ToeTrajectoryTest, SidestepStrokeIsTheSameLateralLineForEveryLeg) {
  for (Leg leg : kAllLegs) {
    const Eigen::Vector2d stroke =
        legStroke(tableII(), GaitCommand::sidestep(kF, -0.06), leg, Eigen::Vector2d(0.3, 0.18), 0.5);
    EXPECT_EQ(stroke, Eigen::Vector2d(0.0, -0.06));  // no stroke scale: that is the trot's inner stroke
  }
}

TEST(ToeTrajectoryTest, TurnGainIsLateralDisplacementPerUnitOfStroke) {
  // DY is dimensionless: over the stance every toe moves DY metres sideways per
  // metre of fore-aft travel, front legs to the right and rear legs to the left for DY > 0.
  const ToeTrajectory t(tableII());
  for (double dy : {0.12, 0.03, -0.07}) {
    for (Leg leg : kAllLegs) {
      const Eigen::Vector3d td = t.target(t.touchdownPhase(), kF, dy, dySign(leg), kOffset).position;
      const Eigen::Vector3d lo = t.target(t.liftoffPhase() - 1e-12, kF, dy, dySign(leg), kOffset).position;
      const Eigen::Vector3d d = lo - td;
      EXPECT_NEAR(d.x(), -tableII().stroke_length, 1e-9);
      EXPECT_NEAR(d.y(), dySign(leg) * dy * d.x(), 1e-9) << "dy " << dy;
      // The path is the straight stance turned by atan(DY) about the vertical.
      EXPECT_NEAR(std::atan2(std::abs(d.y()), std::abs(d.x())), std::atan(std::abs(dy)), 1e-9);
    }
  }
}

TEST(ToeTrajectoryTest, StrokeScaleOneIsTheTrajectoryAndAScaleShortensTheForeAftExcursionOnly) {
  const ToeTrajectory t(tableII());
  for (int i = 0; i < 200; ++i) {
    const double phase = i / 200.0;
    const ToeTarget plain = t.target(phase, kF, kDy, -1.0, kOffset);
    const ToeTarget one = t.target(phase, kF, kDy, -1.0, kOffset, 1.0);
    EXPECT_EQ(plain.position, one.position);  // bit for bit
    EXPECT_EQ(plain.velocity, one.velocity);
    const ToeTarget shorter = t.target(phase, kF, kDy, -1.0, kOffset, 0.8);
    EXPECT_NEAR(shorter.position.x(), 0.8 * plain.position.x(), 1e-15);
    EXPECT_NEAR(shorter.velocity.x(), 0.8 * plain.velocity.x(), 1e-12);
    EXPECT_EQ(shorter.position.y(), plain.position.y());
    EXPECT_EQ(shorter.position.z(), plain.position.z());
    EXPECT_EQ(shorter.velocity.tail<2>(), plain.velocity.tail<2>());
  }
}

TEST(ToeTrajectoryTest, InnerStrokeIsShorterSoThatTheDiagonalPairDoesNotScrub) {
  const TrajectoryShape s = tableII();
  const double toe_y = 0.18, hip_x = 0.30;  // the LLAMA model's left toes and front hips
  const double omega_dy = 0.12 * s.stroke_length * kF / (s.duty_cycle * hip_x);  // yaw of DY's sweep
  // Nothing changes straight, on the outer side, or with the gain 0 (the paper's trajectory).
  for (double yaw : {-1.0, 0.0, 0.3, 1.0}) {
    EXPECT_EQ(innerStrokeScale(s, kF, 0.0, yaw, 1.0, toe_y, hip_x), 1.0);
    EXPECT_EQ(innerStrokeScale(s, kF, 0.0, yaw, 1.0, -toe_y, -hip_x), 1.0);
    EXPECT_EQ(innerStrokeScale(s, kF, -0.12, yaw, 1.0, toe_y, hip_x), 1.0);  // right turn: left is outer
    EXPECT_EQ(innerStrokeScale(s, kF, 0.12, yaw, 1.0, -toe_y, hip_x), 1.0);
    EXPECT_EQ(innerStrokeScale(s, kF, 0.12, yaw, 0.0, toe_y, hip_x), 1.0);
  }
  // A yaw away from the turn is no reason to shorten; beyond DY's own yaw rate it is capped.
  EXPECT_EQ(innerStrokeScale(s, kF, 0.12, -0.3, 1.0, toe_y, hip_x), 1.0);
  EXPECT_DOUBLE_EQ(innerStrokeScale(s, kF, 0.12, 10.0, 1.0, toe_y, hip_x),
                   innerStrokeScale(s, kF, 0.12, omega_dy, 1.0, toe_y, hip_x));
  EXPECT_NEAR(innerStrokeScale(s, kF, 0.12, 10.0, 1.0, toe_y, hip_x), 1.0 - 2 * 0.12 * toe_y / hip_x, 1e-12);
  // Rigid-body consistency: a planted toe at y moves back at v - omega y in the body frame, so the
  // inner (left, DY > 0) stance toe is slower than the outer one by 2 omega |y|.
  const ToeTrajectory t(s);
  for (double dy : {0.12, 0.05, -0.07}) {
    for (double omega : {0.1, 0.4}) {
      const double yaw = dy > 0 ? omega : -omega;  // towards the turn
      const double inner_y = dy > 0 ? toe_y : -toe_y;
      const double k_inner = innerStrokeScale(s, kF, dy, yaw, 1.0, inner_y, hip_x);
      const double k_outer = innerStrokeScale(s, kF, dy, yaw, 1.0, -inner_y, -hip_x);
      EXPECT_LT(k_inner, 1.0);
      EXPECT_EQ(k_outer, 1.0);
      const ToeTarget inner = t.target(0.1, kF, dy, 1.0, kOffset, k_inner);
      const ToeTarget outer = t.target(0.1, kF, dy, 1.0, -kOffset, k_outer);
      ASSERT_TRUE(inner.stance && outer.stance);
      EXPECT_NEAR(outer.velocity.x(), -s.stroke_length * kF / s.duty_cycle, 1e-12);  // the outer keeps L_stroke
      EXPECT_NEAR(inner.velocity.x() - outer.velocity.x(),
                  2 * std::min(omega, std::abs(dy) * s.stroke_length * kF / (s.duty_cycle * hip_x)) * toe_y, 1e-12)
          << "dy " << dy << " omega " << omega;
      // The lateral sweep, i.e. DY's reading, is the same for both.
      EXPECT_EQ(inner.velocity.y(), outer.velocity.y());
    }
  }
}

TEST(ToeTrajectoryTest, DiagonalLegsInPhasePairsHalfACycleApart) {
  const double dc = 0.4;
  for (int i = 0; i < 1000; ++i) {
    const double stride = i / 1000.0;
    const double fl = legPhase(Leg::kFrontLeft, stride, dc), rr = legPhase(Leg::kRearRight, stride, dc);
    const double fr = legPhase(Leg::kFrontRight, stride, dc), rl = legPhase(Leg::kRearLeft, stride, dc);
    EXPECT_EQ(fl, rr);
    EXPECT_EQ(fr, rl);
    EXPECT_NEAR(std::abs(std::remainder(fr - fl, 1.0)), 0.5, 1e-12) << stride;  // half a cycle
    EXPECT_GE(fl, 0.0);
    EXPECT_LT(fl, 1.0);
  }
  // At a stride boundary pair A is at mid-stance and pair B at its apex: u = 0 for all.
  const ToeTrajectory t(tableII());
  for (Leg leg : kAllLegs) EXPECT_NEAR(t.sample(legPhase(leg, 0.0, dc)).u, 0.0, 1e-12);
  EXPECT_TRUE(t.sample(legPhase(Leg::kFrontLeft, 0.0, dc)).stance);
  EXPECT_NEAR(t.sample(legPhase(Leg::kFrontRight, 0.0, dc)).h, 1.0, 1e-12);
}

}  // namespace
}  // namespace llama_controller
