#include "sbmpo_planner/ros/sbmpo_global_planner.h"

#include <ros/ros.h>

#include "sbmpo_planner/ros/conversions.h"
#include "sbmpo_planner/stride_model_adapter.h"

namespace sbmpo_planner {

void SbmpoGlobalPlanner::initialize(std::string name, std::shared_ptr<const Costmap> costmap) {
  const ros::NodeHandle pnh = name.empty() ? ros::NodeHandle("~") : ros::NodeHandle("~/" + name);
  PlannerRosParams params;
  Status s = loadParams(pnh, &params);
  if (s.ok()) s = initialize(params, std::move(costmap));
  if (!s.ok()) ROS_ERROR_STREAM("SbmpoGlobalPlanner " << name << ": " << s.error);
}

Status SbmpoGlobalPlanner::initialize(const PlannerRosParams& params, std::shared_ptr<const Costmap> costmap) {
  if (!costmap) return Status::failure("no costmap");
  const Status valid = params.validate();
  if (!valid.ok()) return valid;
  std::shared_ptr<const StrideModelAdapter> model;
  Status s = StrideModelAdapter::load(params.model_file.empty() ? defaultStrideModelFile() : params.model_file,
                                      params.planner.propagation, &model);
  if (!s.ok()) return s;
  std::vector<std::pair<CostKind, Slot>> planners;
  for (const CostKind cost : {CostKind::kEnergy, CostKind::kDistance}) {
    PlannerParams p = params.planner;
    p.cost = cost;
    Slot slot;
    s = Planner::create(p, model, &slot.planner);
    if (!s.ok()) return s;
    planners.emplace_back(cost, std::move(slot));
  }
  params_ = params;
  costmap_ = std::move(costmap);
  planners_ = std::move(planners);
  return Status::success();
}

SbmpoGlobalPlanner::Slot* SbmpoGlobalPlanner::slot(CostKind cost) {
  for (auto& entry : planners_)
    if (entry.first == cost) return &entry.second;
  return nullptr;
}

Plan SbmpoGlobalPlanner::plan(const Pose2D& start, const GoalRegion& goal, const std::string& cost) {
  Plan out;
  out.start = start;
  out.goal = goal;
  CostKind kind = params_.planner.cost;
  const bool known = cost.empty() || parseCostKind(cost, &kind).ok();
  if (known) last_cost_ = kind;
  Slot* s = known ? slot(kind) : nullptr;
  if (!initialized()) {
    out.status = PlanStatus::kInvalidStart;
    out.message = "planner not initialised";
  } else if (s == nullptr) {
    out.status = PlanStatus::kNoPath;
    out.message = "unknown cost '" + cost + "' (energy or distance)";
  } else if (costmap_->empty()) {
    out.status = PlanStatus::kInvalidStart;
    out.message = "no map received yet";
  }
  if (!out.message.empty()) {
    last_plan_ = out;
    return out;
  }
  bool map_changed = false;
  if (s->map_version != costmap_->version()) {
    const Status m =
        s->map_version == 0 ? s->planner->setMap(costmap_->grid()) : s->planner->updateMap(costmap_->grid());
    if (!m.ok()) {
      out.status = PlanStatus::kInvalidStart;
      out.message = "bad map: " + m.error;
      last_plan_ = out;
      return out;
    }
    s->map_version = costmap_->version();
    map_changed = true;
  }
  const bool same_request = s->has_request && s->start.x == start.x && s->start.y == start.y &&
                            s->start.yaw == start.yaw && s->goal.x == goal.x && s->goal.y == goal.y &&
                            s->goal.tolerance == goal.tolerance;
  if (same_request && s->planner->hasSearch()) {
    out = s->planner->replan();  // repairs the search after map changes (nothing to do otherwise)
    (void)map_changed;
  } else {
    out = s->planner->solve(start, goal);
  }
  s->has_request = true;
  s->start = start;
  s->goal = goal;
  last_plan_ = out;
  return out;
}

bool SbmpoGlobalPlanner::makePlan(const geometry_msgs::PoseStamped& start, const geometry_msgs::PoseStamped& goal,
                                  std::vector<geometry_msgs::PoseStamped>& plan) {
  double cost = 0.0;
  return makePlan(start, goal, plan, cost);
}

bool SbmpoGlobalPlanner::makePlan(const geometry_msgs::PoseStamped& start, const geometry_msgs::PoseStamped& goal,
                                  std::vector<geometry_msgs::PoseStamped>& plan, double& cost) {
  plan.clear();
  cost = 0.0;
  if (!initialized()) {
    ROS_ERROR("SbmpoGlobalPlanner: makePlan() before initialize()");
    return false;
  }
  const std::string& frame = costmap_->frameId();
  for (const auto* p : {&start, &goal}) {
    if (!p->header.frame_id.empty() && p->header.frame_id != frame) {
      ROS_ERROR_STREAM("SbmpoGlobalPlanner: poses must be in the costmap frame '" << frame << "', got '"
                                                                                  << p->header.frame_id << "'");
      return false;
    }
  }
  const Pose2D goal_state = stateFromPose(goal.pose);
  const Plan result =
      this->plan(stateFromPose(start.pose), {goal_state.x, goal_state.y, params_.planner.goal_tolerance});
  if (!result.found()) {
    ROS_WARN_STREAM("SbmpoGlobalPlanner: " << toString(result.status) << ": " << result.message);
    return false;
  }
  plan = planPoses(result, frame, start.header.stamp);
  cost = result.cost;
  return true;
}

std::vector<TreeEdge> SbmpoGlobalPlanner::searchTree() const {
  for (const auto& entry : planners_)
    if (entry.first == last_cost_) return entry.second.planner->searchTree();
  return {};
}

}  // namespace sbmpo_planner
