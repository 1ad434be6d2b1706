// Whether a request's start and goal can be planned for on the current map.
#include <cmath>
#include <string>

#include "planner_impl.h"

namespace sbmpo_planner {

bool Planner::Impl::validStart(const Pose2D& s, std::string* why) const {
  const OccupancyGrid& g = checker.grid();
  if (!std::isfinite(s.x) || !std::isfinite(s.y) || !std::isfinite(s.yaw))
    return *why = "start pose is not finite", false;
  int ix, iy;
  g.worldToCell(s.x, s.y, &ix, &iy);
  if (!g.cellInMap(ix, iy)) return *why = "start lies outside the map", false;
  if (g.at(ix, iy) != 0) return *why = "start lies inside an obstacle", false;
  if (checker.blocked(s.x, s.y, s.yaw))
    return *why = "the footprint at the start touches an obstacle or leaves the map", false;
  return true;
}

bool Planner::Impl::validGoal(const GoalRegion& goal_region, std::string* why) const {
  const OccupancyGrid& g = checker.grid();
  if (!std::isfinite(goal_region.x) || !std::isfinite(goal_region.y)) return *why = "goal is not finite", false;
  if (!(std::isfinite(goal_region.tolerance) && goal_region.tolerance > 0.0))
    return *why = "goal tolerance must be positive", false;
  int ix, iy;
  g.worldToCell(goal_region.x, goal_region.y, &ix, &iy);
  if (!g.cellInMap(ix, iy)) return *why = "goal lies outside the map", false;
  if (g.at(ix, iy) != 0) return *why = "goal lies inside an obstacle", false;
  // Some pose with its centre in the disc must be free for at least one heading.
  const int r = static_cast<int>(std::ceil(goal_region.tolerance / g.resolution));
  for (int jy = iy - r; jy <= iy + r; ++jy) {
    for (int jx = ix - r; jx <= ix + r; ++jx) {
      const double cx = g.origin_x + (jx + 0.5) * g.resolution, cy = g.origin_y + (jy + 0.5) * g.resolution;
      if (goal_region.contains(cx, cy) && checker.cellMask(jx, jy) != ~std::uint64_t{0}) return true;
    }
  }
  *why = "no pose in the goal region is collision-free for the footprint";
  return false;
}

}  // namespace sbmpo_planner
