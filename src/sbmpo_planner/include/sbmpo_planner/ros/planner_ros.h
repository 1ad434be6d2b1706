#pragma once

#include <llama_msgs/MakeStridePlan.h>
#include <nav_msgs/GetPlan.h>
#include <nav_msgs/OccupancyGrid.h>
#include <ros/ros.h>
#include <tf2_ros/buffer.h>
#include <tf2_ros/transform_listener.h>

#include <memory>
#include <string>

#include "sbmpo_planner/costmap.h"
#include "sbmpo_planner/ros/sbmpo_global_planner.h"

namespace sbmpo_planner {

/// The global planner node: subscribes /map, offers ~make_plan (nav_msgs/GetPlan) and
/// ~make_stride_plan (llama_msgs/MakeStridePlan), publishes ~plan (nav_msgs/Path), ~stride_plan
/// (llama_msgs/StridePlan) and ~search_tree (visualization_msgs/MarkerArray, the tree of Fig. 1),
/// all latched. Parameters: the keys of config/sbmpo.yaml in its private namespace, plus
/// model_file, global_frame, base_frame, publish_tree, tree_max_edges.
class PlannerRos {
 public:
  PlannerRos(ros::NodeHandle nh, ros::NodeHandle pnh);
  /// False when the parameters or the model were refused (the reason was logged).
  bool ok() const { return planner_.initialized(); }

 private:
  void onMap(const nav_msgs::OccupancyGrid::ConstPtr& msg);
  bool onMakePlan(nav_msgs::GetPlan::Request& req, nav_msgs::GetPlan::Response& res);
  bool onMakeStridePlan(llama_msgs::MakeStridePlan::Request& req, llama_msgs::MakeStridePlan::Response& res);
  /// Start pose of a request in the map's frame: its own (through tf when it names another frame),
  /// or the robot's from tf when its frame is empty and @p empty_means_robot.
  Status requestStart(const geometry_msgs::PoseStamped& start, bool empty_means_robot, Pose2D* out) const;
  /// The goal disc of a request in the map's frame (through tf when the goal names another frame):
  /// its tolerance, or goal_tolerance when it gives none (0).
  Status requestGoal(const geometry_msgs::PoseStamped& goal, float tolerance, GoalRegion* out) const;
  void publish(const Plan& plan, const std::string& cost);

  ros::NodeHandle nh_, pnh_;
  std::shared_ptr<Costmap> costmap_;
  SbmpoGlobalPlanner planner_;
  tf2_ros::Buffer tf_buffer_;
  tf2_ros::TransformListener tf_listener_;
  ros::Subscriber map_sub_;
  ros::ServiceServer make_plan_srv_, make_stride_plan_srv_;
  ros::Publisher path_pub_, stride_plan_pub_, tree_pub_;
};

}  // namespace sbmpo_planner
