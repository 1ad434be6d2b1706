#include "llama_experiments/ros/twist_to_gait_ros.h"

#include <cmath>

#include "llama_controller/ros/gait_ros.h"

namespace llama_experiments {

Status loadParams(const ros::NodeHandle& pnh, TwistToGaitParams* params, llama_controller::TwistGaitParams* mapping) {
  TwistToGaitParams p;
  pnh.param<std::string>("config", p.config, llama_controller::defaultTeleopFile());
  pnh.param("timeout", p.timeout, p.timeout);
  if (!(std::isfinite(p.timeout) && p.timeout > 0.0)) {
    return Status::failure("~timeout must be a positive number of seconds");
  }
  const Status s = llama_controller::loadTwistGaitParams(p.config, mapping);
  if (!s.ok()) return Status::failure("~config: " + s.error);
  *params = p;
  return Status::success();
}

TwistToGaitRos::TwistToGaitRos(const ros::NodeHandle& nh, const ros::NodeHandle& pnh) : nh_(nh), pnh_(pnh) {}

Status TwistToGaitRos::init() {
  TwistToGaitParams params;
  llama_controller::TwistGaitParams mapping;
  LLAMA_RETURN_IF_ERROR(loadParams(pnh_, &params, &mapping));
  mapping_ = std::make_unique<llama_controller::TwistGait>(mapping);  // validated by the loader: no throw
  schedule_ = std::make_unique<llama_controller::TeleopSchedule>(params.timeout);
  command_pub_ = nh_.advertise<llama_msgs::GaitCommand>("llama/gait_command", 10);
  twist_sub_ = nh_.subscribe("cmd_vel", 10, &TwistToGaitRos::onTwist, this);
  stride_sub_ = nh_.subscribe("llama/stride", 100, &TwistToGaitRos::onStride, this);
  // Checks for a stale twist ten times per timeout (sim time).
  tick_ = nh_.createTimer(ros::Duration(params.timeout / 10.0), &TwistToGaitRos::onTick, this);
  ROS_INFO_STREAM("twist_to_gait: cmd_vel -> llama/gait_command, " << params.config << ", timeout " << params.timeout
                                                                   << " s");
  return Status::success();
}

void TwistToGaitRos::onTwist(const geometry_msgs::Twist& msg) {
  std::string clamped;
  const llama_controller::GaitCommand command =
      mapping_->command({msg.linear.x, msg.linear.y, msg.angular.z}, &clamped);
  if (!clamped.empty()) ROS_WARN_STREAM_THROTTLE(2.0, "twist_to_gait: cmd_vel clamped: " << clamped);
  send(schedule_->onTwist(command, ros::Time::now().toSec()));
}

void TwistToGaitRos::onStride(const llama_msgs::StrideReport&) { send(schedule_->onStride(ros::Time::now().toSec())); }

void TwistToGaitRos::onTick(const ros::TimerEvent&) { send(schedule_->onTick(ros::Time::now().toSec())); }

void TwistToGaitRos::send(const std::optional<llama_controller::GaitCommand>& command) {
  if (!command) return;
  llama_msgs::GaitCommand msg = llama_controller::toMsg(*command);
  msg.header.stamp = ros::Time::now();
  command_pub_.publish(msg);
}

}  // namespace llama_experiments
