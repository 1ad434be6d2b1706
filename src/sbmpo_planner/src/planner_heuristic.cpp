// The search's heuristic: the walls the geodesic one goes around, the obstacle one's wavefront.
#include "planner_impl.h"

namespace sbmpo_planner {

void Planner::Impl::makeHeuristic(double cost_per_metre) {
  search_candidates = walls;
  self.stats_.heuristic_walls = 0;
  const HeuristicKind kind = params().heuristic;
  euclid = std::make_unique<GoalRegionHeuristic>(goal, kind == HeuristicKind::kNone ? 0.0 : cost_per_metre);
  if (kind == HeuristicKind::kNone) {
    heuristic = std::make_unique<ZeroHeuristic>();
    return;
  }
  if (kind == HeuristicKind::kEuclidean) {
    heuristic = std::make_unique<GoalRegionHeuristic>(goal, cost_per_metre);
    return;
  }
  const std::vector<Box2> around =
      params().wall_selection == WallSelection::kAll ? walls : wallsOnTheWay(goal, start.x, start.y, walls);
  self.stats_.heuristic_walls = around.size();
  if (kind == HeuristicKind::kGeodesic) {
    heuristic = std::make_unique<GeodesicHeuristic>(goal, cost_per_metre, around, gridBounds(checker.grid()));
    return;
  }
  const bool same_goal = field_goal.x == goal.x && field_goal.y == goal.y && field_goal.tolerance == goal.tolerance;
  if (!field_current || !same_goal) {
    if (next_pending) field = std::move(next_field);
    next_pending = false;
    field.compute(goal);
    field_current = true;
    field_goal = goal;
    self.stats_.heuristic_corners = field.reached();
  }
  // Without walls the geodesic distance is the straight one, which ObstacleHeuristic takes itself.
  std::unique_ptr<GeodesicHeuristic> geodesic;
  if (!around.empty())
    geodesic = std::make_unique<GeodesicHeuristic>(goal, cost_per_metre, around, gridBounds(checker.grid()));
  // A larger offset is a looser relaxation: still a consistent lower bound, and no arc cosine for
  // the states heading within it of their goal.
  TurnBound turn = turnBound();
  turn.offset = std::max(turn.offset, params().turn_bound_bearing);
  if (turn.offset < M_PI) self.stats_.turn_bound = turn;
  heuristic =
      std::make_unique<ObstacleHeuristic>(goal, cost_per_metre, &field, std::move(geodesic), self.stats_.turn_bound);
}

/// The map's walls are the ones the search's heuristic chose its walls from (the choice depends
/// on them, the start and the goal only).
bool Planner::Impl::searchWallsCurrent() const {
  if (walls.size() != search_candidates.size()) return false;
  for (std::size_t i = 0; i < walls.size(); ++i) {
    const Box2& a = walls[i];
    const Box2& b = search_candidates[i];
    if (a.x_min != b.x_min || a.y_min != b.y_min || a.x_max != b.x_max || a.y_max != b.y_max) return false;
  }
  return true;
}

void Planner::Impl::updateWalls() {
  walls.clear();
  if (params().heuristic == HeuristicKind::kGeodesic || params().heuristic == HeuristicKind::kObstacle)
    walls = extractWalls(checker, params().wall_min_length, params().max_walls);
}

}  // namespace sbmpo_planner
