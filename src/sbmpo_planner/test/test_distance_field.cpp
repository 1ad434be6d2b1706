// DistanceField against exact shortest paths (visibility graphs over the blocked cells' corners) on
// small random maps, and the planner's obstacle heuristic against the cost-to-go.
#include "sbmpo_planner/distance_field.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <limits>
#include <queue>
#include <random>
#include <vector>

#include "test_helpers.h"

namespace sbmpo_planner {
namespace {

using test::box;
using test::makeGrid;

constexpr double kInf = std::numeric_limits<double>::infinity();

/// Blocked unit cells of a small map, with exact shortest paths for a point that may not enter
/// the interior of their union (it may graze corners).
struct CellMap {
  int nx, ny;
  std::vector<std::uint8_t> blocked;
  bool at(int i, int j) const { return i < 0 || j < 0 || i >= nx || j >= ny || blocked[j * nx + i] != 0; }

  /// The segment a-b meets the interior of the union of blocked cells.
  bool crosses(double ax, double ay, double bx, double by) const {
    for (int j = -1; j <= ny; ++j) {  // the ring outside the map counts as blocked cells
      for (int i = -1; i <= nx; ++i) {
        if (!at(i, j)) continue;
        // Open square (i, i+1) x (j, j+1) against the segment (Liang-Barsky, strict).
        double t0 = 0.0, t1 = 1.0;
        const double dx = bx - ax, dy = by - ay;
        auto clip = [&](double p, double q) {  // p t < q
          if (p == 0.0) return q > 0.0;
          const double t = q / p;
          if (p < 0.0)
            t0 = std::max(t0, t);
          else
            t1 = std::min(t1, t);
          return true;
        };
        if (clip(-dx, ax - i) && clip(dx, i + 1 - ax) && clip(-dy, ay - j) && clip(dy, j + 1 - ay) && t0 < t1) {
          return true;
        }
        // Along an edge shared with a blocked neighbour (inside the union, not inside either cell).
        if (ax == bx && (ax == i + 1) && at(i + 1, j) &&
            std::max(std::min(ay, by), double(j)) < std::min(std::max(ay, by), double(j + 1)))
          return true;
        if (ay == by && (ay == j + 1) && at(i, j + 1) &&
            std::max(std::min(ax, bx), double(i)) < std::min(std::max(ax, bx), double(i + 1)))
          return true;
      }
    }
    return false;
  }

  /// Exact shortest distance from each blocked-cell corner to the disc (centre gx, gy, radius r,
  /// which must lie in free cells); [n] is the corner list.
  std::vector<double> cornerDistances(const std::vector<std::array<double, 2>>& corners, double gx, double gy,
                                      double r) const {
    const std::size_t n = corners.size();
    std::vector<double> d(n, kInf);
    using Item = std::pair<double, std::size_t>;
    std::priority_queue<Item, std::vector<Item>, std::greater<Item>> q;
    for (std::size_t k = 0; k < n; ++k) {
      const double dist = std::hypot(corners[k][0] - gx, corners[k][1] - gy);
      if (dist <= r) {
        d[k] = 0.0;
      } else {
        const double qx = gx + r * (corners[k][0] - gx) / dist, qy = gy + r * (corners[k][1] - gy) / dist;
        if (!crosses(corners[k][0], corners[k][1], qx, qy)) d[k] = dist - r;
      }
      if (std::isfinite(d[k])) q.push({d[k], k});
    }
    while (!q.empty()) {
      const auto [dk, k] = q.top();
      q.pop();
      if (dk > d[k]) continue;
      for (std::size_t m = 0; m < n; ++m) {
        const double nd = dk + std::hypot(corners[k][0] - corners[m][0], corners[k][1] - corners[m][1]);
        if (nd < d[m] && !crosses(corners[k][0], corners[k][1], corners[m][0], corners[m][1])) {
          d[m] = nd;
          q.push({nd, m});
        }
      }
    }
    return d;
  }
};

TEST(DistanceField, NeverExceedsTheExactShortestPathAroundTheBlockedCells) {
  std::mt19937_64 rng(5);
  int compared = 0, behind = 0, raised = 0;
  double share = 0.0;
  for (int map = 0; map < 16; ++map) {
    // Random bars of blocked cells; the goal disc in free cells.
    CellMap m{80, 48, {}};  // cells of a planner's wavefront (0.2 m): 16 m x 9.6 m
    m.blocked.assign(m.nx * m.ny, 0);
    std::uniform_int_distribution<int> ui(0, m.nx - 1), uj(0, m.ny - 1), len(8, 28), thick(1, 4);
    std::bernoulli_distribution vertical(0.5);
    for (int b = 0; b < 7; ++b) {
      const int i0 = ui(rng), j0 = uj(rng), l = len(rng), t = thick(rng);
      const bool v = vertical(rng);
      for (int a = 0; a < l; ++a)
        for (int c = 0; c < t; ++c) {
          const int i = v ? i0 + c : i0 + a, j = v ? j0 + a : j0 + c;
          if (i < m.nx && j < m.ny) m.blocked[j * m.nx + i] = 1;
        }
    }
    const double gx = 69.5, gy = 24.2, r = 2.0;
    for (int j = 21; j <= 27; ++j)
      for (int i = 66; i <= 73; ++i) m.blocked[j * m.nx + i] = 0;
    // Shortest paths bend only at corners with one blocked cell of four, or two diagonal ones.
    std::vector<std::array<double, 2>> corners;
    for (int j = 0; j <= m.ny; ++j) {
      for (int i = 0; i <= m.nx; ++i) {
        const int sw = m.at(i - 1, j - 1), se = m.at(i, j - 1), nw = m.at(i - 1, j), ne = m.at(i, j);
        if (sw + se + nw + ne == 1 || (sw + se + nw + ne == 2 && sw == ne)) corners.push_back({double(i), double(j)});
      }
    }
    const std::vector<double> cd = m.cornerDistances(corners, gx, gy, r);
    DistanceField field;
    field.setCells(0.0, 0.0, 1.0, m.nx, m.ny, m.blocked);
    field.compute(GoalRegion{gx, gy, r});
    std::uniform_real_distribution<double> ux(0.0, m.nx), uy(0.0, m.ny);
    for (int k = 0; k < 60; ++k) {
      const double px = ux(rng), py = uy(rng);
      if (m.at(static_cast<int>(px), static_cast<int>(py))) continue;
      double exact = kInf;
      const double dg = std::hypot(px - gx, py - gy);
      if (dg <= r || !m.crosses(px, py, gx + r * (px - gx) / dg, gy + r * (py - gy) / dg))
        exact = std::max(0.0, dg - r);
      for (std::size_t c = 0; c < corners.size(); ++c) {
        if (!std::isfinite(cd[c])) continue;
        const double via = std::hypot(px - corners[c][0], py - corners[c][1]) + cd[c];
        if (via < exact && !m.crosses(px, py, corners[c][0], corners[c][1])) exact = via;
      }
      const double bound = field.lowerBound(px, py);
      if (!std::isfinite(exact)) {
        EXPECT_EQ(bound, DistanceField::kUnreachable) << "map " << map << " at " << px << ", " << py;
        continue;
      }
      ASSERT_LE(bound, exact + 1e-9) << "map " << map << " at " << px << ", " << py;
      ++compared;
      if (exact > 1.1 * (dg - r) + 5.0) {  // well behind obstacles: the bound sees them
        ++behind;
        raised += bound > dg - r;
        share += bound / exact;
      }
    }
  }
  EXPECT_GT(compared, 500);
  ASSERT_GT(behind, 20);
  EXPECT_GT(raised, 0.9 * behind);
  EXPECT_GT(share / behind, 0.85);
}

TEST(DistanceField, ChangesInsideACellByAtMostTheDistanceMoved) {
  DistanceField field;
  std::vector<std::uint8_t> blocked(20 * 20, 0);
  for (int j = 0; j < 16; ++j) blocked[j * 20 + 10] = 1;  // a wall with a way round at the top
  field.setCells(-1.0, -2.0, 0.5, 20, 20, blocked);
  field.compute(GoalRegion{8.0, 1.0, 0.5});
  std::mt19937_64 rng(9);
  std::uniform_real_distribution<double> u(0.0, 1.0);
  for (int k = 0; k < 2000; ++k) {
    const int i = static_cast<int>(u(rng) * 20), j = static_cast<int>(u(rng) * 20);
    if (field.blocked(i, j)) continue;
    const double ax = -1.0 + 0.5 * (i + u(rng)), ay = -2.0 + 0.5 * (j + u(rng));
    const double bx = -1.0 + 0.5 * (i + u(rng)), by = -2.0 + 0.5 * (j + u(rng));
    EXPECT_LE(std::abs(field.lowerBound(ax, ay) - field.lowerBound(bx, by)), std::hypot(ax - bx, ay - by) + 1e-12);
  }
}

TEST(DistanceField, EnclosedPointsAreUnreachable) {
  DistanceField field;
  std::vector<std::uint8_t> blocked(16 * 16, 0);
  for (int k = 2; k <= 6; ++k)
    blocked[2 * 16 + k] = blocked[6 * 16 + k] = blocked[k * 16 + 2] = blocked[k * 16 + 6] = 1;
  field.setCells(0.0, 0.0, 1.0, 16, 16, blocked);
  field.compute(GoalRegion{13.5, 13.5, 0.5});
  EXPECT_EQ(field.lowerBound(4.5, 4.5), DistanceField::kUnreachable);
  EXPECT_LT(field.lowerBound(0.5, 0.5), 18.0);
  EXPECT_EQ(field.lowerBound(-1.0, 4.0), 0.0);  // outside: no information
}

TEST(DistanceField, BlocksOnlyCellsNoTrunkCentreCanReach) {
  const OccupancyGrid grid = makeGrid(0.0, 10.0, 0.0, 6.0, 0.05, {box(5.0, 2.0, 0.3, 4.0), box(2.0, 4.5, 1.5, 0.1)});
  CollisionChecker checker;
  ASSERT_TRUE(checker.setMap(grid).ok());
  DistanceField field;
  field.setMap(checker, 0.2);
  EXPECT_DOUBLE_EQ(field.cellSize(), 0.2);
  int blocked_inside = 0;
  for (int j = 0; j < field.height(); ++j) {
    for (int i = 0; i < field.width(); ++i) {
      if (!field.blocked(i, j)) continue;
      // The cell grown by half a map cell (positionStep() / 2) holds no free pose.
      for (double x = i * 0.2 - 0.025; x <= (i + 1) * 0.2 + 0.025 + 1e-9; x += 0.0125)
        for (double y = j * 0.2 - 0.025; y <= (j + 1) * 0.2 + 0.025 + 1e-9; y += 0.0125)
          ASSERT_TRUE(checker.blockedForAllHeadings(x, y)) << x << ", " << y;
      const double cx = (i + 0.5) * 0.2, cy = (j + 0.5) * 0.2;
      if (cx > 0.6 && cx < 9.4 && cy > 0.6 && cy < 5.4) ++blocked_inside;
    }
  }
  EXPECT_GT(blocked_inside, 40);  // both obstacles, not just the map's edge
}

// ---- the planner's obstacle heuristic ----

PlannerParams obstacleParams(const std::string& cost) {
  PlannerParams p;
  p.cost = test::parsed(cost, parseCostKind);
  p.heuristic = HeuristicKind::kObstacle;
  return p;
}

TEST(ObstacleHeuristic, StaysBelowTheCostToGoAndAboveTheStraightLine) {
  // A 4 m wall with a gap at its upper end, a box beside the way; the goal behind the wall.
  const OccupancyGrid grid = makeGrid(0.0, 12.0, 0.0, 6.0, 0.05, {box(6.0, 2.0, 0.3, 4.0), box(3.0, 4.8, 0.8, 0.8)});
  const GoalRegion goal{10.5, 2.0, 0.4};
  std::mt19937_64 rng(31);
  std::uniform_real_distribution<double> ux(1.0, 5.0), uy(0.8, 5.2), uth(-M_PI, M_PI);
  for (const std::string cost : {"energy", "distance"}) {
    PlannerParams p = obstacleParams(cost);
    auto informed = test::makePlanner(p);
    informed->setMap(grid);
    PlannerParams ref = p;
    ref.heuristic = HeuristicKind::kNone;
    ref.xy_resolution = 0.1;
    ref.heading_cells = 64;
    auto reference = test::makePlanner(ref);
    reference->setMap(grid);
    DistanceField field;
    field.setMap(informed->collisionChecker(), p.heuristic_resolution);
    field.compute(goal);
    int tested = 0;
    for (int i = 0; i < 30 && tested < 5; ++i) {
      const Pose2D s{ux(rng), uy(rng), uth(rng)};
      const Plan truth = reference->solve(s, goal);
      if (truth.status != PlanStatus::kExact) continue;
      const Plan plan = informed->solve(s, goal);
      const double w = informed->stats().heuristic_cost_per_metre;
      const ObstacleHeuristic h(goal, w, &field);
      const GoalRegionHeuristic euclid(goal, w);
      EXPECT_LE(h.costToGo(s), truth.cost) << cost;
      EXPECT_GE(h.costToGo(s), euclid.costToGo(s));
      if (s.y < 2.5) {  // the wall well in the way
        EXPECT_GT(h.costToGo(s), euclid.costToGo(s)) << cost;
      }
      ASSERT_TRUE(plan.found()) << plan.message;
      EXPECT_LE(plan.cost, truth.cost * 1.05) << cost;
      ++tested;
    }
    EXPECT_GE(tested, 3);
  }
}

TEST(ObstacleHeuristic, WavefrontIsReusedForTheSameGoalAndMap) {
  const OccupancyGrid grid = makeGrid(0.0, 12.0, 0.0, 6.0, 0.05, {box(6.0, 2.0, 0.3, 4.0)});
  auto planner = test::makePlanner(obstacleParams("energy"));
  planner->setMap(grid);
  const GoalRegion goal{10.5, 2.0, 0.4};
  ASSERT_TRUE(planner->solve({1.0, 1.0, 0.0}, goal).found());
  EXPECT_GT(planner->stats().heuristic_corners, 0u);
  const Plan again = planner->solve({1.5, 2.0, 0.5}, goal);
  ASSERT_TRUE(again.found());
  EXPECT_EQ(planner->stats().heuristic_corners, 0u);  // same goal, same cells
  ASSERT_TRUE(planner->solve({1.5, 2.0, 0.5}, GoalRegion{10.5, 4.0, 0.4}).found());
  EXPECT_GT(planner->stats().heuristic_corners, 0u);
}

TEST(ObstacleHeuristic, AnEnclosedGoalIsNoPathWithoutASearch) {
  const OccupancyGrid grid =
      makeGrid(0.0, 12.0, 0.0, 8.0, 0.05,
               {box(9.0, 2.0, 3.0, 0.2), box(9.0, 6.0, 3.0, 0.2), box(7.6, 4.0, 0.2, 4.2), box(10.4, 4.0, 0.2, 4.2)});
  auto planner = test::makePlanner(obstacleParams("distance"));
  planner->setMap(grid);
  const Plan plan = planner->solve({2.0, 4.0, 0.0}, GoalRegion{9.0, 4.0, 0.4});
  EXPECT_EQ(plan.status, PlanStatus::kNoPath);
  EXPECT_EQ(plan.expansions, 0u);
  EXPECT_NE(plan.message.find("enclose"), std::string::npos) << plan.message;
}

TEST(ObstacleHeuristic, AddedObstaclesAreRepairedFreedCellsMeanAFreshSearch) {
  const OccupancyGrid before = makeGrid(0.0, 12.0, 0.0, 6.0, 0.05, {box(6.0, 2.0, 0.3, 4.0)});
  const OccupancyGrid after = makeGrid(0.0, 12.0, 0.0, 6.0, 0.05, {box(6.0, 2.0, 0.3, 4.0), box(8.5, 4.3, 1.0, 1.0)});
  const Pose2D start{1.0, 1.0, 0.0};
  const GoalRegion goal{10.5, 2.0, 0.4};
  for (const std::string cost : {"energy", "distance"}) {
    auto planner = test::makePlanner(obstacleParams(cost));
    planner->setMap(before);
    const Plan original = planner->solve(start, goal);
    ASSERT_TRUE(original.found()) << original.message;
    // Only added: the wavefront stays a lower bound, and the search is repaired.
    ASSERT_TRUE(planner->updateMap(after).ok());
    const Plan repaired = planner->replan();
    ASSERT_EQ(repaired.status, PlanStatus::kExact) << repaired.message;
    EXPECT_EQ(repaired.message.find("from scratch"), std::string::npos) << repaired.message;
    EXPECT_FALSE(test::planCollides(repaired, planner->model(), after, planner->params().footprint));
    EXPECT_TRUE(planner->checkInvariants().ok()) << planner->checkInvariants().error;
    const Plan solved = planner->solve(start, goal);  // the same wavefront: the same graph
    EXPECT_NEAR(repaired.cost, solved.cost, 1e-9 * solved.cost) << cost;
    EXPECT_LT(repaired.expansions, solved.expansions) << cost;
    // Back to the first map: the wavefront is still the one over its cells, so nothing was freed.
    ASSERT_TRUE(planner->updateMap(before).ok());
    EXPECT_EQ(planner->replan().message.find("from scratch"), std::string::npos);
    // Freed cells: a wavefront over the map with the box may overestimate there, so the search
    // starts again.
    auto boxed = test::makePlanner(obstacleParams(cost));
    boxed->setMap(after);
    ASSERT_TRUE(boxed->solve(start, goal).found());
    ASSERT_TRUE(boxed->updateMap(before).ok());
    const Plan back = boxed->replan();
    EXPECT_NE(back.message.find("freed cells"), std::string::npos) << back.message;
    auto fresh = test::makePlanner(obstacleParams(cost));
    fresh->setMap(before);
    EXPECT_EQ(back.cost, fresh->solve(start, goal).cost) << cost;
  }
}

}  // namespace
}  // namespace sbmpo_planner
