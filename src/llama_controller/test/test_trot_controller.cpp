// The trot controller: standing, leg phasing, command timing, continuity of the targets.
#include <gtest/gtest.h>

#include <Eigen/LU>
#include <algorithm>
#include <array>
#include <cmath>
#include <memory>
#include <stdexcept>
#include <vector>

#include "llama_controller/gait_analysis.h"
#include "llama_controller/trot_controller.h"
#include "test_util.h"

namespace llama_controller {
namespace {

using llama_description::jointIndex;
using llama_description::JointVector;
using llama_description::kAllLegs;
using llama_description::kNumLegs;
using llama_description::LegJoint;

constexpr double kDt = 0.0005;

class TrotControllerTest : public ::testing::Test {
 protected:
  void SetUp() override { description_ = loadDescription(); }

  RobotState standingState(const TrotController& c, double time) const {
    RobotState s;
    s.time = time;
    s.q = c.standingJointAngles();
    return s;
  }

  llama_description::RobotDescription description_;
};

TEST_F(TrotControllerTest, RejectsInvalidParamsNamingTheKey) {
  GaitParams p;
  p.k_r = 5.0;
  try {
    TrotController c(description_, p);
    FAIL() << "expected std::invalid_argument";
  } catch (const std::invalid_argument& e) {
    EXPECT_NE(std::string(e.what()).find("k_r"), std::string::npos) << e.what();
  }
}

TEST_F(TrotControllerTest, WorkspaceCheck) {
  const Status s = TrotController::checkWorkspace(description_, GaitParams());
  EXPECT_TRUE(s.ok()) << s.error;
  GaitParams high_apex;  // inside Table II, but the apex would be above the hip
  high_apex.nominal_leg_length = 0.25;
  high_apex.flight_offset = 0.3;
  const Status bad = TrotController::checkWorkspace(description_, high_apex);
  EXPECT_FALSE(bad.ok());
  EXPECT_NE(bad.error.find("leg fl"), std::string::npos) << bad.error;
}

TEST_F(TrotControllerTest, StandingPoseNeedsNoTorqueDuringStartup) {
  TrotController c(description_, GaitParams());
  // The stance of the start-up is the description's own standing pose at L_nom.
  EXPECT_LT((c.standingJointAngles() - llama_description::standingPose(description_, 0.40)).cwiseAbs().maxCoeff(),
            1e-12);
  for (double t : {0.0, 0.3, 0.9}) {
    const JointVector tau = c.update(standingState(c, t), kDt);
    EXPECT_TRUE(c.inStartup());
    EXPECT_LT(tau.cwiseAbs().maxCoeff(), 1e-9) << "t = " << t;
  }
}

TEST_F(TrotControllerTest, CompressedLegPushesBackWithTheRadialStiffness) {
  const GaitParams params;
  TrotController c(description_, params);
  RobotState s = standingState(c, 0.0);
  const LegKinematics& k = c.legKinematics(Leg::kRearLeft);
  LegJointVector q;
  ASSERT_TRUE(k.jointAngles({params.nominal_leg_length - 0.01, 0.0, 0.0}, &q).ok());
  const int first = jointIndex(Leg::kRearLeft, LegJoint::kHipAbad);
  s.q.segment<3>(first) = q;
  const JointVector tau = c.update(s, kDt);
  const LegStatus& status = c.legStatus(Leg::kRearLeft);
  EXPECT_NEAR(status.force(kVirtualR), params.k_r * 0.01, 1e-6);
  EXPECT_NEAR(status.force(kVirtualPhi), 0.0, 1e-9);
  EXPECT_LT((tau.segment<3>(first) - k.jointTorques(q, status.force)).norm(), 1e-12);
  EXPECT_GT(tau(jointIndex(Leg::kRearLeft, LegJoint::kKnee)), 0.0);  // straightens the knee
  // The other legs are where they should be.
  EXPECT_LT(tau.segment<3>(jointIndex(Leg::kFrontLeft, LegJoint::kHipAbad)).norm(), 1e-9);
}

TEST_F(TrotControllerTest, TrackingTheTargetExactlyNeedsNoTorque) {
  // A state on the desired trajectory with the desired rates: spring and damper both relax.
  TrotController c(description_, GaitParams());
  c.setCommand({3.5, 0.08});
  for (double t = 0.0; t < 3.0; t += 0.0371) {
    c.update(standingState(c, t), kDt);
    RobotState on_target = standingState(c, t);
    for (Leg leg : kAllLegs) {
      const LegStatus& status = c.legStatus(leg);
      ASSERT_FALSE(status.clamped);
      const LegKinematics& k = c.legKinematics(leg);
      LegJointVector q;
      ASSERT_TRUE(k.jointAngles(status.desired, &q).ok()) << t;
      const int first = jointIndex(leg, LegJoint::kHipAbad);
      on_target.q.segment<3>(first) = q;
      on_target.qd.segment<3>(first) = k.jacobian(q).inverse() * status.desired_rate;
    }
    const JointVector tau = c.update(on_target, kDt);  // same time: same targets
    EXPECT_LT(tau.cwiseAbs().maxCoeff(), 1e-6) << "t = " << t;
  }
}

/// Stride index and desired stance flags after one update.
struct StepRecord {
  double time;
  int stride;
  bool stance[kNumLegs];
};

TEST_F(TrotControllerTest, TrotsDiagonalPairsWithCommandsAtBoundariesAndContinuousTargets) {
  const GaitParams params;
  TrotController c(description_, params);
  struct Request {
    double time;
    GaitCommand command;
  };
  const std::vector<Request> requests = {
      {1.6, {3.0, 0.12}}, {2.3, {4.74, -0.12}}, {2.31, {2.5, -0.12}}, {3.1, {4.0, 0.0}}};
  size_t next_request = 0;
  GaitCommand requested = params.initialCommand();
  bool pending = false;

  std::vector<StepRecord> records;
  std::vector<Eigen::Vector3d> previous_target(kNumLegs), previous_velocity(kNumLegs);
  double expected_boundary = params.startup_duration;
  const int steps = static_cast<int>(std::lround(4.0 / kDt));
  for (int k = 0; k <= steps; ++k) {
    const double t = k * kDt;
    if (next_request < requests.size() && t >= requests[next_request].time) {
      c.setCommand(requests[next_request].command);
      EXPECT_TRUE(c.lastCommandWarning().empty());
      requested = requests[next_request++].command;
      pending = true;
    }
    const GaitCommand active_before = c.activeCommand();
    const int stride_before = c.strideIndex();
    c.update(standingState(c, t), kDt);

    // The stride index moves exactly at the boundary times 1 s + sum of 1/f_k.
    if (t >= expected_boundary - 1e-9) {
      ASSERT_EQ(c.strideIndex(), stride_before + 1) << "t = " << t;
      if (pending) {
        EXPECT_EQ(c.activeCommand().f, requested.f);
        EXPECT_EQ(c.activeCommand().dy, requested.dy);
        pending = false;
      }
      expected_boundary += 1.0 / c.activeCommand().f;
    } else {
      ASSERT_EQ(c.strideIndex(), stride_before) << "t = " << t;
      EXPECT_EQ(c.activeCommand().f, active_before.f) << "t = " << t;
      EXPECT_EQ(c.activeCommand().dy, active_before.dy) << "t = " << t;
    }
    EXPECT_EQ(c.inStartup(), t < params.startup_duration - 1e-9);

    StepRecord r{t, c.strideIndex(), {}};
    for (Leg leg : kAllLegs) {
      const int i = static_cast<int>(leg);
      const LegStatus& status = c.legStatus(leg);
      r.stance[i] = status.stance;
      EXPECT_FALSE(status.clamped);
      // Targets move continuously, also across start-up -> trot and f/DY changes:
      // no step moves a target farther than its speed allows.
      if (k > 0) {
        const double speed = std::max(previous_velocity[i].norm(), status.toe_target_velocity.norm());
        EXPECT_LE((status.toe_target - previous_target[i]).norm(), 1.05 * speed * kDt + 1e-6)
            << "leg " << i << " t = " << t;
      }
      previous_target[i] = status.toe_target;
      previous_velocity[i] = status.toe_target_velocity;
    }
    // Diagonal pairs in phase; the pairs never share stance while trotting (DC < 1/2).
    EXPECT_EQ(r.stance[0], r.stance[3]) << t;
    EXPECT_EQ(r.stance[1], r.stance[2]) << t;
    if (!c.inStartup()) {
      EXPECT_FALSE(r.stance[0] && r.stance[1]) << t;
    }
    records.push_back(r);
  }
  EXPECT_GE(c.strideIndex(), 10);

  // In every complete stride after the first, FL is in stance DC of the stride's steps.
  for (int stride = 2; stride < c.strideIndex(); ++stride) {
    int total = 0, stance = 0;
    for (const StepRecord& r : records) {
      if (r.stride != stride) continue;
      ++total;
      stance += r.stance[0];
    }
    EXPECT_NEAR(stance / double(total), params.duty_cycle, 1.5 / total) << "stride " << stride;
  }
}

TEST_F(TrotControllerTest, GaitSwitchesTakeEffectAtBoundariesAndMoveNoTarget) {
  const GaitParams params;
  TrotController c(description_, params);
  const std::vector<GaitCommand> sequence = {GaitCommand::turn(4.74, 0.3),      GaitCommand::sidestep(2.5, -0.08),
                                             GaitCommand::turn(3.0, -0.3),      GaitCommand::trot(4.74, 0.12),
                                             GaitCommand::sidestep(4.74, 0.08), GaitCommand::trot(2.5, -0.12),
                                             GaitCommand::turn(2.5, 0.0)};
  size_t next = 0;
  std::vector<Eigen::Vector3d> previous(kNumLegs);
  double largest_jump = 0.0;
  int last_stride = 0;
  std::vector<Gait> seen;
  for (int k = 0; k <= static_cast<int>(std::lround(6.0 / kDt)); ++k) {
    const double t = k * kDt;
    c.update(standingState(c, t), kDt);
    if (c.strideIndex() != last_stride) {
      last_stride = c.strideIndex();
      seen.push_back(c.activeCommand().gait);
      // One new command per stride, each taking effect at the next boundary.
      if (next < sequence.size()) c.setCommand(sequence[next++]);
      EXPECT_TRUE(c.lastCommandWarning().empty()) << c.lastCommandWarning();
    }
    for (Leg leg : kAllLegs) {
      const LegStatus& status = c.legStatus(leg);
      EXPECT_FALSE(status.clamped) << "t = " << t;
      if (k > 0) largest_jump = std::max(largest_jump, (status.toe_target - previous[static_cast<int>(leg)]).norm());
      previous[static_cast<int>(leg)] = status.toe_target;
    }
  }
  ASSERT_EQ(next, sequence.size());
  ASSERT_GE(seen.size(), sequence.size() + 1);
  for (size_t i = 0; i < sequence.size(); ++i) EXPECT_EQ(seen[i + 1], sequence[i].gait) << "stride " << i + 2;
  // At most the fastest target's travel in one step (a switch at touchdown instead of mid-stance jumps by cm).
  EXPECT_LT(largest_jump, 2.5e-3);
  EXPECT_EQ(c.driftCorrection(), 0.0);  // the standing state does not move
}

TEST_F(TrotControllerTest, TurnAndSidestepCorrectTheForeAftDriftAndTheTrotDoesNot) {
  const GaitParams params;
  for (const GaitCommand& command :
       {GaitCommand::turn(4.0, 0.2), GaitCommand::sidestep(4.0, 0.05), GaitCommand::trot(4.0, 0.1)}) {
    TrotController c(description_, params, command);
    double previous = 0.0;
    for (int k = 0; k <= static_cast<int>(std::lround(4.0 / kDt)); ++k) {
      RobotState state = standingState(c, k * kDt);
      state.base_linear_velocity = Eigen::Vector3d(-0.1, 0.0, 0.0);  // drifting backwards
      c.update(state, kDt);
      if (command.gait == Gait::kTrot) {
        ASSERT_EQ(c.driftCorrection(), 0.0);
        continue;
      }
      // The forward stroke grows stride by stride up to its limit, L_stroke / 4.
      EXPECT_GE(c.driftCorrection(), previous);
      EXPECT_LE(c.driftCorrection(), 0.25 * params.stroke_length + 1e-15);
      previous = c.driftCorrection();
    }
    if (command.gait != Gait::kTrot) EXPECT_DOUBLE_EQ(previous, 0.25 * params.stroke_length);
  }
}

TEST(TrunkFeedback, TheSidestepHoldsTheLateralSpeedItsStrokeCarriesInsteadOfBrakingIt) {
  EXPECT_EQ(lateralReference(GaitCommand::trot(4.0, 0.1)), 0.0);
  EXPECT_EQ(lateralReference(GaitCommand::turn(4.0, 0.2)), 0.0);
  EXPECT_DOUBLE_EQ(lateralReference(GaitCommand::sidestep(4.0, -0.05)), -0.4);
  const GaitParams params;
  TrunkMotion motion;
  motion.linear_velocity.y() = -0.4;
  EXPECT_EQ(trunkFeedbackOffset(params, Eigen::Vector3d(0.3, 0.1, 0.0), motion, -0.4).y(), 0.0);
  // Faster than the reference: the feet land further out in the direction of motion, which brakes it.
  EXPECT_DOUBLE_EQ(trunkFeedbackOffset(params, Eigen::Vector3d(0.3, 0.1, 0.0), motion, -0.2).y(),
                   params.lateral_velocity_gain * -0.2);
}

TEST_F(TrotControllerTest, OutOfDomainCommandIsClampedWithAWarning) {
  TrotController c(description_, GaitParams());
  c.update(standingState(c, 0.0), kDt);
  c.setCommand({7.0, -0.5});
  EXPECT_NE(c.lastCommandWarning().find("f 7"), std::string::npos) << c.lastCommandWarning();
  EXPECT_NE(c.lastCommandWarning().find("dy -0.5"), std::string::npos) << c.lastCommandWarning();
  c.update(standingState(c, 1.0), kDt);
  EXPECT_EQ(c.activeCommand().f, kControlDomain.frequency.max);
  EXPECT_EQ(c.activeCommand().dy, kControlDomain.dy.min);
  c.setCommand({3.0, 0.0});
  EXPECT_TRUE(c.lastCommandWarning().empty());
}

TEST_F(TrotControllerTest, InitialCommandMayLieOutsideTheControlDomain) {
  // The optimiser searches f over Table II's [1, 10] Hz; only commands are clamped.
  GaitParams p;
  p.frequency = 6.0;
  TrotController c(description_, p);
  c.update(standingState(c, 1.0), kDt);
  EXPECT_EQ(c.activeCommand().f, 6.0);
}

TEST_F(TrotControllerTest, ConformsToTheControllerInterface) {
  std::unique_ptr<Controller> c = std::make_unique<TrotController>(description_, GaitParams());
  EXPECT_EQ(c->name(), "trot");
  RobotState s;
  s.q = llama_description::standingPose(description_, 0.40);
  c->reset(s);
  EXPECT_TRUE(c->inStartup());
  EXPECT_EQ(c->strideIndex(), 0);
  s.time = 1.0;
  c->update(s, kDt);
  EXPECT_EQ(c->strideIndex(), 1);
  EXPECT_FALSE(c->inStartup());
}

TEST(TrunkFeedback, LengthensTheLegsUnderALowHipAndPlacesTheFeetAheadOfTheSidewaysMotion) {
  GaitParams gains;  // only the three feedback gains matter here
  gains.lateral_velocity_gain = 0.2;
  gains.attitude_gain = 0.3;
  gains.attitude_damping = 0.02;
  const Eigen::Vector3d front_left(0.3, 0.1, 0.0), front_right(0.3, -0.1, 0.0), rear_left(-0.3, 0.1, 0.0);
  TrunkMotion m;
  m.roll = 0.1;  // left side up: left toes rise (shorter legs), right toes go down (longer)
  EXPECT_NEAR(trunkFeedbackOffset(gains, front_left, m).z(), 0.3 * 0.1 * 0.1, 1e-12);
  EXPECT_NEAR(trunkFeedbackOffset(gains, front_right, m).z(), -0.3 * 0.1 * 0.1, 1e-12);
  m = TrunkMotion();
  m.pitch = 0.05;  // nose down: front legs lengthen, rear legs shorten
  EXPECT_NEAR(trunkFeedbackOffset(gains, front_left, m).z(), -0.3 * 0.3 * 0.05, 1e-12);
  EXPECT_NEAR(trunkFeedbackOffset(gains, rear_left, m).z(), 0.3 * 0.3 * 0.05, 1e-12);
  m = TrunkMotion();
  m.angular_velocity = Eigen::Vector3d(1.0, 0.0, 0.0);  // rolling left side up
  EXPECT_NEAR(trunkFeedbackOffset(gains, front_left, m).z(), 0.02 * 0.1, 1e-12);
  m = TrunkMotion();
  m.linear_velocity = Eigen::Vector3d(1.5, -0.1, 0.0);  // drifting right: every toe steps right
  for (const Eigen::Vector3d& hip : {front_left, front_right, rear_left}) {
    const Eigen::Vector3d o = trunkFeedbackOffset(gains, hip, m);
    EXPECT_NEAR(o.y(), -0.02, 1e-12);
    EXPECT_EQ(o.x(), 0.0);
    EXPECT_EQ(o.z(), 0.0);
  }
  m.roll = 0.2;
  m.pitch = -0.1;
  GaitParams open_loop;
  open_loop.lateral_velocity_gain = open_loop.attitude_gain = open_loop.attitude_damping = 0.0;
  EXPECT_EQ(trunkFeedbackOffset(open_loop, front_left, m), Eigen::Vector3d::Zero());  // the paper's trot
}

TEST(TrunkFeedback, TrunkMotionIsInTheTrunksFrame) {
  RobotState s;
  const double yaw = 1.2, pitch = -0.07, roll = 0.11;
  s.base_orientation = Eigen::AngleAxisd(yaw, Eigen::Vector3d::UnitZ()) *
                       Eigen::AngleAxisd(pitch, Eigen::Vector3d::UnitY()) *
                       Eigen::AngleAxisd(roll, Eigen::Vector3d::UnitX());
  s.base_linear_velocity = s.base_orientation * Eigen::Vector3d(1.0, 0.25, -0.1);
  s.base_angular_velocity = s.base_orientation * Eigen::Vector3d(0.3, -0.2, 0.5);
  const TrunkMotion m = trunkMotion(s);
  EXPECT_NEAR(m.roll, roll, 1e-12);
  EXPECT_NEAR(m.pitch, pitch, 1e-12);
  EXPECT_LT((m.linear_velocity - Eigen::Vector3d(1.0, 0.25, -0.1)).norm(), 1e-12);
  EXPECT_LT((m.angular_velocity - Eigen::Vector3d(0.3, -0.2, 0.5)).norm(), 1e-12);
}

TEST_F(TrotControllerTest, TrunkFeedbackMovesTheToeTargetsAfterTheStartupOnly) {
  GaitParams open_loop;
  open_loop.lateral_velocity_gain = open_loop.attitude_gain = open_loop.attitude_damping = 0.0;
  const GaitParams closed;  // the shipped gains
  ASSERT_GT(closed.lateral_velocity_gain, 0.0);
  TrotController a(description_, open_loop), b(description_, closed);
  a.update(standingState(a, 0.0), kDt);  // the start-up begins at the first update
  b.update(standingState(b, 0.0), kDt);
  for (double t : {0.5, 1.3, 1.71, 2.2}) {  // start-up until 1 s
    RobotState s = standingState(a, t);
    s.base_orientation = Eigen::AngleAxisd(0.08, Eigen::Vector3d::UnitX());
    s.base_linear_velocity = Eigen::Vector3d(1.2, 0.1, 0.0);
    a.update(s, kDt);
    b.update(s, kDt);
    for (Leg leg : kAllLegs) {
      const Eigen::Vector3d expected =
          t < closed.startup_duration
              ? Eigen::Vector3d::Zero()
              : trunkFeedbackOffset(closed, b.legKinematics(leg).geometry().abad_origin, trunkMotion(s));
      EXPECT_LT((b.legStatus(leg).toe_target - a.legStatus(leg).toe_target - expected).norm(), 1e-12) << "t = " << t;
    }
  }
}

// Runs @p c from the start-up to @p until with the trunk yawing at @p yaw_rate (everything else standing);
// returns, per leg, the fore-aft extent (max - min x) of the toe target over the last stride before @p until.
std::array<double, kNumLegs> runYawing(TrotController* c, const RobotState& standing, double yaw_rate, double until) {
  std::array<double, kNumLegs> lo, hi;
  lo.fill(1e9);
  hi.fill(-1e9);
  const double stride = 1.0 / c->params().frequency;
  for (double t = 0.0; t < until; t += kDt) {
    RobotState s = standing;
    s.time = t;
    s.base_angular_velocity = Eigen::Vector3d(0.0, 0.0, yaw_rate);
    c->update(s, kDt);
    if (t < until - stride) continue;
    for (Leg leg : kAllLegs) {
      const int i = static_cast<int>(leg);
      lo[i] = std::min(lo[i], c->legStatus(leg).toe_target.x());
      hi[i] = std::max(hi[i], c->legStatus(leg).toe_target.x());
    }
  }
  std::array<double, kNumLegs> extent;
  for (int i = 0; i < kNumLegs; ++i) extent[i] = hi[i] - lo[i];
  return extent;
}

TEST_F(TrotControllerTest, InnerLegsStrokeShorterInATurnAndNothingChangesStraight) {
  GaitParams paper;  // every toe's stroke L_stroke
  paper.inner_stroke_gain = 0.0;
  GaitParams ours;
  ASSERT_EQ(ours.inner_stroke_gain, 1.0);
  ours.lateral_velocity_gain = paper.lateral_velocity_gain = 0.0;  // a yaw rate alone moves nothing else
  const double until = 2.0;                                        // start-up 1 s, then 9 strides
  for (double yaw : {0.0, 0.4, -0.4}) {                            // DY = 0: the stroke never depends on the yaw
    TrotController a(description_, paper), b(description_, ours);
    const RobotState standing = standingState(a, 0.0);
    const auto ea = runYawing(&a, standing, yaw, until), eb = runYawing(&b, standing, yaw, until);
    EXPECT_EQ(ea, eb) << "yaw " << yaw;
    EXPECT_EQ(a.legStatus(Leg::kFrontLeft).toe_target, b.legStatus(Leg::kFrontLeft).toe_target);
  }
  // A left turn (DY > 0) with the trunk yawing left: the left legs' stroke shrinks by 2 omega |y| DC / f.
  paper.dy = ours.dy = 0.12;
  const double yaw = 0.4;
  TrotController a(description_, paper), b(description_, ours);
  const RobotState standing = standingState(a, 0.0);
  const auto ea = runYawing(&a, standing, yaw, until), eb = runYawing(&b, standing, yaw, until);
  EXPECT_NEAR(b.strideYawRate(), yaw, 1e-9);
  for (Leg leg : kAllLegs) {
    const int i = static_cast<int>(leg);
    const auto& g = b.legKinematics(leg).geometry();
    const double toe_y = g.abad_origin.y() + g.abad_offset;
    if (toe_y > 0) {  // inner
      const double expected = 2 * yaw * toe_y * ours.duty_cycle / ours.frequency;
      EXPECT_NEAR(ea[i] - eb[i], expected * ea[i] / ours.stroke_length, 1e-6) << "leg " << i;
      EXPECT_LT(eb[i], ea[i] - 0.01);
    } else {  // outer: as the paper's
      EXPECT_NEAR(eb[i], ea[i], 1e-12) << "leg " << i;
    }
  }
  // Yawing the wrong way: no shortening.
  TrotController c(description_, ours), d(description_, paper);
  EXPECT_EQ(runYawing(&c, standing, -yaw, until), runYawing(&d, standing, -yaw, until));
}

TEST_F(TrotControllerTest, WorkspaceCheckCoversTheShortestInnerStroke) {
  GaitParams p;
  EXPECT_TRUE(TrotController::checkWorkspace(description_, p).ok());
  p.inner_stroke_gain = 0.0;
  EXPECT_TRUE(TrotController::checkWorkspace(description_, p).ok());
}

TEST_F(TrotControllerTest, GaitAnalysisOfTableII) {
  const GaitParams p;
  const GaitAnalysis a = analyseGait(description_, p, {4.74, 0.0});
  EXPECT_TRUE(a.workspace.ok()) << a.workspace.error;
  // Shortest at the apex, longest near the ends of the stroke.
  EXPECT_NEAR(a.min_leg_length, p.nominal_leg_length - p.flight_offset, 1e-9);
  EXPECT_GE(a.max_leg_length, std::hypot(p.nominal_leg_length, p.stroke_length / 2) - 1e-9);
  EXPECT_LT(a.min_u, -0.5);  // the swing keeps moving back a little after lift-off
  EXPECT_GT(a.max_u, 0.5);
  EXPECT_NEAR(a.stance_toe_speed, p.stroke_length * 4.74 / p.duty_cycle, 1e-12);
  EXPECT_EQ(a.joint_velocity_limit, description_.joint_velocity_limit);
  // Joint speeds scale with the stride frequency.
  const GaitAnalysis slow = analyseGait(description_, p, {2.5, 0.0});
  const GaitAnalysis fast = analyseGait(description_, p, {5.0, 0.0});
  EXPECT_LT((fast.peak_joint_speed - 2.0 * slow.peak_joint_speed).norm(), 1e-9);
  EXPECT_LT(slow.peak_joint_speed(0), 1e-12);  // no ab/ad motion without DY
  EXPECT_GT(analyseGait(description_, p, {2.5, 0.12}).peak_joint_speed(0), 0.0);
}

}  // namespace
}  // namespace llama_controller
