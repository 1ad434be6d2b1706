#pragma once

#include <geometry_msgs/Twist.h>
#include <llama_msgs/StrideReport.h>
#include <ros/ros.h>

#include <memory>
#include <optional>
#include <string>

#include "llama_controller/teleop_schedule.h"
#include "llama_controller/twist_gait.h"

namespace llama_experiments {

using llama_controller::Status;

/// The node's parameters (private namespace).
struct TwistToGaitParams {
  std::string config;    //!< teleop file (default: llama_controller's installed config/teleop.yaml)
  double timeout = 0.5;  //!< [s] of sim time without a twist after which the robot stands
};
/// Reads ~config and ~timeout; the error names the parameter.
Status loadParams(const ros::NodeHandle& pnh, TwistToGaitParams* params, llama_controller::TwistGaitParams* mapping);

/// Drives the robot from geometry_msgs/Twist (docs/teleop.md): cmd_vel in, llama/gait_command out,
/// llama/stride for the stride boundaries. The mapping is llama_controller::TwistGait, the timing
/// llama_controller::TeleopSchedule; this class only moves messages.
class TwistToGaitRos {
 public:
  TwistToGaitRos(const ros::NodeHandle& nh, const ros::NodeHandle& pnh);
  /// Loads the parameters and connects the topics; the error names what is wrong.
  Status init();

 private:
  void onTwist(const geometry_msgs::Twist& msg);
  void onStride(const llama_msgs::StrideReport& msg);
  void onTick(const ros::TimerEvent& event);
  void send(const std::optional<llama_controller::GaitCommand>& command);

  ros::NodeHandle nh_, pnh_;
  std::unique_ptr<llama_controller::TwistGait> mapping_;
  std::unique_ptr<llama_controller::TeleopSchedule> schedule_;
  ros::Subscriber twist_sub_, stride_sub_;
  ros::Publisher command_pub_;
  ros::Timer tick_;
};

}  // namespace llama_experiments
