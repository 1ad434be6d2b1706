#pragma once

#include <llama_msgs/GaitCommand.h>
#include <ros/ros.h>
#include <tf2_ros/static_transform_broadcaster.h>
#include <tf2_ros/transform_broadcaster.h>

#include <memory>
#include <string>

#include "llama_bullet_sim/controller_factory.h"
#include "llama_bullet_sim/simulator.h"

namespace llama_bullet_sim {

/// Parameters of llama_sim_node (private namespace).
struct SimRosParams {
  std::string scenario;             //!< ~scenario: scenario file, empty = open ground
  double real_time_factor = 1.0;    //!< ~real_time_factor: 1 = wall-clock pace, 0 = as fast as possible
  double publish_rate = 100.0;      //!< ~publish_rate: joint states, odom, tf, power [Hz of sim time]
  double clock_rate = 1000.0;       //!< ~clock_rate: /clock [Hz of sim time]
  std::string controller = "trot";  //!< ~controller: trot or stand
  std::string gait_file = llama_controller::defaultGaitFile();  //!< ~gait_file (trot)
  double open_ground_size = 20.0;  //!< ~open_ground_size: side of the free /map without a scenario [m]
  /// ~wait_for_command: the robot stands until the first GaitCommand instead of trotting from the start.
  bool wait_for_command = false;
  /// ~lockstep: after every stride boundary (while trotting) wait for a GaitCommand stamped at or after
  /// the boundary before stepping on, so that a closed loop is deterministic at any real_time_factor.
  bool lockstep = false;
  double lockstep_timeout = 5.0;  //!< ~lockstep_timeout: wall-clock seconds to wait, then step on [s]

  Status validate() const;
};

/// Reads SimRosParams from @p pnh; wrong types and bad values are errors naming the parameter.
Status loadParams(const ros::NodeHandle& pnh, SimRosParams* params);

/// The simulator as a ROS node: steps the core Simulator with its hosted
/// controller and publishes /clock, /joint_states, /tf (map -> odom -> base_link),
/// /odom, /llama/power, /llama/stride, /llama/sim_status (with the odometry), the latched /map and
/// /llama/obstacles markers; takes /llama/gait_command (clamped into the control domain, applied at
/// the next stride boundary; f = 0 means stand: the trot ends at the next stride boundary, and the
/// next stride command starts it again, see StartStopController).
class LlamaSimRos {
 public:
  LlamaSimRos(ros::NodeHandle nh, ros::NodeHandle pnh);
  /// Loads parameters and the scenario, builds the simulation, advertises.
  Status init();
  /// Runs until ros::ok() turns false (SIGINT).
  void spin();

 private:
  void onGaitCommand(const llama_msgs::GaitCommand& msg);
  void publishClock();
  void publishState();
  /// Lockstep: blocks (spinning callbacks) until a command for the stride that began at @p time
  /// arrives or the timeout passes.
  void waitForCommand(double time);

  ros::NodeHandle nh_, pnh_;
  SimRosParams params_;
  std::unique_ptr<Simulator> sim_;
  ros::Publisher clock_pub_, joint_pub_, odom_pub_, power_pub_, stride_pub_, map_pub_, marker_pub_, status_pub_;
  ros::Subscriber command_sub_;
  tf2_ros::TransformBroadcaster tf_;
  tf2_ros::StaticTransformBroadcaster static_tf_;
  bool fall_reported_ = false;
  double distance_ = 0.0;  //!< base_link ground distance since the start [m]
  Pose2D last_pose_;
  double boundary_time_ = -1.0;       //!< lockstep: start of the stride that awaits its command [s]
  double last_command_stamp_ = -1.0;  //!< stamp of the last GaitCommand [s]
  bool lockstep_warned_ = false;
};

}  // namespace llama_bullet_sim
