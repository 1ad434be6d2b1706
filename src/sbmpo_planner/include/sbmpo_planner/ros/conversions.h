#pragma once

#include <geometry_msgs/Pose2D.h>
#include <geometry_msgs/PoseStamped.h>
#include <llama_msgs/StridePlan.h>
#include <nav_msgs/OccupancyGrid.h>
#include <nav_msgs/Path.h>
#include <tf2_ros/buffer.h>
#include <visualization_msgs/MarkerArray.h>

#include <string>
#include <vector>

#include "llama_world/ros/conversions.h"
#include "sbmpo_planner/costmap.h"
#include "sbmpo_planner/planner.h"

namespace sbmpo_planner {

using llama_world::fromMsg;
using llama_world::toMsg;

Pose2D stateFromPose(const geometry_msgs::Pose& pose);
geometry_msgs::PoseStamped poseStamped(const Pose2D& s, const std::string& frame, const ros::Time& stamp);

/// [s] how long the nodes wait for tf to transform a request's or goal's pose.
constexpr double kPoseTransformTimeout = 0.5;
/// @p in expressed in @p frame: unchanged when its frame is empty or @p frame, else through the
/// latest transform tf has between the two (waiting up to @p timeout [s]; a zero quaternion counts
/// as no rotation, as in stateFromPose()). The error names both frames and what tf said.
Status poseInFrame(const tf2_ros::Buffer& tf, const geometry_msgs::PoseStamped& in, const std::string& frame,
                   double timeout, geometry_msgs::Pose* out);

/// The start pose and every stride's end pose.
std::vector<geometry_msgs::PoseStamped> planPoses(const Plan& plan, const std::string& frame, const ros::Time& stamp);
nav_msgs::Path toPath(const Plan& plan, const std::string& frame, const ros::Time& stamp);
llama_msgs::StridePlan toStridePlan(const Plan& plan, const std::string& cost, const std::string& frame,
                                    const ros::Time& stamp);

/// The search tree as in Fig. 1: free strides (thin lines), colliding ones (red), the plan
/// (thick line) and its stride ends (dots), at most @p max_edges strides.
visualization_msgs::MarkerArray treeMarkers(const std::vector<TreeEdge>& tree, const Plan& plan,
                                            const std::string& frame, const ros::Time& stamp, int max_edges);

}  // namespace sbmpo_planner
