#include "llama_description/ros/params_ros.h"

#include "llama_description/robot_description.h"

namespace llama_description {

Status loadParams(const ros::NodeHandle& nh, MotorParams* motors, ContactParams* contact) {
  std::string motors_file, contact_file;
  nh.param<std::string>("motors_file", motors_file, defaultMotorsFile());
  nh.param<std::string>("contact_file", contact_file, defaultContactFile());
  Status s = loadMotorParams(motors_file, motors);
  if (!s.ok()) return s;
  return loadContactParams(contact_file, contact);
}

}  // namespace llama_description
