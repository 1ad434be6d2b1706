#include <ros/ros.h>

#include "llama_experiments/ros/twist_to_gait_ros.h"

int main(int argc, char** argv) {
  ros::init(argc, argv, "twist_to_gait");
  llama_experiments::TwistToGaitRos node(ros::NodeHandle(), ros::NodeHandle("~"));
  const llama_experiments::Status status = node.init();
  if (!status.ok()) {
    ROS_FATAL_STREAM("twist_to_gait: " << status.error);
    return 1;
  }
  ros::spin();
  return 0;
}
