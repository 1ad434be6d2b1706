#pragma once

#include <cstdint>
#include <vector>

#include "sbmpo_planner/collision.h"
#include "sbmpo_planner/cost.h"

namespace sbmpo_planner {

/// Large axis-aligned rectangles that lie inside the region where the footprint's centre can never
/// be: cells blocked for every heading, shrunk by half a cell (the farthest a centre path can
/// stray from its checked poses, CollisionChecker::positionStep() / 2). Found greedily, largest area
/// first (each one grown back over the whole region so that neighbours overlap without seams);
/// only rectangles with a side of at least @p min_length [m] and a thickness of at least a quarter
/// of it are kept, at most @p max_count (duplicates dropped).
std::vector<Box2> extractWalls(const CollisionChecker& checker, double min_length, int max_count);

/// What a point target sees among open axis-aligned rectangles (walls), in O(log n) a query. The
/// directions from the target are cut into sectors at every wall corner and at every crossing of
/// two walls' sides; within a sector a ray from the target first enters the same wall through the
/// same side (or none), so a point is hidden exactly when it lies strictly beyond that side's line.
/// Agrees with a segment test against the open rectangles except for points whose direction from
/// the target runs through a sector boundary (a corner or a crossing), where the segment grazes it.
class VisibilityFan {
 public:
  VisibilityFan(double tx, double ty, const std::vector<Box2>& walls);
  /// The segment from the target to (x, y) stays out of every wall's interior.
  bool sees(double x, double y) const;
  /// 1: sees() holds for every point of the closed square [x0, x1] x [y0, y1]; 0: for none; -1:
  /// either way (or the target lies in the square).
  int squareVisibility(double x0, double y0, double x1, double y1) const;

 private:
  struct Sector {
    double start;  //!< pseudo-angle where the sector begins, in [0, 4)
    double at;     //!< the blocking side's line: x = at (axis 0) or y = at (axis 1)
    int axis;      //!< 0, 1; 2: the ray enters a wall at the target; -1: it meets none
  };
  /// The sector of pseudo-angle @p p (below the first start: the last one, which wraps around).
  std::size_t sectorOf(double p) const;
  /// sees() for a point of sector @p k.
  bool seesIn(const Sector& k, double x, double y) const;
  double tx_, ty_;
  std::vector<Sector> sectors_;  //!< ascending in start
};

/// The walls of @p candidates that the way from (x, y) to the goal centre runs into: first those
/// the straight line crosses, then, while the shortest path around the walls taken so far
/// (GeodesicHeuristic::pathToGoal()) crosses the interior of others, those too; in the order of
/// @p candidates. The geodesic heuristic is a lower bound with any subset of the walls; a wall
/// beside the way only raises it behind that wall, where each query then pays for the wall's
/// corners (PlannerParams::wall_selection, docs/planner.md).
std::vector<Box2> wallsOnTheWay(const GoalRegion& goal, double x, double y, const std::vector<Box2>& candidates);

/// Obstacle-aware version of GoalRegionHeuristic: (shortest distance from the state to the goal
/// centre around the walls, minus the goal radius) x cost_per_metre.
///
/// Admissible: the trunk centre of every stride the planner accepts stays outside the walls, so a
/// path into the goal disc is at least as long as the shortest path around the walls to the disc,
/// which is the distance to the centre minus the radius (walls meeting the disc are dropped so that
/// the last straight piece into the centre stays free). Ignoring obstacles only shortens paths, so
/// using a few large rectangles keeps it a lower bound. Consistent: the distance around the walls
/// changes by at most the length of a stride's path between its ends. Never below the Euclidean
/// heuristic. Distances from the goal to the walls' corners come from a visibility graph built in
/// the constructor; a query tests the visibility of the goal and of each corner.
class GeodesicHeuristic : public Heuristic {
 public:
  /// @p region: where queries will come from (the map); empty: no cell cache (every query exact).
  GeodesicHeuristic(const GoalRegion& goal, double cost_per_metre, const std::vector<Box2>& walls,
                    const Box2& region = Box2());
  double costToGo(const Pose2D& s) const override;
  /// Shortest distance around the walls from (x, y) to the goal centre [m]. Bit for bit
  /// distanceToGoalExact(): a query in a cell of the cache whose visibility is certified (below)
  /// only skips the visibility tests.
  double distanceToGoal(double x, double y) const;
  /// The same by visibility tests alone (the goal, then the corners in order of their bound).
  double distanceToGoalExact(double x, double y) const;
  const std::vector<Box2>& walls() const { return walls_; }
  /// The shortest path around the walls from (x, y) to the goal centre: its vertices from (x, y) to
  /// the centre, through the wall corners it turns at (just the two ends when the centre is in sight).
  std::vector<Eigen::Vector2d> pathToGoal(double x, double y) const;
  /// Cells of the cache (its 0.25 m cells) classified so far, and how many of them were certified.
  std::size_t cellsClassified() const { return classified_; }
  std::size_t cellsCertified() const { return certified_; }
  /// Quarters of uncertified cells classified so far (at every level), and how many were certified.
  std::size_t quartersClassified() const { return quarters_classified_; }
  std::size_t quartersCertified() const { return quarters_certified_; }
  static constexpr double kCacheCell = 0.25;  //!< [m] side of a cache cell
  static constexpr int kSplitLevels = 2;      //!< an uncertified cell is split in quarters this deep

 private:
  /// Segment test against the open walls (the visibility graph's edges).
  bool visible(double ax, double ay, double bx, double by) const;
  // Cell cache: for a square cell Q, each target's fan says whether the target is visible from
  // every point of Q, from none, or neither (VisibilityFan::squareVisibility(), the same test as the
  // exact query's, so a certified answer is the exact one). A cell where the goal is visible from
  // every point answers "direct"; one where it is visible from none and every corner is one or the
  // other answers min over the visible corners of (corner distance + distance to the corner), the
  // value the exact query returns; any other cell, and any query outside the region, runs the
  // exact query.
  enum class CellKind : std::uint8_t { kUnknown, kDirect, kCorners, kExact };
  struct CellClass {
    CellKind kind = CellKind::kUnknown;
    std::uint16_t visible_corners = 0;  //!< bit i: corner i visible from the whole cell
    std::int32_t quarters = -1;         //!< an uncertified cell's four quarters in quarters_ (-1: none yet)
  };
  /// Classifies the square [x0, x0 + size] x [y0, y0 + size] into @p c.
  void classifySquare(double x0, double y0, double size, CellClass* c) const;
  GoalRegion goal_;
  double w_;
  std::vector<Box2> walls_;
  std::vector<Eigen::Vector2d> corners_;
  std::vector<double> corner_distance_;  //!< around the walls to the goal centre [m]
  std::vector<VisibilityFan> fans_;      //!< [0]: the goal centre's, [1 + i]: corners_[i]'s
  double cache_x0_ = 0.0, cache_y0_ = 0.0;
  int cache_nx_ = 0, cache_ny_ = 0;
  mutable std::vector<CellClass> cells_;
  mutable std::vector<CellClass> quarters_;  //!< quarters of uncertified cells, four at a time (x, then y)
  mutable std::size_t classified_ = 0, certified_ = 0, quarters_classified_ = 0, quarters_certified_ = 0;
};

}  // namespace sbmpo_planner
