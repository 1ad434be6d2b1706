// The tracker node's result recording without ROS: a goal fed synthetic simulator totals, strides,
// odometry and its end.
#include <gtest/gtest.h>

#include "sbmpo_planner/goal_recorder.h"

namespace sbmpo_planner {
namespace {

// The simulator's status at @p t: 10 J and 0.5 m per second since t = 0 (100 J, 10 m before).
SimSample status(double t, int collisions, bool fallen = false, double fall_time = 0.0) {
  return {{t, 100.0 + 10.0 * t, 10.0 + 0.5 * t}, collisions, fallen, fall_time};
}

TrackerStats stats(int repairs, int resolves, int corrections) {
  TrackerStats s;
  s.repairs = repairs;
  s.resolves = resolves;
  s.corrections = corrections;
  return s;
}

TEST(GoalRecorder, MeasuresTheWindowFromTheFirstCommandedStrideToTheEnd) {
  GoalRecorder r;
  EXPECT_FALSE(r.hasStatus());
  r.simStatus(status(0.0, 2));  // two contacts before the goal
  EXPECT_TRUE(r.hasStatus());
  r.start("field", "energy");
  r.firstPlanAnswered("distance", 12.5, 5.0, 50.0, 8.0);
  Plan plan;
  plan.start = {0.0, 0.0, 0.0};
  plan.strides.resize(2);
  plan.strides[0].end = {0.3, 0.0, 0.0};
  plan.strides[1].end = {0.6, 0.1, 0.0};
  r.firstPlanAccepted(plan);
  for (double t = 1.0; t <= 5.0; t += 1.0) r.simStatus(status(t, t >= 3.0 ? 5 : 2));
  EXPECT_EQ(r.stride(2.0), 1);
  EXPECT_EQ(r.stride(2.4), 2);  // the window starts at the first stride
  EXPECT_TRUE(r.odometry({0.0, 0.0, 0.0}, false));
  EXPECT_FALSE(r.odometry({0.04, 0.0, 0.0}, false));  // less than 5 cm on
  EXPECT_TRUE(r.odometry({0.06, 0.0, 0.0}, false));
  EXPECT_TRUE(r.odometry({0.07, 0.0, 0.0}, true));  // the pose the goal succeeds at
  r.end("succeeded", "reached the goal region", 5.5, 1000.0, nullptr);

  EXPECT_TRUE(r.pending());
  EXPECT_FALSE(r.due(1001.0));  // the totals at 5.5 s have not arrived
  r.simStatus(status(6.0, 6));  // a contact after the end is not the goal's
  EXPECT_TRUE(r.due(1001.0));
  const GoalResult& g = r.finish();
  EXPECT_FALSE(r.pending());
  EXPECT_FALSE(r.due(1001.0));
  EXPECT_EQ(g.scenario, "field");
  EXPECT_EQ(g.cost, "distance");  // the planner's answer names the cost
  EXPECT_EQ(g.outcome, "succeeded");
  EXPECT_EQ(g.reason, "reached the goal region");
  EXPECT_TRUE(g.reached_goal);
  EXPECT_FALSE(g.fell);
  EXPECT_EQ(g.collisions, 3);  // 5 at the end, 2 at the start
  EXPECT_EQ(g.strides, 2);
  EXPECT_NEAR(g.energy_J, 10.0 * 3.5, 1e-9);  // interpolated at 5.5 s between the samples at 5 and 6 s
  EXPECT_NEAR(g.distance_m, 0.5 * 3.5, 1e-9);
  EXPECT_NEAR(g.duration_s, 3.5, 1e-9);
  EXPECT_DOUBLE_EQ(g.planning_time_ms, 12.5);
  EXPECT_DOUBLE_EQ(g.predicted_distance_m, 5.0);
  EXPECT_DOUBLE_EQ(g.predicted_energy_J, 50.0);
  EXPECT_DOUBLE_EQ(g.predicted_duration_s, 8.0);
  ASSERT_EQ(g.planned.size(), 3u);
  EXPECT_DOUBLE_EQ(g.planned[2].y, 0.1);
  ASSERT_EQ(g.executed.size(), 3u);
  EXPECT_DOUBLE_EQ(g.executed.back().x, 0.07);
  EXPECT_EQ(g.replans, 0);
  EXPECT_EQ(g.corrections, 0);
  const nlohmann::json j = toJson(g);
  EXPECT_EQ(j["collisions"], 3);
  EXPECT_EQ(j["executed"].size(), 3u);
}

TEST(GoalRecorder, WaitsForTheTotalsAtTheEndAtMostTwoSecondsOfWallTime) {
  GoalRecorder r;
  EXPECT_FALSE(r.pending());
  EXPECT_FALSE(r.due(0.0));
  r.start("", "");
  r.end("aborted", "no plan", 3.0, 50.0, nullptr);  // no status at all
  EXPECT_FALSE(r.due(50.0));
  EXPECT_FALSE(r.due(50.0 + GoalRecorder::kTotalsWait));
  EXPECT_TRUE(r.due(50.0 + GoalRecorder::kTotalsWait + 0.01));
  const GoalResult& g = r.finish();
  EXPECT_EQ(g.collisions, 0);
  EXPECT_EQ(g.strides, 0);
  EXPECT_EQ(g.energy_J, 0.0);  // no stride, no window
  EXPECT_EQ(g.duration_s, 0.0);

  r.simStatus(status(1.0, 0));
  r.start("", "");
  r.stride(1.0);
  r.end("preempted", "canceled", 2.0, 60.0, nullptr);
  EXPECT_FALSE(r.due(61.9));
  r.simStatus(status(2.0, 0));  // the totals at the end exactly
  EXPECT_TRUE(r.due(60.0));
  EXPECT_NEAR(r.finish().energy_J, 10.0, 1e-9);
  // Totals that stop before the end: after the wait, the window ends at the last sample.
  r.start("", "");
  r.stride(2.0);
  r.end("aborted", "odometry stale", 4.0, 70.0, nullptr);
  EXPECT_TRUE(r.due(72.5));
  EXPECT_EQ(r.finish().energy_J, 0.0);
  EXPECT_NEAR(r.result().duration_s, 2.0, 1e-9);
}

TEST(GoalRecorder, SumsReplansAndCorrectionsOverTheApproaches) {
  GoalRecorder r;
  r.start("", "");
  r.replanned(stats(2, 1, 3));               // first approach: 3 replans, and the new plan is one more
  r.replanned(stats(0, 0, 1));               // second: the new plan
  const TrackerStats last = stats(1, 1, 4);  // the current approach's tracker
  r.end("aborted", "the robot stands outside the goal", 9.0, 0.0, &last);
  EXPECT_EQ(r.result().replans, (2 + 1 + 1) + (0 + 0 + 1) + (1 + 1));
  EXPECT_EQ(r.result().corrections, 3 + 1 + 4);
  // A new goal starts from nothing.
  r.start("", "");
  r.end("aborted", "no plan", 0.0, 0.0, nullptr);
  EXPECT_EQ(r.result().replans, 0);
  EXPECT_EQ(r.result().corrections, 0);
}

TEST(GoalRecorder, FallsAsOfTheEnd) {
  GoalRecorder r;
  r.simStatus(status(1.0, 0));
  r.start("", "");
  r.stride(1.0);
  r.end("aborted", "odometry stale", 2.0, 0.0, nullptr);
  EXPECT_FALSE(r.result().fell);
  r.simStatus(status(2.5, 0, true, 1.9));  // reported after the end, fell before it
  EXPECT_TRUE(r.finish().fell);

  r.start("", "");
  r.end("aborted", "canceled", 1.0, 0.0, nullptr);  // the robot lies since before the goal
  EXPECT_TRUE(r.result().fell);

  GoalRecorder later;
  later.start("", "");
  later.end("preempted", "canceled", 2.0, 0.0, nullptr);
  later.simStatus(status(3.0, 0, true, 2.8));  // fell after the end
  EXPECT_FALSE(later.finish().fell);
}

}  // namespace
}  // namespace sbmpo_planner
