// Twist → gait command: the gait chosen, REP 103 signs, clamping, the dead band, the teleop file,
// and when the twist_to_gait node sends.
#include <gtest/gtest.h>

#include <cmath>
#include <fstream>
#include <random>
#include <stdexcept>
#include <string>

#include "llama_controller/teleop_schedule.h"
#include "llama_controller/twist_gait.h"

namespace llama_controller {
namespace {

using llama_world::Gait;
using llama_world::kStandCommand;

// Fixed coefficients, so that the expectations do not move with a re-measured config/teleop.yaml.
TwistGaitParams testParams() {
  TwistGaitParams p;
  p.trot_speed_per_hz = 0.34;
  p.trot_yaw_per_dy = 0.93;
  p.turn_yaw_rate_gain = 2.17;
  p.sidestep_speed_gain = 2.2;
  p.dead_band_speed = 0.02;
  p.dead_band_yaw_rate = 0.05;
  p.yaw_rate_weight = 1.0;
  return p;
}

bool mentions(const std::string& text, const std::string& word) { return text.find(word) != std::string::npos; }

class TwistGaitTest : public ::testing::Test {
 protected:
  GaitCommand map(double vx, double vy, double wz) { return mapping_.command({vx, vy, wz}, &clamped_); }

  TwistGait mapping_{testParams()};
  std::string clamped_;
};

TEST_F(TwistGaitTest, ForwardTwistTrotsStraightAtTheFrequencyOfItsSpeed) {
  const GaitCommand c = map(1.0, 0.0, 0.0);
  EXPECT_EQ(c.gait, Gait::kTrot);
  EXPECT_NEAR(c.f, 1.0 / 0.34, 1e-12);
  EXPECT_EQ(c.dy, 0.0);
  EXPECT_EQ(clamped_, "");
  EXPECT_NEAR(mapping_.expectedTwist(c).vx, 1.0, 1e-12);
}

TEST_F(TwistGaitTest, ForwardTwistWithAYawRateTrotsWithTheSignOfTheYawRate) {
  GaitCommand c = map(1.2, 0.0, 0.2);  // + wz is counter-clockwise: + DY turns left
  EXPECT_EQ(c.gait, Gait::kTrot);
  EXPECT_GT(c.dy, 0.0);
  EXPECT_NEAR(mapping_.expectedTwist(c).wz, 0.2, 1e-12);
  EXPECT_EQ(clamped_, "");
  c = map(1.2, 0.0, -0.2);
  EXPECT_LT(c.dy, 0.0);
}

TEST_F(TwistGaitTest, SidewaysTwistSidestepsLeftForPositiveVy) {
  GaitCommand c = map(0.0, 0.3, 0.0);
  EXPECT_EQ(c.gait, Gait::kSidestep);
  EXPECT_EQ(c.f, kControlDomain.frequency.min);  // the slowest f that reaches 0.3 m/s
  EXPECT_GT(c.lateral, 0.0);
  EXPECT_NEAR(mapping_.expectedTwist(c).vy, 0.3, 1e-12);
  EXPECT_EQ(clamped_, "");
  c = map(0.0, 0.5, 0.0);  // beyond 2.5 Hz's reach: faster strides, the largest sweep
  EXPECT_NEAR(c.f, 0.5 / (2.2 * 0.08), 1e-12);
  EXPECT_NEAR(c.lateral, 0.08, 1e-12);
  c = map(0.0, -0.3, 0.0);
  EXPECT_EQ(c.gait, Gait::kSidestep);
  EXPECT_LT(c.lateral, 0.0);
}

TEST_F(TwistGaitTest, RotationWithoutTranslationTurnsInPlaceCounterClockwiseForPositiveWz) {
  GaitCommand c = map(0.0, 0.0, 1.0);
  EXPECT_EQ(c.gait, Gait::kTurn);
  EXPECT_EQ(c.f, kControlDomain.frequency.min);
  EXPECT_GT(c.yaw, 0.0);
  EXPECT_NEAR(mapping_.expectedTwist(c).wz, 1.0, 1e-12);
  EXPECT_EQ(clamped_, "");
  c = map(0.0, 0.0, -1.0);
  EXPECT_EQ(c.gait, Gait::kTurn);
  EXPECT_LT(c.yaw, 0.0);
}

TEST_F(TwistGaitTest, ATwistInsideTheDeadBandStandsSilently) {
  EXPECT_EQ(map(0.0, 0.0, 0.0), kStandCommand);
  EXPECT_EQ(clamped_, "");
  EXPECT_EQ(map(0.019, -0.019, 0.049), kStandCommand);
  EXPECT_EQ(clamped_, "");
  // Just outside it, each component moves the robot.
  EXPECT_EQ(map(0.021, 0.0, 0.0).gait, Gait::kTrot);
  EXPECT_EQ(map(0.0, 0.021, 0.0).gait, Gait::kSidestep);
  EXPECT_EQ(map(0.0, 0.0, 0.051).gait, Gait::kTurn);
}

TEST_F(TwistGaitTest, BackwardSpeedIsTakenAsZeroAndSaidSo) {
  EXPECT_EQ(map(-0.5, 0.0, 0.0), kStandCommand);
  EXPECT_TRUE(mentions(clamped_, "vx -0.50 m/s: no backward gait, taken as 0")) << clamped_;
  const GaitCommand c = map(-0.5, 0.0, 1.0);
  EXPECT_EQ(c.gait, Gait::kTurn);
  EXPECT_TRUE(mentions(clamped_, "no backward gait")) << clamped_;
}

TEST_F(TwistGaitTest, OutOfDomainTwistsAreClampedAndTheTextSaysWhat) {
  GaitCommand c = map(3.0, 0.0, 0.0);
  EXPECT_EQ(c, GaitCommand::trot(4.74, 0.0));
  EXPECT_EQ(clamped_, "vx 3.00 m/s above the fastest trot (1.61 m/s at 4.74 Hz)");
  c = map(0.3, 0.0, 0.0);
  EXPECT_EQ(c, GaitCommand::trot(2.5, 0.0));
  EXPECT_EQ(clamped_, "vx 0.30 m/s below the slowest trot (0.85 m/s at 2.50 Hz)");
  c = map(0.0, 0.0, -10.0);
  EXPECT_EQ(c, GaitCommand::turn(4.74, -0.3));
  EXPECT_EQ(clamped_, "wz -10.00 rad/s beyond the turn's +-3.09 rad/s");
  c = map(0.0, 2.0, 0.0);
  EXPECT_EQ(c, GaitCommand::sidestep(4.74, 0.08));
  EXPECT_EQ(clamped_, "vy 2.00 m/s beyond the sidestep's +-0.83 m/s");
  c = map(1.2, 0.0, 1.5);  // the trot is nearer than the turn, at its largest DY
  EXPECT_EQ(c.gait, Gait::kTrot);
  EXPECT_EQ(c.dy, kControlDomain.dy.max);
  EXPECT_TRUE(mentions(clamped_, "wz 1.50 rad/s beyond the trot's +-0.39 rad/s at 3.53 Hz")) << clamped_;
}

TEST_F(TwistGaitTest, AMixedTwistGoesToTheNearestGaitAndNamesWhatItDrops) {
  // A slow arc: a turn in place gives its yaw rate, the slowest trot neither component.
  GaitCommand c = map(0.5, 0.0, 1.0);
  EXPECT_EQ(c.gait, Gait::kTurn);
  EXPECT_EQ(clamped_, "vx 0.50 m/s dropped (turn)");
  c = map(1.5, 0.1, 0.0);
  EXPECT_EQ(c.gait, Gait::kTrot);
  EXPECT_EQ(clamped_, "vy 0.10 m/s dropped (trot)");
  c = map(0.2, 0.6, 0.3);
  EXPECT_EQ(c.gait, Gait::kSidestep);
  EXPECT_EQ(clamped_, "vx 0.20 m/s, wz 0.30 rad/s dropped (sidestep)");
}

TEST_F(TwistGaitTest, ANonFiniteTwistStands) {
  EXPECT_EQ(map(NAN, 0.0, 0.0), kStandCommand);
  EXPECT_TRUE(mentions(clamped_, "not finite")) << clamped_;
  EXPECT_EQ(map(1.0, 0.0, INFINITY), kStandCommand);
}

TEST_F(TwistGaitTest, EveryCommandIsInsideTheDomainAndFollowsTheSignsOfTheTwist) {
  std::mt19937 rng(20250125);
  std::uniform_real_distribution<double> speed(-2.0, 2.0), rate(-5.0, 5.0);
  for (int i = 0; i < 2000; ++i) {
    const Twist2D t{speed(rng), speed(rng), rate(rng)};
    const GaitCommand c = mapping_.command(t, nullptr);
    if (c.f == 0.0) continue;
    const Status s = checkInDomain(c);
    ASSERT_TRUE(s.ok()) << s.error << " for (" << t.vx << ", " << t.vy << ", " << t.wz << ")";
    const Twist2D e = mapping_.expectedTwist(c);
    EXPECT_GE(e.vx * t.vx, 0.0);
    EXPECT_GE(e.vy * t.vy, 0.0);
    EXPECT_GE(e.wz * t.wz, 0.0);
  }
}

TEST(TwistGaitParamsTest, InvalidCoefficientsThrowNamingTheKey) {
  TwistGaitParams p = testParams();
  p.turn_yaw_rate_gain = 0.0;
  try {
    TwistGait mapping(p);
    FAIL() << "no exception";
  } catch (const std::invalid_argument& e) {
    EXPECT_TRUE(mentions(e.what(), "turn_yaw_rate_gain")) << e.what();
  }
  p = testParams();
  p.dead_band_speed = -0.1;
  EXPECT_TRUE(mentions(p.validate().error, "dead_band_speed must be >= 0")) << p.validate().error;
}

// A teleop file with the test coefficients, @p key's line replaced by @p line (empty: dropped).
std::string writeTeleopFile(const std::string& name, const std::string& key = "", const std::string& line = "") {
  const std::string path = ::testing::TempDir() + "/" + name + ".yaml";
  std::ofstream out(path);
  const TwistGaitParams p = testParams();
  const std::pair<const char*, double> entries[] = {
      {"trot_speed_per_hz", p.trot_speed_per_hz},   {"trot_yaw_per_dy", p.trot_yaw_per_dy},
      {"turn_yaw_rate_gain", p.turn_yaw_rate_gain}, {"sidestep_speed_gain", p.sidestep_speed_gain},
      {"dead_band_speed", p.dead_band_speed},       {"dead_band_yaw_rate", p.dead_band_yaw_rate},
      {"yaw_rate_weight", p.yaw_rate_weight}};
  for (const auto& [k, v] : entries) {
    if (key == k) {
      out << line << "\n";
    } else {
      out << k << ": " << v << "\n";
    }
  }
  if (key.empty()) out << line << "\n";
  return path;
}

TEST(TwistGaitParamsTest, TheInstalledFileLoadsAndAFileReadsBackItsNumbers) {
  TwistGaitParams p;
  Status s = loadTwistGaitParams(defaultTeleopFile(), &p);
  ASSERT_TRUE(s.ok()) << s.error;
  EXPECT_NO_THROW(TwistGait{p});
  s = loadTwistGaitParams(writeTeleopFile("teleop_ok"), &p);
  ASSERT_TRUE(s.ok()) << s.error;
  EXPECT_EQ(p.trot_yaw_per_dy, 0.93);
  EXPECT_EQ(p.sidestep_speed_gain, 2.2);
}

TEST(TwistGaitParamsTest, BadFilesAreErrorsNamingTheKeyAndLeaveTheParamsAlone) {
  const TwistGaitParams before;
  TwistGaitParams p;
  Status s = loadTwistGaitParams(writeTeleopFile("teleop_missing", "trot_yaw_per_dy", ""), &p);
  EXPECT_TRUE(mentions(s.error, "missing key 'trot_yaw_per_dy'")) << s.error;
  s = loadTwistGaitParams(writeTeleopFile("teleop_unknown", "", "trot_speed_per_herz: 0.3"), &p);
  EXPECT_TRUE(mentions(s.error, "trot_speed_per_herz")) << s.error;
  s = loadTwistGaitParams(writeTeleopFile("teleop_text", "dead_band_speed", "dead_band_speed: small"), &p);
  EXPECT_TRUE(mentions(s.error, "dead_band_speed")) << s.error;
  s = loadTwistGaitParams(writeTeleopFile("teleop_negative", "sidestep_speed_gain", "sidestep_speed_gain: -2"), &p);
  EXPECT_TRUE(mentions(s.error, "sidestep_speed_gain must be > 0")) << s.error;
  EXPECT_TRUE(mentions(s.error, "teleop_negative.yaml")) << s.error;
  s = loadTwistGaitParams("/nonexistent/teleop.yaml", &p);
  EXPECT_TRUE(mentions(s.error, "/nonexistent/teleop.yaml")) << s.error;
  EXPECT_EQ(p.trot_speed_per_hz, before.trot_speed_per_hz);
  EXPECT_EQ(p.turn_yaw_rate_gain, before.turn_yaw_rate_gain);
}

TEST(TeleopScheduleTest, FromStandingTheFirstTwistIsSentAtOnceThenOnlyAtStrideBoundaries) {
  TeleopSchedule schedule(0.5);
  const GaitCommand turn = GaitCommand::turn(2.5, 0.2), trot = GaitCommand::trot(3.0, 0.0);
  EXPECT_EQ(schedule.onTwist(turn, 1.0), turn);
  EXPECT_FALSE(schedule.standing());
  EXPECT_EQ(schedule.onTwist(turn, 1.1), std::nullopt);
  EXPECT_EQ(schedule.onTwist(trot, 1.2), std::nullopt);  // the next boundary takes it
  EXPECT_EQ(schedule.onStride(1.3), trot);
  EXPECT_EQ(schedule.onTick(1.4), std::nullopt);
  EXPECT_EQ(schedule.onStride(1.6), trot);
}

TEST(TeleopScheduleTest, AZeroTwistStandsOnceAndAStaleOneStandsOnceAfterTheTimeout) {
  TeleopSchedule schedule(0.5);
  const GaitCommand trot = GaitCommand::trot(3.0, 0.0);
  EXPECT_EQ(schedule.onTwist(kStandCommand, 0.5), std::nullopt);  // standing already
  EXPECT_EQ(schedule.onTwist(trot, 1.0), trot);
  EXPECT_EQ(schedule.onTwist(kStandCommand, 1.1), kStandCommand);
  EXPECT_TRUE(schedule.standing());
  EXPECT_EQ(schedule.onTwist(kStandCommand, 1.2), std::nullopt);
  EXPECT_EQ(schedule.onStride(1.3), std::nullopt);  // the stop's last strides
  // Moving again, then silence: the tick at the timeout stands, once.
  EXPECT_EQ(schedule.onTwist(trot, 2.0), trot);
  EXPECT_EQ(schedule.onTick(2.5), std::nullopt);
  EXPECT_EQ(schedule.onTick(2.51), kStandCommand);
  EXPECT_EQ(schedule.onTick(2.6), std::nullopt);
  EXPECT_EQ(schedule.onStride(2.7), std::nullopt);
  // A stride boundary after the timeout stands as well.
  EXPECT_EQ(schedule.onTwist(trot, 3.0), trot);
  EXPECT_EQ(schedule.onStride(3.6), kStandCommand);
}

}  // namespace
}  // namespace llama_controller
