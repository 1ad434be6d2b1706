// SBMPC tracker on stride-level plants: the simulator's command timing with a model playing the
// robot (exact, biased), and map changes that block the plan.
#include <gtest/gtest.h>

#include <algorithm>
#include <fstream>

#include "sbmpo_planner/goal_result.h"
#include "sbmpo_planner/sbmpc_tracker.h"
#include "test_helpers.h"
#include "tracker_loop.h"

namespace sbmpo_planner {
namespace {

using test::box;
using test::cylinder;
using test::makeGrid;

// A field with a few obstacles between start and goal (the analytic model turns with a radius of
// 1.6 m at best).
std::vector<llama_world::Obstacle> fieldObstacles() {
  return {cylinder(4.0, 3.6, 0.35), cylinder(6.0, 2.2, 0.4), box(8.0, 4.2, 0.3, 1.6)};
}
OccupancyGrid fieldGrid(const std::vector<llama_world::Obstacle>& extra = {}) {
  std::vector<llama_world::Obstacle> obs = fieldObstacles();
  obs.insert(obs.end(), extra.begin(), extra.end());
  return makeGrid(0.0, 13.0, 0.0, 6.0, 0.05, obs);
}

const Pose2D kStart{1.0, 3.0, 0.0};
const GoalRegion kGoal{11.5, 3.0, 0.4};

struct Fixture {
  std::shared_ptr<const Model> model = test::analyticModel();
  PlannerParams planner_params;
  TrackerParams tracker_params;
  OccupancyGrid grid = fieldGrid();
  Plan plan;
  std::unique_ptr<SbmpcTracker> tracker;

  explicit Fixture(const std::string& cost = "energy", const TrackerParams& tracking = TrackerParams())
      : tracker_params(tracking) {
    planner_params.cost = test::parsed(cost, parseCostKind);
    auto planner = test::makePlanner(planner_params, model);
    EXPECT_TRUE(planner->setMap(grid).ok());
    plan = planner->solve(kStart, kGoal);
    EXPECT_EQ(plan.status, PlanStatus::kExact) << plan.message;
    EXPECT_TRUE(SbmpcTracker::create(planner_params, tracker_params, model, &tracker).ok());
    EXPECT_TRUE(tracker->setMap(grid).ok());
  }
};

TEST(SbmpcTracker, PerfectModelSendsThePlanUnchanged) {
  for (const std::string cost : {"energy", "distance"}) {
    Fixture fx(cost);
    const test::LoopResult r = test::runTracker(fx.tracker.get(), fx.plan, *fx.model, &fx.grid, 200);
    EXPECT_TRUE(r.reached_goal) << cost;
    EXPECT_FALSE(r.collided) << cost;
    // Every stride ran exactly the plan's control, in order, until the goal was entered.
    ASSERT_LE(r.executed.size(), fx.plan.strides.size());
    EXPECT_GE(r.executed.size() + 2, fx.plan.strides.size());
    for (std::size_t i = 0; i < r.executed.size(); ++i) {
      EXPECT_EQ(r.executed[i].f, fx.plan.strides[i].control.f) << cost << " stride " << i;
      EXPECT_EQ(r.executed[i].dy, fx.plan.strides[i].control.dy) << cost << " stride " << i;
    }
    for (const TrackerDecision& d : r.decisions) {
      if (d.stand) continue;
      EXPECT_EQ(d.action, TrackerAction::kFollow);
      EXPECT_LT(d.cross_track_error, 1e-9);
    }
    EXPECT_EQ(fx.tracker->stats().corrections, 0);
    EXPECT_EQ(fx.tracker->stats().late_commands, 0);
  }
}

TEST(SbmpcTracker, BiasedModelIsCorrectedAndStillReachesTheGoal) {
  Fixture fx;
  // The "robot" is 8 % slower and drifts left at 0.06 rad/s, turning 15 % less than the model says.
  const test::BiasedModel plant(fx.model, 0.92, 0.85, 0.06);
  const test::LoopResult open = test::runOpenLoop(fx.plan, plant, &fx.grid);
  const double open_miss = std::hypot(open.poses.back().x - kGoal.x, open.poses.back().y - kGoal.y);
  EXPECT_FALSE(open.reached_goal) << "the bias must matter: open loop ends " << open_miss << " m from the goal";

  const test::LoopResult r = test::runTracker(fx.tracker.get(), fx.plan, plant, &fx.grid, 200);
  EXPECT_TRUE(r.reached_goal);
  EXPECT_FALSE(r.collided);
  EXPECT_GT(fx.tracker->stats().corrections, 0);
  EXPECT_EQ(fx.tracker->stats().resolves, 0);  // small errors are corrected, not re-planned
  // It stays near the plan: every predicted pose within the rejoin distance, mostly within 0.2 m.
  int far = 0;
  for (const TrackerDecision& d : r.decisions) {
    EXPECT_LE(d.cross_track_error, fx.tracker_params.rejoin_distance);
    if (d.cross_track_error > 0.2) ++far;
  }
  EXPECT_LE(far, static_cast<int>(r.decisions.size()) / 10);
}

double frequencyChanges(const std::vector<GaitCommand>& controls) {
  double sum = 0.0;
  for (std::size_t i = 1; i < controls.size(); ++i) sum += std::abs(controls[i].f - controls[i - 1].f);
  return sum;
}

TEST(SbmpcTracker, AFrequencyChangeWeightKeepsCorrectionsFromChangingF) {
  // The distance cost prices no change of f, so corrections pick whatever f tracks best; each
  // change costs transition energy the plan never counted. The weight makes them keep f.
  TrackerParams held_params;
  held_params.frequency_change_weight = 0.01;
  Fixture free_f("distance"), held("distance", held_params);
  const test::BiasedModel plant(free_f.model, 0.92, 0.85, 0.06);
  const test::LoopResult a = test::runTracker(free_f.tracker.get(), free_f.plan, plant, &free_f.grid, 200);
  const test::LoopResult b = test::runTracker(held.tracker.get(), held.plan, plant, &held.grid, 200);
  EXPECT_TRUE(a.reached_goal);
  EXPECT_TRUE(b.reached_goal);
  EXPECT_FALSE(b.collided);
  std::vector<GaitCommand> planned;
  for (const PlannedStride& st : free_f.plan.strides) planned.push_back(st.control);
  const double plan_df = frequencyChanges(planned), free_df = frequencyChanges(a.executed),
               held_df = frequencyChanges(b.executed);
  EXPECT_GT(free_df, plan_df) << "the corrections must change f for this test to mean something";
  EXPECT_LT(held_df, 0.7 * free_df) << "plan " << plan_df << " Hz, free " << free_df << " Hz, held " << held_df
                                    << " Hz";
}

TEST(SbmpcTracker, CorrectionsAreDeterministic) {
  Fixture a, b;
  const test::BiasedModel plant(a.model, 0.95, 1.1, -0.04);
  const test::LoopResult ra = test::runTracker(a.tracker.get(), a.plan, plant, &a.grid, 200);
  const test::LoopResult rb = test::runTracker(b.tracker.get(), b.plan, plant, &b.grid, 200);
  ASSERT_EQ(ra.executed.size(), rb.executed.size());
  for (std::size_t i = 0; i < ra.executed.size(); ++i) {
    EXPECT_EQ(ra.executed[i].f, rb.executed[i].f);
    EXPECT_EQ(ra.executed[i].dy, rb.executed[i].dy);
  }
}

TEST(SbmpcTracker, BlockedPlanTriggersReplan) {
  Fixture fx;
  // A new obstacle on the plan, about 60 % of the way, appears after 5 strides.
  const PlannedStride& on_path = fx.plan.strides[fx.plan.strides.size() * 6 / 10];
  const OccupancyGrid blocked = fieldGrid({cylinder(on_path.end.x, on_path.end.y, 0.3)});
  const test::LoopResult r = test::runTracker(fx.tracker.get(), fx.plan, *fx.model, &blocked, 200, [&](int stride) {
    if (stride == 5) {
      ASSERT_TRUE(fx.tracker->updateMap(blocked).ok());
    }
  });
  int repaired = 0;
  for (const TrackerDecision& d : r.decisions) repaired += d.action == TrackerAction::kRepaired;
  EXPECT_EQ(repaired, 1);
  EXPECT_EQ(fx.tracker->stats().repairs, 1);
  EXPECT_EQ(fx.tracker->stats().resolves, 0);
  EXPECT_TRUE(r.reached_goal);
  EXPECT_FALSE(r.collided);  // checked against the new map
  EXPECT_FALSE(test::planCollides(fx.tracker->plan(), *fx.model, blocked, FootprintParams()));
}

TEST(SbmpcTracker, MapChangeAwayFromThePlanKeepsIt) {
  Fixture fx;
  const OccupancyGrid changed = fieldGrid({cylinder(2.0, 0.8, 0.3)});  // far from the plan
  const test::LoopResult r = test::runTracker(fx.tracker.get(), fx.plan, *fx.model, &changed, 200, [&](int stride) {
    if (stride == 3) {
      ASSERT_TRUE(fx.tracker->updateMap(changed).ok());
    }
  });
  EXPECT_TRUE(r.reached_goal);
  EXPECT_EQ(fx.tracker->stats().repairs + fx.tracker->stats().resolves, 0);
  EXPECT_EQ(fx.tracker->stats().corrections, 0);
}

TEST(SbmpcTracker, RobotPushedOffThePlanPlansAgainFromItsPose) {
  Fixture fx;
  // A plant that, once, ends a stride 1 m to the side (a push).
  int calls = 0;
  std::array<GaitCommand, 2> first;
  ASSERT_TRUE(fx.tracker->start(fx.plan, &first).ok());
  std::vector<TrackerDecision> decisions;
  const test::LoopResult r = test::runStrideLoop(
      *fx.model, fx.plan.start, first,
      [&](const Pose2D& measured, const GaitCommand& executed) -> std::optional<GaitCommand> {
        Pose2D m = measured;
        if (++calls == 4) m.y -= 1.0;  // what the decision sees; the loop's pose is unchanged
        const TrackerDecision d = fx.tracker->next(m, executed);
        decisions.push_back(d);
        if (d.stand) return std::nullopt;
        return d.control;
      },
      kGoal, &fx.grid, 200);
  ASSERT_GE(decisions.size(), 4u);
  EXPECT_EQ(decisions[3].action, TrackerAction::kResolved) << decisions[3].message;
  EXPECT_GE(fx.tracker->stats().resolves, 1);
  EXPECT_TRUE(fx.tracker->plan().found());
  EXPECT_FALSE(r.collided);
}

TEST(SbmpcTracker, PlanUsedUpBesideTheGoalRegionPlansAgain) {
  // The tracker has followed the plan to its end; the next decision sees the robot 0.5 m beside
  // the plan's end (away from the goal's centre): its prediction lies past the end, outside the
  // 0.4 m goal region, but nearer the plan than rejoin_distance. The plan is used up there, so the
  // tracker plans again from that pose (a loop back, in an open field with room for it) instead of
  // running on past the goal.
  const std::shared_ptr<const Model> model = test::analyticModel();
  const OccupancyGrid open = makeGrid(0.0, 20.0, -6.0, 12.0, 0.05);
  const GoalRegion goal{8.0, 3.0, 0.4};
  PlannerParams planner_params;
  auto planner = test::makePlanner(planner_params, model);
  ASSERT_TRUE(planner->setMap(open).ok());
  const Plan plan = planner->solve(kStart, goal);
  ASSERT_EQ(plan.status, PlanStatus::kExact) << plan.message;
  std::unique_ptr<SbmpcTracker> tracker;
  ASSERT_TRUE(SbmpcTracker::create(planner_params, TrackerParams(), model, &tracker).ok());
  ASSERT_TRUE(tracker->setMap(open).ok());
  const test::LoopResult plain = test::runTracker(tracker.get(), plan, *model, &open, 200);
  ASSERT_TRUE(plain.reached_goal);
  const std::size_t last = plain.decisions.size();  // its prediction is the plan's end
  const Pose2D end = plan.strides.back().end;
  ASSERT_NEAR(std::hypot(plain.decisions.back().predicted.x - end.x, plain.decisions.back().predicted.y - end.y), 0.0,
              1e-9);
  // Again, the last decision seeing the robot 0.5 m to the side (away from the goal's centre) and
  // 0.1 m ahead: its prediction lies beyond the plan's end.
  const double c = std::cos(end.yaw), s = std::sin(end.yaw);
  const double side = (goal.x - end.x) * -s + (goal.y - end.y) * c > 0.0 ? -1.0 : 1.0;
  std::array<GaitCommand, 2> first;
  ASSERT_TRUE(tracker->start(plan, &first).ok());
  std::size_t calls = 0;
  std::vector<TrackerDecision> decisions;
  test::runStrideLoop(
      *model, plan.start, first,
      [&](const Pose2D& measured, const GaitCommand& executed) -> std::optional<GaitCommand> {
        Pose2D m = measured;
        if (++calls == last) {
          m.x += 0.1 * c - side * 0.5 * s;
          m.y += 0.1 * s + side * 0.5 * c;
        }
        const TrackerDecision d = tracker->next(m, executed);
        decisions.push_back(d);
        if (d.stand) return std::nullopt;
        return d.control;
      },
      goal, &open, 200);
  ASSERT_GE(decisions.size(), last);
  const TrackerDecision& d = decisions[last - 1];
  ASSERT_FALSE(goal.contains(d.predicted.x, d.predicted.y));
  EXPECT_LT(std::hypot(d.predicted.x - end.x, d.predicted.y - end.y), TrackerParams().rejoin_distance);
  EXPECT_EQ(d.action, TrackerAction::kResolved) << d.message;
  EXPECT_NE(d.message.find("used up"), std::string::npos) << d.message;
  EXPECT_EQ(tracker->stats().resolves, 1);
  // The new plan ends in the goal region, goal_margin inside its edge.
  const Pose2D& new_end = tracker->plan().strides.back().end;
  EXPECT_TRUE(planningRegion(goal, TrackerParams().goal_margin).contains(new_end.x, new_end.y))
      << std::hypot(new_end.x - goal.x, new_end.y - goal.y);
}

TEST(SbmpcTracker, PlansEndGoalMarginInsideTheGoalRegion) {
  const GoalRegion goal{4.0, -2.0, 0.5};
  EXPECT_DOUBLE_EQ(planningRegion(goal, 0.2).tolerance, 0.3);
  EXPECT_DOUBLE_EQ(planningRegion(goal, 0.0).tolerance, 0.5);
  EXPECT_DOUBLE_EQ(planningRegion(goal, 0.4).tolerance, 0.25);  // at least half the radius
  EXPECT_EQ(planningRegion(goal, 0.2).x, goal.x);
  EXPECT_EQ(planningRegion(goal, 0.2).y, goal.y);
  // A robot pushed 1 m off its plan plans again. Without the margin the new plan ends at its first
  // stride into the region, near the edge; with it, goal_margin inside.
  double edge_end = -1.0;
  for (const double margin : {0.0, 0.2}) {
    TrackerParams params;
    params.goal_margin = margin;
    Fixture fx("energy", params);
    int calls = 0;
    std::array<GaitCommand, 2> first;
    ASSERT_TRUE(fx.tracker->start(fx.plan, &first).ok());
    test::runStrideLoop(
        *fx.model, fx.plan.start, first,
        [&](const Pose2D& measured, const GaitCommand& executed) -> std::optional<GaitCommand> {
          Pose2D m = measured;
          if (++calls == 4) m.y -= 1.0;  // as in RobotPushedOffThePlanPlansAgainFromItsPose
          const TrackerDecision d = fx.tracker->next(m, executed);
          if (d.stand) return std::nullopt;
          return d.control;
        },
        kGoal, &fx.grid, 200);
    ASSERT_GE(fx.tracker->stats().resolves, 1) << margin;
    const Pose2D& end = fx.tracker->plan().strides.back().end;
    const double to_goal = std::hypot(end.x - kGoal.x, end.y - kGoal.y);
    EXPECT_LE(to_goal, planningRegion(kGoal, margin).tolerance) << margin;
    if (margin == 0.0) edge_end = to_goal;
  }
  EXPECT_GT(edge_end, planningRegion(kGoal, 0.2).tolerance)
      << "the plan without the margin ends deep inside: nothing tested";
  TrackerParams bad;
  bad.goal_margin = -0.1;
  EXPECT_NE(bad.validate().error.find("goal_margin"), std::string::npos);
}

TEST(SbmpcTracker, UnreachableGoalAfterTheMapChangeStands) {
  Fixture fx;
  // A wall around the goal.
  const OccupancyGrid walled = fieldGrid({box(10.3, 3.0, 0.3, 6.0)});
  const test::LoopResult r = test::runTracker(fx.tracker.get(), fx.plan, *fx.model, &walled, 200, [&](int stride) {
    if (stride == 2) {
      ASSERT_TRUE(fx.tracker->updateMap(walled).ok());
    }
  });
  const auto failed = std::find_if(r.decisions.begin(), r.decisions.end(),
                                   [](const TrackerDecision& d) { return d.action == TrackerAction::kFailed; });
  ASSERT_NE(failed, r.decisions.end());
  EXPECT_TRUE(failed->stand);
  EXPECT_NE(failed->message.find("no new plan"), std::string::npos) << failed->message;
  // Every later decision stands too, and the robot stops short of the wall.
  for (auto it = failed; it != r.decisions.end(); ++it) EXPECT_TRUE(it->stand);
  EXPECT_FALSE(r.reached_goal);
  EXPECT_FALSE(r.collided);
}

TEST(SbmpcTracker, StuckRobotGivesUp) {
  Fixture fx;
  const test::BiasedModel stuck(fx.model, 0.0, 0.0, 0.0);  // strides that go nowhere
  const test::LoopResult r = test::runTracker(fx.tracker.get(), fx.plan, stuck, &fx.grid, 50);
  ASSERT_FALSE(r.decisions.empty());
  const auto failed = std::find_if(r.decisions.begin(), r.decisions.end(),
                                   [](const TrackerDecision& d) { return d.action == TrackerAction::kFailed; });
  ASSERT_NE(failed, r.decisions.end());
  EXPECT_EQ(failed - r.decisions.begin(), fx.tracker_params.stall_strides);  // the first decision has no previous pose
  EXPECT_NE(failed->message.find("not advanced"), std::string::npos) << failed->message;
}

TEST(SbmpcTracker, RefusesPlansWithoutStrides) {
  Fixture fx;
  Plan empty;
  empty.status = PlanStatus::kNoPath;
  std::array<GaitCommand, 2> first;
  EXPECT_FALSE(fx.tracker->start(empty, &first).ok());
}

TEST(SbmpcTracker, StandsOnAPredictionDeepInsideTheGoalRegionOnly) {
  // The plan ends at its first stride inside the region, near the edge. With stand_margin 0 the
  // tracker stands on the prediction of that end; with 0.15 m it lets the robot run on (the loop,
  // like the odometry, ends the goal when the trunk enters the region), so a robot a little beside
  // its prediction does not stop outside.
  Fixture fx;
  const Pose2D end = fx.plan.strides.back().end;
  const double to_goal = std::hypot(end.x - kGoal.x, end.y - kGoal.y);
  ASSERT_LT(to_goal, kGoal.tolerance);
  ASSERT_GT(to_goal, kGoal.tolerance - 0.15) << "the plan ends deep inside: nothing to test";
  for (const double margin : {0.0, 0.15}) {
    TrackerParams params = fx.tracker_params;
    params.stand_margin = margin;
    std::unique_ptr<SbmpcTracker> tracker;
    ASSERT_TRUE(SbmpcTracker::create(fx.planner_params, params, fx.model, &tracker).ok());
    ASSERT_TRUE(tracker->setMap(fx.grid).ok());
    const test::LoopResult r = test::runTracker(tracker.get(), fx.plan, *fx.model, &fx.grid, 200);
    EXPECT_TRUE(r.reached_goal) << margin;
    ASSERT_FALSE(r.decisions.empty());
    const TrackerDecision& last = r.decisions.back();  // predicts the plan's end
    EXPECT_NEAR(std::hypot(last.predicted.x - end.x, last.predicted.y - end.y), 0.0, 1e-9) << margin;
    EXPECT_EQ(last.stand, margin == 0.0) << margin;
  }
  TrackerParams bad;
  bad.stand_margin = -0.1;
  EXPECT_NE(bad.validate().error.find("stand_margin"), std::string::npos);
}

TEST(StandWatch, PlansAgainOutsideTheGoalRegionThenGivesUp) {
  StandWatch w(0.3, 3);
  w.reset();
  w.planned();  // the goal's first plan
  // Moving, or standing inside the region (the odometry ends the goal there): wait.
  EXPECT_EQ(w.update(10.0, false, false), StandWatch::Action::kWait);
  EXPECT_EQ(w.update(10.5, true, true), StandWatch::Action::kWait);
  EXPECT_EQ(w.update(11.0, true, true), StandWatch::Action::kWait);
  // Standing outside: wait for settle_time of standing, then plan again.
  EXPECT_EQ(w.update(12.0, true, false), StandWatch::Action::kWait);
  EXPECT_EQ(w.update(12.2, true, false), StandWatch::Action::kWait);
  EXPECT_EQ(w.update(12.3, false, false), StandWatch::Action::kWait);  // moved: the settling restarts
  EXPECT_EQ(w.update(12.4, true, false), StandWatch::Action::kWait);
  EXPECT_EQ(w.update(12.69, true, false), StandWatch::Action::kWait);
  EXPECT_EQ(w.update(12.71, true, false), StandWatch::Action::kPlanAgain);
  w.planned();
  EXPECT_EQ(w.update(20.0, true, false), StandWatch::Action::kWait);
  EXPECT_EQ(w.update(20.4, true, false), StandWatch::Action::kPlanAgain);
  w.planned();
  EXPECT_EQ(w.plans(), 3);
  EXPECT_EQ(w.update(30.0, true, false), StandWatch::Action::kWait);
  EXPECT_EQ(w.update(30.3, true, false), StandWatch::Action::kAbort);  // three plans made: give up
  w.reset();                                                           // a new goal
  EXPECT_EQ(w.plans(), 0);
}

TEST(TotalsHistory, InterpolatesInTimeKeepsItsSpanAndIgnoresOlderSamples) {
  TotalsHistory h;
  TotalsSample out;
  EXPECT_FALSE(h.at(1.0, &out));
  h.add({1.0, 100.0, 2.0});
  h.add({3.0, 300.0, 6.0});
  h.add({2.0, 999.0, 99.0});  // older than the last one: ignored
  ASSERT_TRUE(h.at(2.5, &out));
  EXPECT_DOUBLE_EQ(out.time, 2.5);
  EXPECT_DOUBLE_EQ(out.energy, 250.0);
  EXPECT_DOUBLE_EQ(out.distance, 5.0);
  ASSERT_TRUE(h.at(0.0, &out));  // before the first sample: the first, at the asked time
  EXPECT_DOUBLE_EQ(out.energy, 100.0);
  EXPECT_DOUBLE_EQ(out.time, 0.0);
  ASSERT_TRUE(h.at(9.0, &out));  // after the last: the last
  EXPECT_DOUBLE_EQ(out.energy, 300.0);
  // A span of 10 s: samples older than that before the newest are dropped (two always stay).
  h.add({20.0, 2000.0, 40.0}, 10.0);
  h.add({21.0, 2100.0, 42.0}, 10.0);
  ASSERT_TRUE(h.at(2.0, &out));
  EXPECT_DOUBLE_EQ(out.energy, 2000.0);
  EXPECT_DOUBLE_EQ(h.latest().distance, 42.0);
}

TEST(GoalResult, JsonHasTheResultFileKeys) {
  GoalResult r;
  r.scenario = "gap";
  r.outcome = "succeeded";
  r.energy_J = 1234.5;
  r.predicted_energy_J = 1200.0;
  r.planned = {{0.0, 0.0, 0.0}, {1.0, 0.5, 0.2}};
  const nlohmann::json j = toJson(r);
  for (const char* key :
       {"scenario", "cost", "outcome", "reason", "reached_goal", "collisions", "fell", "strides", "distance_m",
        "energy_J", "duration_s", "planning_time_ms", "predicted", "replans", "corrections", "planned", "executed"}) {
    EXPECT_TRUE(j.contains(key)) << key;
  }
  EXPECT_EQ(j.at("outcome").get<std::string>(), "succeeded");
  EXPECT_DOUBLE_EQ(j.at("predicted").at("energy_J").get<double>(), 1200.0);
  EXPECT_DOUBLE_EQ(j.at("planned").at(1).at(0).get<double>(), 1.0);
  EXPECT_EQ(j.at("planned").at(1).size(), 2u);  // [x, y]
}

TEST(TrackerParams, ValidateAndLoad) {
  TrackerParams p;
  EXPECT_TRUE(p.validate().ok());
  p.horizon = 0;
  EXPECT_NE(p.validate().error.find("horizon"), std::string::npos);
  TrackerParams loaded;
  EXPECT_TRUE(loadTrackerParams(defaultTrackerParamsFile(), &loaded).ok());
  EXPECT_EQ(loaded.samples, TrackerParams().samples);  // the file holds the defaults
  EXPECT_EQ(loaded.frequency_change_weight, TrackerParams().frequency_change_weight);
  EXPECT_EQ(loaded.goal_margin, TrackerParams().goal_margin);
  p = TrackerParams();
  p.frequency_change_weight = -0.1;
  EXPECT_NE(p.validate().error.find("frequency_change_weight"), std::string::npos);
  const std::string file = testing::TempDir() + "/tracker_bad.yaml";
  std::ofstream(file) << "horizon: 2\nsamples_per_stride: 3\n";
  const Status s = loadTrackerParams(file, &loaded);
  EXPECT_NE(s.error.find("unknown key 'samples_per_stride'"), std::string::npos) << s.error;
  std::ofstream(file) << "horizon: two\n";
  EXPECT_NE(loadTrackerParams(file, &loaded).error.find("'horizon' must be an integer"), std::string::npos);
}

}  // namespace
}  // namespace sbmpo_planner
