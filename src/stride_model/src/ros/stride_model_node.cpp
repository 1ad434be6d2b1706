#include <ros/ros.h>

#include "stride_model/ros/stride_model_ros.h"

int main(int argc, char** argv) {
  ros::init(argc, argv, "stride_model_node");
  stride_model::StrideModelRos node(ros::NodeHandle(), ros::NodeHandle("~"));
  if (!node.status().ok()) return 1;
  ros::spin();
  return 0;
}
