#include <ros/ros.h>

#include "sbmpo_planner/ros/planner_ros.h"

int main(int argc, char** argv) {
  ros::init(argc, argv, "sbmpo_planner");
  sbmpo_planner::PlannerRos node(ros::NodeHandle(), ros::NodeHandle("~"));
  if (!node.ok()) return 1;
  ros::spin();
  return 0;
}
