#pragma once

#include <Eigen/Core>
#include <Eigen/Geometry>
#include <string>

#include "llama_description/robot_description.h"
#include "llama_world/gait_command.h"

namespace llama_controller {

using llama_description::JointVector;
using llama_description::kNumJoints;
using llama_description::kNumLegs;
using llama_world::Gait;
using llama_world::GaitCommand;

/// Measured state handed to a controller every physics step (world = odom frame).
struct RobotState {
  double time = 0.0;                                        //!< [s] since the simulation started
  JointVector q = JointVector::Zero();                      //!< joint angles [rad], order of jointIndex()
  JointVector qd = JointVector::Zero();                     //!< joint speeds [rad/s]
  Eigen::Vector3d base_position = Eigen::Vector3d::Zero();  //!< [m]
  Eigen::Quaterniond base_orientation = Eigen::Quaterniond::Identity();
  Eigen::Vector3d base_linear_velocity = Eigen::Vector3d::Zero();   //!< world frame [m/s]
  Eigen::Vector3d base_angular_velocity = Eigen::Vector3d::Zero();  //!< world frame [rad/s]
};

/// A joint-level controller hosted in-process by the simulator, the way
/// gazebo_ros_control hosts controllers. Called once per physics step.
class Controller {
 public:
  virtual ~Controller() = default;
  /// Called once before the first update with the initial state.
  virtual void reset(const RobotState& state) = 0;
  /// Desired joint torques [N m] for this step; the simulator's motor model
  /// saturates them (Eq. 3) before they act.
  virtual JointVector update(const RobotState& state, double dt) = 0;
  /// Requests a command; it takes effect at the next stride boundary.
  virtual void setCommand(const GaitCommand& /*command*/) {}
  /// The command in force during the current stride.
  virtual GaitCommand activeCommand() const { return {}; }
  /// Number of stride boundaries passed so far; a controller that does not
  /// stride (standing) stays at 0. Increments exactly when a new stride starts.
  virtual int strideIndex() const { return 0; }
  /// True while the controller is in its standing/start-up phase.
  virtual bool inStartup() const { return true; }
  virtual std::string name() const = 0;
};

/// Joint PD to a fixed pose: keeps the robot standing.
class StandController : public Controller {
 public:
  struct Params {
    double kp = 600.0;  //!< [N m/rad]
    double kd = 12.0;   //!< [N m s/rad]
  };
  StandController(JointVector pose, Params params) : pose_(std::move(pose)), params_(params) {}
  void reset(const RobotState&) override {}
  JointVector update(const RobotState& state, double) override {
    return params_.kp * (pose_ - state.q) - params_.kd * state.qd;
  }
  std::string name() const override { return "stand"; }
  const JointVector& pose() const { return pose_; }

 private:
  JointVector pose_;
  Params params_;
};

}  // namespace llama_controller
