#include "llama_controller/ros/gait_ros.h"

#include <cmath>
#include <cstdint>
#include <string>

namespace llama_controller {

Status loadParams(const ros::NodeHandle& nh, GaitParams* params) {
  std::string gait_file;
  nh.param<std::string>("gait_file", gait_file, defaultGaitFile());
  return loadGaitParams(gait_file, params);
}

Status fromMsg(const llama_msgs::GaitCommand& msg, GaitCommand* command, std::string* warning) {
  if (std::isnan(msg.f) || std::isnan(msg.dy) || std::isnan(msg.yaw) || std::isnan(msg.lateral)) {
    return Status::failure("GaitCommand with NaN f, dy, yaw or lateral ignored");
  }
  const GaitCommand c{msg.f, msg.dy, static_cast<Gait>(msg.gait), msg.yaw, msg.lateral};
  if (!isGait(c.gait)) {
    return Status::failure("GaitCommand with gait " + std::to_string(msg.gait) +
                           " ignored: not TROT (0), TURN (1) or SIDESTEP (2)");
  }
  *command = clampToDomain(c, warning);
  return Status::success();
}

llama_msgs::GaitCommand toMsg(const GaitCommand& command) {
  llama_msgs::GaitCommand m;
  m.f = command.f;
  m.dy = command.dy;
  m.gait = static_cast<std::uint8_t>(command.gait);
  m.yaw = command.yaw;
  m.lateral = command.lateral;
  return m;
}

}  // namespace llama_controller
