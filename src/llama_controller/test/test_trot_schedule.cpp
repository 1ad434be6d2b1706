// Stride timing: start-up, exact boundaries, commands latched to boundaries.
#include <gtest/gtest.h>

#include <cmath>
#include <vector>

#include "llama_controller/trot_schedule.h"

namespace llama_controller {
namespace {

constexpr double kDt = 0.0005;  // the simulator's physics step [s]

/// Steps of k * kDt from 0 to @p duration; records the step index of every boundary.
std::vector<int> runSteps(TrotSchedule* schedule, double duration) {
  std::vector<int> boundary_steps;
  const int steps = static_cast<int>(std::lround(duration / kDt));
  for (int k = 0; k <= steps; ++k) {
    const int before = schedule->strideIndex();
    const int passed = schedule->advance(k * kDt);
    EXPECT_EQ(schedule->strideIndex() - before, passed);
    for (int i = 0; i < passed; ++i) boundary_steps.push_back(k);
    EXPECT_GE(schedule->stridePhase(), 0.0);
    EXPECT_LT(schedule->stridePhase(), 1.0);
  }
  return boundary_steps;
}

/// First step index whose time reaches @p t.
int firstStepAtOrAfter(double t) { return static_cast<int>(std::ceil(t / kDt - 1e-6)); }

TEST(TrotScheduleTest, StartupThenBoundariesEveryPeriodExactly) {
  TrotSchedule schedule(1.0, {4.0, 0.0});
  schedule.reset(0.0);
  EXPECT_TRUE(schedule.inStartup());
  EXPECT_EQ(schedule.strideIndex(), 0);
  const std::vector<int> steps = runSteps(&schedule, 3.0);
  // End of start-up at 1 s, then every 1/f = 0.25 s.
  const std::vector<int> expected = {2000, 2500, 3000, 3500, 4000, 4500, 5000, 5500, 6000};
  EXPECT_EQ(steps, expected);
  EXPECT_FALSE(schedule.inStartup());
  EXPECT_EQ(schedule.strideIndex(), 9);
}

TEST(TrotScheduleTest, IrrationalPeriodBoundariesFallOnTheFirstStepPastThem) {
  TrotSchedule schedule(0.5, {4.74, 0.0});
  schedule.reset(0.0);
  const std::vector<int> steps = runSteps(&schedule, 2.5);
  ASSERT_EQ(steps.size(), 1u + static_cast<size_t>(2.0 * 4.74));  // start + 9 strides in 2 s
  for (size_t k = 0; k < steps.size(); ++k) {
    EXPECT_EQ(steps[k], firstStepAtOrAfter(0.5 + k / 4.74)) << "boundary " << k;
  }
}

TEST(TrotScheduleTest, CommandTakesEffectOnlyAtTheNextBoundary) {
  TrotSchedule schedule(0.0, {4.0, 0.0});
  schedule.reset(10.0);  // the clock need not start at zero
  schedule.advance(10.0);
  ASSERT_EQ(schedule.strideIndex(), 1);  // no start-up: the first stride starts at once
  schedule.advance(10.1);
  ASSERT_TRUE(schedule.setCommand({3.0, 0.1}).ok());
  ASSERT_TRUE(schedule.setCommand({2.5, -0.05}).ok());  // the last request before the boundary wins
  EXPECT_TRUE(schedule.hasPendingCommand());
  for (double t = 10.1; t < 10.25 - 1e-9; t += kDt) {
    schedule.advance(t);
    EXPECT_EQ(schedule.activeCommand().f, 4.0) << t;
    EXPECT_EQ(schedule.strideIndex(), 1) << t;
  }
  schedule.advance(10.25);
  EXPECT_EQ(schedule.strideIndex(), 2);
  EXPECT_EQ(schedule.activeCommand().f, 2.5);
  EXPECT_EQ(schedule.activeCommand().dy, -0.05);
  EXPECT_FALSE(schedule.hasPendingCommand());
  EXPECT_DOUBLE_EQ(schedule.strideStartTime(), 10.25);
  // The new stride lasts 1/2.5 s.
  EXPECT_NEAR(schedule.nextBoundaryTime(), 10.25 + 0.4, 1e-12);
  schedule.advance(10.6499);
  EXPECT_EQ(schedule.strideIndex(), 2);
  schedule.advance(10.65);
  EXPECT_EQ(schedule.strideIndex(), 3);
  EXPECT_EQ(schedule.activeCommand().f, 2.5);  // kept without a new request
}

TEST(TrotScheduleTest, CommandDuringStartupAppliesToTheFirstStride) {
  TrotSchedule schedule(1.0, {4.74, 0.0});
  schedule.reset(0.0);
  schedule.advance(0.5);
  ASSERT_TRUE(schedule.setCommand({3.0, 0.12}).ok());
  EXPECT_EQ(schedule.activeCommand().f, 4.74);
  schedule.advance(1.0);
  EXPECT_EQ(schedule.strideIndex(), 1);
  EXPECT_EQ(schedule.activeCommand().f, 3.0);
  EXPECT_EQ(schedule.activeCommand().dy, 0.12);
}

TEST(TrotScheduleTest, PhaseRunsLinearlyOverTheStride) {
  TrotSchedule schedule(0.0, {4.0, 0.0});
  schedule.reset(0.0);
  schedule.advance(0.0);
  schedule.advance(0.125);
  EXPECT_NEAR(schedule.stridePhase(), 0.5, 1e-12);
  schedule.advance(0.2);
  EXPECT_NEAR(schedule.stridePhase(), 0.8, 1e-12);
}

TEST(TrotScheduleTest, LongStepCrossesSeveralBoundaries) {
  TrotSchedule schedule(0.0, {4.0, 0.0});
  schedule.reset(0.0);
  EXPECT_EQ(schedule.advance(0.0), 1);
  EXPECT_EQ(schedule.advance(0.6), 2);  // boundaries at 0.25 and 0.5
  EXPECT_EQ(schedule.strideIndex(), 3);
  EXPECT_NEAR(schedule.stridePhase(), 0.4, 1e-12);
}

TEST(TrotScheduleTest, RejectsCommandsThatCannotBeTimed) {
  TrotSchedule schedule(0.0, {4.0, 0.0});
  schedule.reset(0.0);
  EXPECT_FALSE(schedule.setCommand({0.0, 0.0}).ok());
  EXPECT_FALSE(schedule.setCommand({-1.0, 0.0}).ok());
  EXPECT_FALSE(schedule.setCommand({std::nan(""), 0.0}).ok());
  EXPECT_FALSE(schedule.setCommand({4.0, std::nan("")}).ok());
  EXPECT_FALSE(schedule.hasPendingCommand());
}

TEST(TrotScheduleTest, ResetRestartsTheStartup) {
  TrotSchedule schedule(1.0, {4.0, 0.0});
  schedule.reset(0.0);
  schedule.advance(2.0);
  schedule.setCommand({3.0, 0.0});
  schedule.reset(5.0);
  EXPECT_TRUE(schedule.inStartup());
  EXPECT_FALSE(schedule.hasPendingCommand());
  EXPECT_EQ(schedule.activeCommand().f, 4.0);
  schedule.advance(5.99);
  EXPECT_TRUE(schedule.inStartup());
  schedule.advance(6.0);
  EXPECT_EQ(schedule.strideIndex(), 1);
}

}  // namespace
}  // namespace llama_controller
