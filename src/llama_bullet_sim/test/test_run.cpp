// Constant-command runs (llama_sim_run's core): the motion window, goal and fall stops.
#include <gtest/gtest.h>

#include "llama_bullet_sim/run.h"

namespace llama_bullet_sim {
namespace {

GaitRunOptions options(ControllerType type, double duration) {
  GaitRunOptions o;
  EXPECT_TRUE(loadTableOneParams(&o.config).ok());
  o.controller.type = type;
  o.duration = duration;
  o.gait = {4.74, 0.0};
  return o;
}

TEST(RunGait, StandingRunCoversTheWholeRun) {
  RunSummary s;
  ASSERT_TRUE(runGait(options(ControllerType::kStand, 1.0), nullptr, &s).ok());
  EXPECT_EQ(s.strides, 0);
  EXPECT_FALSE(s.fell);
  EXPECT_DOUBLE_EQ(s.motion_start_s, 0.0);
  EXPECT_NEAR(s.sim_time_s, 1.0, 1e-9);
  EXPECT_NEAR(s.duration_s, 1.0, 1e-9);
  EXPECT_GT(s.energy_J, 0.0);
  EXPECT_NEAR(s.mean_power_W, s.energy_J / s.duration_s, 1e-9);
  EXPECT_LT(s.distance_m, 0.05);
}

TEST(RunGait, TrotRunStartsItsWindowAtTheFirstStride) {
  int strides = 0;
  double stride_energy = 0.0;
  RunSummary s;
  const GaitRunOptions o = options(ControllerType::kTrot, 3.0);
  ASSERT_TRUE(runGait(
                  o,
                  [&](const StrideRecord& r) {
                    ++strides;
                    stride_energy += r.energy;
                  },
                  &s)
                  .ok());
  EXPECT_FALSE(s.fell) << s.fall_reason;
  EXPECT_NEAR(s.motion_start_s, 1.0, 1e-9);  // the gait file's 1 s start-up
  EXPECT_NEAR(s.duration_s, 2.0, 1e-9);
  EXPECT_EQ(s.strides, strides);
  EXPECT_EQ(s.strides, 9);  // 2 s at 4.74 Hz: 9 whole strides
  EXPECT_GT(s.distance_m, 1.0);
  // The window's energy holds the finished strides' and the open one's.
  EXPECT_GT(s.energy_J, stride_energy);
  EXPECT_LT(s.energy_J, stride_energy * 1.2);
  EXPECT_NEAR(s.mean_speed_mps, s.distance_m / 2.0, 1e-12);
  EXPECT_GT(s.min_contact_mass_kg, 0.1);
}

TEST(RunGait, StopsAtTheGoal) {
  GaitRunOptions o = options(ControllerType::kTrot, 10.0);
  Scenario sc;
  sc.name = "near";
  sc.bounds = {-5, 5, -5, 5};
  sc.goal = {1.0, 0.0, 0.3};
  o.config.scenario = sc;
  RunSummary s;
  ASSERT_TRUE(runGait(o, nullptr, &s).ok());
  EXPECT_TRUE(s.reached_goal);
  EXPECT_LT(s.sim_time_s, 3.0);
}

TEST(RunGait, RejectsBadOptions) {
  GaitRunOptions o = options(ControllerType::kTrot, -1.0);
  RunSummary s;
  EXPECT_NE(runGait(o, nullptr, &s).error.find("duration"), std::string::npos);
  o = options(ControllerType::kTrot, 1e308);  // overflowed the step count: a run of 0 s
  EXPECT_EQ(runGait(o, nullptr, &s).error, "duration must be in (0, 86400] s");
  o = options(ControllerType::kTrot, 1.0);
  o.controller.gait_file = "/nonexistent/gait.yaml";
  EXPECT_FALSE(runGait(o, nullptr, &s).ok());
}

}  // namespace
}  // namespace llama_bullet_sim
