#pragma once

#include "llama_world/gait_command.h"
#include "llama_world/pose.h"

namespace llama_world {

/// One finished stride as the simulator measures it: the ROS-free twin of llama_msgs/StrideReport,
/// what rosbag records and the stride model trains on.
struct StrideRecord {
  int index = 0;  //!< stride counter since the controller started
  /// The stride began during or right at the end of the controller's start-up (for the trot: stride
  /// 1, its amplitude ramp). Never used for training.
  bool startup = false;
  /// Strides since the gait last changed: 0 for the first stride of a new command and for the first
  /// after the start-up (start-up strides: 0), then 1, 2, ...
  int strides_since_change = 0;
  double f = 0.0;           //!< commanded stride frequency [Hz]
  double dy = 0.0;          //!< commanded turn gain DY [-] (trot)
  Gait gait = Gait::kTrot;  //!< commanded gait
  double yaw = 0.0;         //!< commanded toe sweep rotation [rad] (turn)
  double lateral = 0.0;     //!< commanded lateral toe sweep [m] (sidestep)
  double start_time = 0.0;  //!< sim time at the stride start [s]
  double duration = 0.0;    //!< measured stride duration [s]
  Pose2D start_pose;        //!< trunk pose at the stride start (odom)
  Pose2D end_pose;          //!< trunk pose at the stride end (odom)
  double vx = 0.0;          //!< mean forward velocity, body frame of the start pose [m/s]
  double vy = 0.0;          //!< mean lateral velocity, body frame of the start pose [m/s]
  double omega = 0.0;       //!< mean yaw rate [rad/s]
  double mean_power = 0.0;  //!< mean total electrical power of the 12 motors [W]
  double energy = 0.0;      //!< electrical energy of the stride [J]
  /// The command the stride ran.
  GaitCommand command() const { return {f, dy, gait, yaw, lateral}; }
  double endTime() const { return start_time + duration; }  //!< sim time at the stride end [s]
};

}  // namespace llama_world
