// The search's heuristic and the walls the geodesic one goes around.
#include "planner_impl.h"

namespace sbmpo_planner {

void Planner::Impl::makeHeuristic(double cost_per_metre) {
  search_candidates = walls;
  self.stats_.heuristic_walls = 0;
  euclid =
      std::make_unique<GoalRegionHeuristic>(goal, params().heuristic == HeuristicKind::kNone ? 0.0 : cost_per_metre);
  if (params().heuristic == HeuristicKind::kNone) {
    heuristic = std::make_unique<ZeroHeuristic>();
  } else if (params().heuristic == HeuristicKind::kGeodesic) {
    const std::vector<Box2> around =
        params().wall_selection == WallSelection::kAll ? walls : wallsOnTheWay(goal, start.x, start.y, walls);
    auto geodesic = std::make_unique<GeodesicHeuristic>(goal, cost_per_metre, around, gridBounds(checker.grid()));
    self.stats_.heuristic_walls = geodesic->walls().size();
    heuristic = std::move(geodesic);
  } else {
    heuristic = std::make_unique<GoalRegionHeuristic>(goal, cost_per_metre);
  }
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
  if (params().heuristic == HeuristicKind::kGeodesic)
    walls = extractWalls(checker, params().wall_min_length, params().max_walls);
}

}  // namespace sbmpo_planner
