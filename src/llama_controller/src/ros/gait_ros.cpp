#include "llama_controller/ros/gait_ros.h"

#include <cmath>

namespace llama_controller {

Status loadParams(const ros::NodeHandle& nh, GaitParams* params) {
  std::string gait_file;
  nh.param<std::string>("gait_file", gait_file, defaultGaitFile());
  return loadGaitParams(gait_file, params);
}

Status fromMsg(const llama_msgs::GaitCommand& msg, GaitCommand* command, std::string* warning) {
  if (std::isnan(msg.f) || std::isnan(msg.dy)) {
    return Status::failure("GaitCommand with NaN f or dy ignored");
  }
  *command = clampToDomain(GaitCommand{msg.f, msg.dy}, warning);
  return Status::success();
}

}  // namespace llama_controller
