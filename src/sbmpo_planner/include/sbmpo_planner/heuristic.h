#pragma once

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
  GeodesicHeuristic(const GoalRegion& goal, double cost_per_metre, const std::vector<Box2>& walls);
  double costToGo(const State& s) const override;
  /// Shortest distance around the walls from (x, y) to the goal centre [m].
  double distanceToGoal(double x, double y) const;
  const std::vector<Box2>& walls() const { return walls_; }

 private:
  bool visible(double ax, double ay, double bx, double by) const;
  GoalRegion goal_;
  double w_;
  std::vector<Box2> walls_;
  std::vector<Eigen::Vector2d> corners_;
  std::vector<double> corner_distance_;  //!< around the walls to the goal centre [m]
};

}  // namespace sbmpo_planner
