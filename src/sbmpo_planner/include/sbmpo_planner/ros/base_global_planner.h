#pragma once

#include <geometry_msgs/PoseStamped.h>

#include <memory>
#include <string>
#include <vector>

#include "sbmpo_planner/costmap.h"

namespace sbmpo_planner {

/// A global planner with nav_core::BaseGlobalPlanner's shape, over our own Costmap type
/// (nav_core and costmap_2d are not packaged on Debian). Implementations are pluginlib plugins of
/// base class "sbmpo_planner::BaseGlobalPlanner" and need a default constructor.
class BaseGlobalPlanner {
 public:
  virtual ~BaseGlobalPlanner() = default;

  /// @param name the plugin's name; parameters are read from "~/<name>" (like nav_core plugins)
  /// @param costmap the map to plan on, shared with its owner (who updates it)
  virtual void initialize(std::string name, std::shared_ptr<const Costmap> costmap) = 0;

  /// Plans from @p start to @p goal (poses in the costmap's frame); @p plan receives the start and
  /// the pose after every step. Returns true when a plan was found (nav_core's contract); why it
  /// failed is available from the implementation.
  virtual bool makePlan(const geometry_msgs::PoseStamped& start, const geometry_msgs::PoseStamped& goal,
                        std::vector<geometry_msgs::PoseStamped>& plan) = 0;

  /// Same, also returning the plan's cost (0 when not overridden, as in nav_core).
  virtual bool makePlan(const geometry_msgs::PoseStamped& start, const geometry_msgs::PoseStamped& goal,
                        std::vector<geometry_msgs::PoseStamped>& plan, double& cost) {
    cost = 0.0;
    return makePlan(start, goal, plan);
  }

 protected:
  BaseGlobalPlanner() = default;
};

}  // namespace sbmpo_planner
