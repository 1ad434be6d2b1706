// TurnBound: its closed form, and the planner's obstacle heuristic with it below the cost-to-go of
// an uninformed fine-grid search from starts facing every way, stride by stride consistent.
#include "sbmpo_planner/turn_bound.h"

#include <gtest/gtest.h>

#include <cmath>
#include <random>
#include <string>

#include "sbmpo_planner/distance_field.h"
#include "test_helpers.h"

namespace sbmpo_planner {
namespace {

using test::box;
using test::makeGrid;

TEST(TurnBound, StraightWithinTheOffsetAHalfTurnMoreBehind) {
  const TurnBound b{0.5, 0.1};  // 2 m radius
  EXPECT_DOUBLE_EQ(b.length(10.0, 0.0, 0.0, 0.5), 9.5);
  EXPECT_DOUBLE_EQ(b.length(10.0 * std::cos(0.09), 10.0 * std::sin(0.09), 0.0, 0.5), 9.5);  // within the offset
  // Behind: the turn first (pi - offset over the curvature, less the way it makes), then straight.
  const double behind = b.length(-10.0, 0.0, 0.0, 0.5);
  EXPECT_NEAR(behind, (M_PI - 0.1 - std::sin(M_PI - 0.1)) / 0.5 + 9.5, 1e-12);
  // Rises with the bearing, the same either way round, and heading changes enter like bearings.
  double last = 0.0;
  for (int k = 0; k <= 36; ++k) {
    const double a = M_PI * k / 36;
    const double l = b.length(10.0 * std::cos(a), 10.0 * std::sin(a), 0.0, 0.5);
    EXPECT_GE(l, last - 1e-12);
    EXPECT_NEAR(l, b.length(10.0 * std::cos(a), -10.0 * std::sin(a), 0.0, 0.5), 1e-9);
    EXPECT_NEAR(l, b.length(10.0, 0.0, -a, 0.5), 1e-9);
    last = l;
  }
  // A goal beside the robot, inside its turning circle: still turning when it is reached.
  EXPECT_GT(b.length(0.0, 1.5, 0.0, 0.5), 1.0);
  EXPECT_EQ(b.length(0.2, 0.1, 2.0, 0.5), 0.0);                     // inside the disc
  EXPECT_DOUBLE_EQ(TurnBound().length(-10.0, 0.0, 0.0, 0.5), 9.5);  // no bound: the straight line
}

TEST(TurnBound, CountsTheTurnBeyondTheConfiguredBearing) {
  const OccupancyGrid open = makeGrid(0.0, 16.0, 0.0, 10.0, 0.05);
  const GoalRegion goal{12.0, 5.0, 0.4};
  PlannerParams p;
  EXPECT_EQ(p.turn_bound_bearing, 0.0);  // by default the whole turn: the chords' own offset
  auto whole = test::makePlanner(p);
  whole->setMap(open);
  ASSERT_TRUE(whole->solve({3.0, 5.0, 3.0}, goal).found());
  const TurnBound b = whole->stats().turn_bound;
  EXPECT_GT(b.curvature, 0.0);
  EXPECT_LT(b.offset, 0.3);
  p.turn_bound_bearing = M_PI / 4;
  auto looser = test::makePlanner(p);
  looser->setMap(open);
  ASSERT_TRUE(looser->solve({3.0, 5.0, 3.0}, goal).found());
  EXPECT_EQ(looser->stats().turn_bound.curvature, b.curvature);
  EXPECT_EQ(looser->stats().turn_bound.offset, M_PI / 4);
  // Looser: below the whole turn's bound, the straight line within pi / 4 of the goal.
  for (const double yaw : {0.5, 1.0, 2.0, 3.0}) {
    const TurnBound& l = looser->stats().turn_bound;
    EXPECT_LE(l.length(9.0, 0.0, yaw, 0.4), b.length(9.0, 0.0, yaw, 0.4));
    if (yaw < M_PI / 4) EXPECT_EQ(l.length(9.0, 0.0, yaw, 0.4), 8.6);
  }
  p.turn_bound_bearing = 4.0;  // none
  auto none = test::makePlanner(p);
  none->setMap(open);
  ASSERT_TRUE(none->solve({3.0, 5.0, 3.0}, goal).found());
  EXPECT_EQ(none->stats().turn_bound.curvature, 0.0);
}

TEST(TurnBound, ObstacleHeuristicWithItStaysBelowTheCostToGoFromEveryHeading) {
  const OccupancyGrid open = makeGrid(0.0, 16.0, 0.0, 10.0, 0.05);
  const OccupancyGrid walled = makeGrid(0.0, 16.0, 0.0, 10.0, 0.05, {box(8.0, 3.0, 0.3, 6.0)});
  const GoalRegion goal{12.0, 5.0, 0.4};
  std::mt19937_64 rng(23);
  std::uniform_real_distribution<double> ux(2.0, 7.0), uy(2.0, 8.0), uth(-M_PI, M_PI);
  int tested = 0, raised = 0;
  for (const OccupancyGrid* grid : {&open, &walled}) {
    for (const std::string cost : {"energy", "distance"}) {
      PlannerParams p;
      p.cost = test::parsed(cost, parseCostKind);
      auto informed = test::makePlanner(p);
      informed->setMap(*grid);
      PlannerParams ref = p;
      ref.heuristic = HeuristicKind::kNone;
      ref.xy_resolution = 0.1;
      ref.heading_cells = 128;
      ref.max_expansions = 2000000;
      ref.time_limit = 60.0;
      auto reference = test::makePlanner(ref);
      reference->setMap(*grid);
      DistanceField field;
      field.setMap(informed->collisionChecker(), p.heuristic_resolution);
      field.compute(goal);
      for (int i = 0; i < 6; ++i) {
        const Pose2D s{ux(rng), uy(rng), uth(rng)};
        const Plan truth = reference->solve(s, goal);
        if (truth.status != PlanStatus::kExact) continue;
        const Plan plan = informed->solve(s, goal);
        ASSERT_GT(informed->stats().turn_bound.curvature, 0.0);
        const double w = informed->stats().heuristic_cost_per_metre;
        const ObstacleHeuristic h(goal, w, &field, nullptr, informed->stats().turn_bound);
        const ObstacleHeuristic straight(goal, w, &field);
        EXPECT_LE(h.costToGo(s), truth.cost) << cost << " from " << s.x << ", " << s.y << ", " << s.yaw;
        raised += h.costToGo(s) > straight.costToGo(s) * 1.05;
        ++tested;
        if (!plan.found()) continue;
        // Stride by stride: h falls by at most the stride's cost, plus the wavefront's step between
        // cells where it is the larger bound (distance_field.h; measured up to 0.016 m here).
        Pose2D from = s;
        for (const PlannedStride& st : plan.strides) {
          EXPECT_LE(h.costToGo(from) - h.costToGo(st.end), st.cost + w * 0.4 * p.heuristic_resolution);
          const TurnBound& turn = informed->stats().turn_bound;  // and the turn bound on its own, exactly
          EXPECT_LE(w * (turn.length(goal.x - from.x, goal.y - from.y, from.yaw, goal.tolerance) -
                         turn.length(goal.x - st.end.x, goal.y - st.end.y, st.end.yaw, goal.tolerance)),
                    st.cost * (1.0 + 1e-12));
          from = st.end;
        }
      }
    }
  }
  EXPECT_GE(tested, 16);
  EXPECT_GE(raised, tested / 4);  // starts facing away from the goal
}

}  // namespace
}  // namespace sbmpo_planner
