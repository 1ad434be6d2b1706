#include "sbmpo_planner/ros/planner_ros.h"

#include <nav_msgs/Path.h>
#include <visualization_msgs/MarkerArray.h>

#include "sbmpo_planner/ros/conversions.h"

namespace sbmpo_planner {

PlannerRos::PlannerRos(ros::NodeHandle nh, ros::NodeHandle pnh)
    : nh_(nh), pnh_(pnh), costmap_(std::make_shared<Costmap>()), tf_listener_(tf_buffer_) {
  PlannerRosParams params;
  Status s = loadParams(pnh_, &params);
  if (s.ok()) s = planner_.initialize(params, costmap_);
  if (!s.ok()) {
    ROS_ERROR_STREAM("sbmpo_planner_node: " << s.error);
    return;
  }
  path_pub_ = pnh_.advertise<nav_msgs::Path>("plan", 1, true);
  stride_plan_pub_ = pnh_.advertise<llama_msgs::StridePlan>("stride_plan", 1, true);
  tree_pub_ = pnh_.advertise<visualization_msgs::MarkerArray>("search_tree", 1, true);
  // The services are advertised once the first map is in (onMap()): a client that waits for them
  // (the tracker's auto goal, waitForService) then never gets "no map received yet".
  map_sub_ = nh_.subscribe("map", 1, &PlannerRos::onMap, this);
  ROS_INFO_STREAM("sbmpo_planner_node: " << params.planner.cost << " cost, " << params.planner.sampler << " sampler ("
                                         << params.planner.samples_per_expansion << " per expansion), waiting for "
                                         << nh_.resolveName("map"));
}

void PlannerRos::onMap(const nav_msgs::OccupancyGrid::ConstPtr& msg) {
  OccupancyGrid grid;
  const Status s = fromMsg(*msg, &grid);
  if (!s.ok()) {
    ROS_ERROR_STREAM("sbmpo_planner_node: map refused: " << s.error);
    return;
  }
  const std::string frame = msg->header.frame_id.empty() ? planner_.params().global_frame : msg->header.frame_id;
  costmap_->update(std::move(grid), frame);
  if (!make_plan_srv_) {
    make_plan_srv_ = pnh_.advertiseService("make_plan", &PlannerRos::onMakePlan, this);
    make_stride_plan_srv_ = pnh_.advertiseService("make_stride_plan", &PlannerRos::onMakeStridePlan, this);
  }
  ROS_INFO_STREAM("sbmpo_planner_node: map " << msg->info.width << " x " << msg->info.height << " cells of "
                                             << msg->info.resolution << " m in '" << frame << "'");
}

Status PlannerRos::requestStart(const geometry_msgs::PoseStamped& start, bool empty_means_robot, State* out) const {
  const std::string& frame = costmap_->frameId();
  if (start.header.frame_id.empty() && empty_means_robot) {
    try {
      const geometry_msgs::TransformStamped t =
          tf_buffer_.lookupTransform(frame, planner_.params().base_frame, ros::Time(0), ros::Duration(0.5));
      geometry_msgs::Pose pose;
      pose.position.x = t.transform.translation.x;
      pose.position.y = t.transform.translation.y;
      pose.orientation = t.transform.rotation;
      *out = stateFromPose(pose);
      return Status::success();
    } catch (const tf2::TransformException& e) {
      return Status::failure(std::string("no robot pose: ") + e.what());
    }
  }
  if (!start.header.frame_id.empty() && start.header.frame_id != frame) {
    return Status::failure("start must be in '" + frame + "', got '" + start.header.frame_id + "'");
  }
  *out = stateFromPose(start.pose);
  return Status::success();
}

GoalRegion PlannerRos::requestGoal(const geometry_msgs::Pose& goal, float tolerance) const {
  const State g = stateFromPose(goal);
  return {g.x, g.y, tolerance > 0.0f ? tolerance : planner_.params().planner.goal_tolerance};
}

bool PlannerRos::onMakePlan(nav_msgs::GetPlan::Request& req, nav_msgs::GetPlan::Response& res) {
  State start;
  Status s = requestStart(req.start, false, &start);
  if (s.ok() && !req.goal.header.frame_id.empty() && req.goal.header.frame_id != costmap_->frameId()) {
    s = Status::failure("goal must be in '" + costmap_->frameId() + "'");
  }
  if (!s.ok()) {
    ROS_WARN_STREAM("sbmpo_planner_node: make_plan: " << s.error);
    return true;  // an empty path tells the caller there is no plan
  }
  const Plan plan = planner_.plan(start, requestGoal(req.goal.pose, req.tolerance));
  res.plan = toPath(plan, costmap_->frameId(), ros::Time::now());
  if (!plan.found()) ROS_WARN_STREAM("sbmpo_planner_node: " << toString(plan.status) << ": " << plan.message);
  publish(plan, planner_.lastCost());
  return true;
}

bool PlannerRos::onMakeStridePlan(llama_msgs::MakeStridePlan::Request& req, llama_msgs::MakeStridePlan::Response& res) {
  State start;
  const Status s = requestStart(req.start, true, &start);
  if (!s.ok()) {
    res.success = false;
    res.message = s.error;
    return true;
  }
  const Plan plan = planner_.plan(start, requestGoal(req.goal.pose, req.tolerance), req.cost);
  res.success = plan.found();
  res.message = std::string(toString(plan.status)) + ": " + plan.message;
  res.plan = toStridePlan(plan, planner_.lastCost(), costmap_->frameId(), ros::Time::now());
  publish(plan, planner_.lastCost());
  return true;
}

void PlannerRos::publish(const Plan& plan, const std::string& cost) {
  const ros::Time now = ros::Time::now();
  const std::string& frame = costmap_->frameId();
  path_pub_.publish(toPath(plan, frame, now));
  stride_plan_pub_.publish(toStridePlan(plan, cost, frame, now));
  if (planner_.params().publish_tree) {
    tree_pub_.publish(treeMarkers(planner_.searchTree(), plan, frame, now, planner_.params().tree_max_edges));
  }
}

}  // namespace sbmpo_planner
