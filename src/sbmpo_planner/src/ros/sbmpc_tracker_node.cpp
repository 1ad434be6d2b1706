#include <ros/ros.h>

#include "sbmpo_planner/ros/sbmpc_tracker_ros.h"

int main(int argc, char** argv) {
  ros::init(argc, argv, "sbmpc_tracker");
  sbmpo_planner::SbmpcTrackerRos node(ros::NodeHandle(), ros::NodeHandle("~"));
  const sbmpo_planner::Status status = node.init();
  if (!status.ok()) {
    ROS_FATAL_STREAM("sbmpc_tracker: " << status.error);
    return 1;
  }
  ros::spin();
  return 0;
}
