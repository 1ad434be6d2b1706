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
  ROS_INFO_STREAM("sbmpo_planner_node: " << toString(params.planner.cost) << " cost, "
                                         << toString(params.planner.sampler) << " sampler ("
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

Status PlannerRos::requestStart(const geometry_msgs::PoseStamped& start, bool empty_means_robot, Pose2D* out) const {
  const std::string& frame = costmap_->frameId();
  if (start.header.frame_id.empty() && empty_means_robot) {
    geometry_msgs::PoseStamped robot;  // the origin of the robot's frame
    robot.header.frame_id = planner_.params().base_frame;
    robot.pose.orientation.w = 1.0;
    geometry_msgs::Pose pose;
    const Status s = poseInFrame(tf_buffer_, robot, frame, kPoseTransformTimeout, &pose);
    if (!s.ok()) return Status::failure("no robot pose: " + s.error);
    *out = stateFromPose(pose);
    return Status::success();
  }
  geometry_msgs::Pose pose;
  const Status s = poseInFrame(tf_buffer_, start, frame, kPoseTransformTimeout, &pose);
  if (!s.ok()) return Status::failure("start: " + s.error);
  *out = stateFromPose(pose);
  return Status::success();
}

Status PlannerRos::requestGoal(const geometry_msgs::PoseStamped& goal, float tolerance, GoalRegion* out) const {
  geometry_msgs::Pose pose;
  const Status s = poseInFrame(tf_buffer_, goal, costmap_->frameId(), kPoseTransformTimeout, &pose);
  if (!s.ok()) return Status::failure("goal: " + s.error);
  const Pose2D g = stateFromPose(pose);
  *out = {g.x, g.y, tolerance > 0.0f ? tolerance : planner_.params().planner.goal_tolerance};
  return Status::success();
}

bool PlannerRos::onMakePlan(nav_msgs::GetPlan::Request& req, nav_msgs::GetPlan::Response& res) {
  Pose2D start;
  GoalRegion goal;
  Status s = requestStart(req.start, false, &start);
  if (s.ok()) s = requestGoal(req.goal, req.tolerance, &goal);
  if (!s.ok()) {
    ROS_WARN_STREAM("sbmpo_planner_node: make_plan: " << s.error);
    return true;  // an empty path tells the caller there is no plan
  }
  const Plan plan = planner_.plan(start, goal);
  res.plan = toPath(plan, costmap_->frameId(), ros::Time::now());
  if (!plan.found()) ROS_WARN_STREAM("sbmpo_planner_node: " << toString(plan.status) << ": " << plan.message);
  publish(plan, toString(planner_.lastCost()));
  return true;
}

bool PlannerRos::onMakeStridePlan(llama_msgs::MakeStridePlan::Request& req, llama_msgs::MakeStridePlan::Response& res) {
  Pose2D start;
  GoalRegion goal;
  Status s = requestStart(req.start, true, &start);
  if (s.ok()) s = requestGoal(req.goal, req.tolerance, &goal);
  if (!s.ok()) {
    res.success = false;
    res.message = s.error;
    return true;
  }
  const Plan plan = planner_.plan(start, goal, req.cost);
  res.success = plan.found();
  res.message = std::string(toString(plan.status)) + ": " + plan.message;
  res.plan = toStridePlan(plan, toString(planner_.lastCost()), costmap_->frameId(), ros::Time::now());
  publish(plan, toString(planner_.lastCost()));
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
