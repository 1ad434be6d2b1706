#pragma once

#include <memory>
#include <string>
#include <vector>

#include "sbmpo_planner/planner.h"
#include "sbmpo_planner/ros/base_global_planner.h"
#include "sbmpo_planner/ros/params_ros.h"

namespace sbmpo_planner {

/// SBMPO as a BaseGlobalPlanner plugin ("sbmpo_planner/SbmpoGlobalPlanner"). Keeps one planner
/// per cost function; when asked again for the same start and goal after the map changed it
/// repairs the previous search (Planner::replan()) instead of starting over.
class SbmpoGlobalPlanner : public BaseGlobalPlanner {
 public:
  SbmpoGlobalPlanner() = default;

  void initialize(std::string name, std::shared_ptr<const Costmap> costmap) override;
  /// ROS-free initialisation (what initialize() does after reading its parameters).
  Status initialize(const PlannerRosParams& params, std::shared_ptr<const Costmap> costmap);

  bool makePlan(const geometry_msgs::PoseStamped& start, const geometry_msgs::PoseStamped& goal,
                std::vector<geometry_msgs::PoseStamped>& plan) override;
  bool makePlan(const geometry_msgs::PoseStamped& start, const geometry_msgs::PoseStamped& goal,
                std::vector<geometry_msgs::PoseStamped>& plan, double& cost) override;

  /// Plans with the cost function @p cost ("energy", "distance", or "" for the parameter) into
  /// the goal region; the map is taken from the costmap first.
  Plan plan(const Pose2D& start, const GoalRegion& goal, const std::string& cost = "");

  bool initialized() const { return !planners_.empty(); }
  const PlannerRosParams& params() const { return params_; }
  /// The last plan (status and message say why it failed, if it did).
  const Plan& lastPlan() const { return last_plan_; }
  CostKind lastCost() const { return last_cost_; }
  /// The tree of the planner that made the last plan.
  std::vector<TreeEdge> searchTree() const;
  const Costmap& costmap() const { return *costmap_; }

 private:
  struct Slot {
    std::unique_ptr<Planner> planner;
    std::uint64_t map_version = 0;
    bool has_request = false;
    Pose2D start;
    GoalRegion goal;
  };
  Slot* slot(CostKind cost);

  PlannerRosParams params_;
  std::shared_ptr<const Costmap> costmap_;
  std::vector<std::pair<CostKind, Slot>> planners_;
  Plan last_plan_;
  CostKind last_cost_ = CostKind::kEnergy;
};

}  // namespace sbmpo_planner
