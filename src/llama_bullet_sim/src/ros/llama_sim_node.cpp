#include <ros/ros.h>

#include "llama_bullet_sim/ros/llama_sim_ros.h"

int main(int argc, char** argv) {
  ros::init(argc, argv, "llama_sim");
  llama_bullet_sim::LlamaSimRos node(ros::NodeHandle(), ros::NodeHandle("~"));
  const llama_bullet_sim::Status status = node.init();
  if (!status.ok()) {
    ROS_FATAL_STREAM("llama_sim: " << status.error);
    return 1;
  }
  node.spin();
  return 0;
}
