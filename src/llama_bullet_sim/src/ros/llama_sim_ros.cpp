#include "llama_bullet_sim/ros/llama_sim_ros.h"

#include <geometry_msgs/TransformStamped.h>
#include <llama_msgs/SimStatus.h>
#include <nav_msgs/Odometry.h>
#include <rosgraph_msgs/Clock.h>
#include <sensor_msgs/JointState.h>

#include <algorithm>
#include <cmath>

#include "llama_bullet_sim/ros/conversions.h"
#include "llama_bullet_sim/start_stop_controller.h"
#include "llama_controller/ros/gait_ros.h"

namespace llama_bullet_sim {
namespace {

template <typename T>
Status readParam(const ros::NodeHandle& nh, const std::string& key, T* value) {
  if (!nh.hasParam(key)) return Status::success();
  if (!nh.getParam(key, *value)) return Status::failure("parameter ~" + key + " has the wrong type");
  return Status::success();
}

geometry_msgs::TransformStamped transform(const std::string& parent, const std::string& child, double time,
                                          const Eigen::Vector3d& p, const Eigen::Quaterniond& q) {
  geometry_msgs::TransformStamped t;
  t.header.stamp = ros::Time(time);
  t.header.frame_id = parent;
  t.child_frame_id = child;
  t.transform.translation.x = p.x();
  t.transform.translation.y = p.y();
  t.transform.translation.z = p.z();
  t.transform.rotation.x = q.x();
  t.transform.rotation.y = q.y();
  t.transform.rotation.z = q.z();
  t.transform.rotation.w = q.w();
  return t;
}

}  // namespace

Status SimRosParams::validate() const {
  if (!(std::isfinite(real_time_factor) && real_time_factor >= 0.0)) {
    return Status::failure("~real_time_factor must be >= 0 (0 = as fast as possible)");
  }
  if (!(publish_rate > 0.0)) return Status::failure("~publish_rate must be positive");
  if (!(clock_rate > 0.0)) return Status::failure("~clock_rate must be positive");
  if (!(open_ground_size > 0.0)) return Status::failure("~open_ground_size must be positive");
  if (!(std::isfinite(lockstep_timeout) && lockstep_timeout > 0.0)) {
    return Status::failure("~lockstep_timeout must be a positive number of seconds");
  }
  if (wait_for_command && controller != "trot") return Status::failure("~wait_for_command needs ~controller trot");
  ControllerType type;
  return parseControllerType(controller, &type);
}

Status loadParams(const ros::NodeHandle& pnh, SimRosParams* params) {
  SimRosParams p;
  for (Status s : {readParam(pnh, "scenario", &p.scenario), readParam(pnh, "real_time_factor", &p.real_time_factor),
                   readParam(pnh, "publish_rate", &p.publish_rate), readParam(pnh, "clock_rate", &p.clock_rate),
                   readParam(pnh, "controller", &p.controller), readParam(pnh, "gait_file", &p.gait_file),
                   readParam(pnh, "open_ground_size", &p.open_ground_size),
                   readParam(pnh, "wait_for_command", &p.wait_for_command), readParam(pnh, "lockstep", &p.lockstep),
                   readParam(pnh, "lockstep_timeout", &p.lockstep_timeout)}) {
    if (!s.ok()) return s;
  }
  Status s = p.validate();
  if (!s.ok()) return s;
  *params = p;
  return Status::success();
}

LlamaSimRos::LlamaSimRos(ros::NodeHandle nh, ros::NodeHandle pnh) : nh_(std::move(nh)), pnh_(std::move(pnh)) {}

Status LlamaSimRos::init() {
  Status s = loadParams(pnh_, &params_);
  if (!s.ok()) return s;
  SimConfig config;
  s = loadTableOneParams(&config);
  if (!s.ok()) return s;
  if (!params_.scenario.empty()) {
    Scenario scenario;
    s = loadScenario(params_.scenario, &scenario);
    if (!s.ok()) return s;
    config.scenario = scenario;
  }
  ControllerChoice choice;
  parseControllerType(params_.controller, &choice.type);
  choice.gait_file = params_.gait_file;
  // The trot is always startable and stoppable (f = 0 stands); it waits for a first command on request.
  choice.start_stop = true;
  choice.wait_for_command = params_.wait_for_command;
  s = createSimulation(config, choice, &sim_);
  if (!s.ok()) return s;

  // Queues of a second of sim time at publish_rate: run as fast as possible the simulator publishes
  // in bursts between stride boundaries, and with queues of 10 the subscribers (the tracker's goal
  // check, rosbag) lost runs of odometry covering up to 2 s (docs/simulator.md).
  const int queue = static_cast<int>(std::min(1000.0, std::max(10.0, std::ceil(params_.publish_rate))));
  clock_pub_ = nh_.advertise<rosgraph_msgs::Clock>("/clock", 10);
  joint_pub_ = nh_.advertise<sensor_msgs::JointState>("joint_states", queue);
  odom_pub_ = nh_.advertise<nav_msgs::Odometry>("odom", queue);
  power_pub_ = nh_.advertise<llama_msgs::PowerState>("llama/power", queue);
  stride_pub_ = nh_.advertise<llama_msgs::StrideReport>("llama/stride", 100);
  map_pub_ = nh_.advertise<nav_msgs::OccupancyGrid>("map", 1, true);
  marker_pub_ = nh_.advertise<visualization_msgs::MarkerArray>("llama/obstacles", 1, true);
  status_pub_ = nh_.advertise<llama_msgs::SimStatus>("llama/sim_status", queue);
  command_sub_ = nh_.subscribe("llama/gait_command", 10, &LlamaSimRos::onGaitCommand, this);
  sim_->setStrideCallback([this](const StrideRecord& r) {
    stride_pub_.publish(llama_world::toMsg(r));
    if (params_.lockstep) boundary_time_ = r.start_time + r.duration;
  });
  last_pose_ = sim_->pose();

  OccupancyGrid grid;
  std::string frame = "map";
  if (config.scenario) {
    grid = rasterize(*config.scenario);
    frame = config.scenario->frame_id;
  } else {
    // Open ground: a free square around the start.
    grid.resolution = 0.05;
    grid.width = grid.height = static_cast<int>(std::ceil(params_.open_ground_size / grid.resolution));
    grid.origin_x = config.start.x - params_.open_ground_size / 2;
    grid.origin_y = config.start.y - params_.open_ground_size / 2;
    grid.data.assign(static_cast<size_t>(grid.width) * grid.height, 0);
  }
  nav_msgs::OccupancyGrid map = llama_world::toMsg(grid);
  map.header.stamp = ros::Time(sim_->time());
  map.header.frame_id = frame;
  map.info.map_load_time = map.header.stamp;
  map_pub_.publish(map);
  marker_pub_.publish(toMarkers(sim_->obstacles(), frame, sim_->time()));
  static_tf_.sendTransform(
      transform(frame, "odom", sim_->time(), Eigen::Vector3d::Zero(), Eigen::Quaterniond::Identity()));
  ROS_INFO_STREAM("llama_sim: " << (config.scenario ? "scenario '" + config.scenario->name + "'" : "open ground")
                                << ", " << sim_->obstacles().size() << " obstacles, controller "
                                << sim_->controller()->name() << ", step " << sim_->timeStep() * 1e3
                                << " ms, real_time_factor " << params_.real_time_factor
                                << (params_.wait_for_command ? ", standing until the first command" : "")
                                << (params_.lockstep ? ", lockstep" : ""));
  return Status::success();
}

void LlamaSimRos::onGaitCommand(const llama_msgs::GaitCommand& msg) {
  last_command_stamp_ = msg.header.stamp.toSec();
  GaitCommand command = kStandCommand;
  std::string warning;
  if (msg.f != 0.0) {
    const Status s = llama_controller::fromMsg(msg, &command, &warning);
    if (!s.ok()) {
      ROS_WARN_STREAM("llama_sim: gait command dropped: " << s.error);
      return;
    }
    if (!warning.empty()) ROS_WARN_STREAM("llama_sim: gait command clamped: " << warning);
  }
  const Status s = applyNavigationCommand(sim_.get(), command);
  if (!s.ok()) ROS_WARN_STREAM("llama_sim: gait command dropped: " << s.error);
}

void LlamaSimRos::waitForCommand(double time) {
  // A robot that stands, or is stopping, needs no command.
  const auto* gate = dynamic_cast<const StartStopController*>(sim_->controller());
  if (gate && (gate->standing() || gate->standRequested())) return;
  const ros::WallTime deadline = ros::WallTime::now() + ros::WallDuration(params_.lockstep_timeout);
  while (ros::ok() && last_command_stamp_ < time - 1e-6) {
    if (ros::WallTime::now() > deadline) {
      if (!lockstep_warned_) {
        ROS_WARN_STREAM("llama_sim: lockstep: no gait command for the stride at t = "
                        << time << " s within " << params_.lockstep_timeout << " s, stepping on (warned once)");
        lockstep_warned_ = true;
      }
      return;
    }
    ros::WallDuration(1e-4).sleep();
    ros::spinOnce();
  }
}

void LlamaSimRos::publishClock() {
  rosgraph_msgs::Clock c;
  c.clock = ros::Time(sim_->time());
  clock_pub_.publish(c);
}

void LlamaSimRos::publishState() {
  const double t = sim_->time();
  const RobotState& s = sim_->state();
  sensor_msgs::JointState js;
  js.header.stamp = ros::Time(t);
  for (int i = 0; i < kNumJoints; ++i) {
    js.name.push_back(llama_description::jointName(i));
    js.position.push_back(s.q[i]);
    js.velocity.push_back(s.qd[i]);
    js.effort.push_back(sim_->appliedTorques()[i]);
  }
  joint_pub_.publish(js);

  tf_.sendTransform(transform("odom", "base_link", t, s.base_position, s.base_orientation));
  nav_msgs::Odometry odom;
  odom.header.stamp = ros::Time(t);
  odom.header.frame_id = "odom";
  odom.child_frame_id = "base_link";
  odom.pose.pose.position.x = s.base_position.x();
  odom.pose.pose.position.y = s.base_position.y();
  odom.pose.pose.position.z = s.base_position.z();
  odom.pose.pose.orientation.x = s.base_orientation.x();
  odom.pose.pose.orientation.y = s.base_orientation.y();
  odom.pose.pose.orientation.z = s.base_orientation.z();
  odom.pose.pose.orientation.w = s.base_orientation.w();
  // Twist in the child frame (REP-105 / nav_msgs convention).
  const Eigen::Vector3d v = s.base_orientation.conjugate() * s.base_linear_velocity;
  const Eigen::Vector3d w = s.base_orientation.conjugate() * s.base_angular_velocity;
  odom.twist.twist.linear.x = v.x();
  odom.twist.twist.linear.y = v.y();
  odom.twist.twist.linear.z = v.z();
  odom.twist.twist.angular.x = w.x();
  odom.twist.twist.angular.y = w.y();
  odom.twist.twist.angular.z = w.z();
  odom_pub_.publish(odom);
  power_pub_.publish(toPowerState(sim_->power(), sim_->energy(), t));
  llama_msgs::SimStatus status;
  status.header.stamp = ros::Time(t);
  status.collisions = static_cast<uint32_t>(sim_->collisions().size());
  status.fallen = sim_->fallen();
  status.fall_reason = sim_->fall().reason;
  status.fall_time = sim_->fallen() ? sim_->fall().time : 0.0;
  status.energy = sim_->energy();
  status.distance = distance_;
  status.strides = static_cast<uint32_t>(sim_->strides().size());
  status_pub_.publish(status);
  if (sim_->fallen() && !fall_reported_) {
    fall_reported_ = true;
    ROS_WARN_STREAM("llama_sim: the robot fell at t = " << sim_->fall().time << " s: " << sim_->fall().reason);
  }
}

void LlamaSimRos::spin() {
  const double dt = sim_->timeStep();
  const long publish_every = std::max(1L, std::lround(1.0 / (params_.publish_rate * dt)));
  const long clock_every = std::max(1L, std::lround(1.0 / (params_.clock_rate * dt)));
  const ros::WallTime wall_start = ros::WallTime::now();
  const double sim_start = sim_->time();
  publishClock();
  publishState();
  while (ros::ok()) {
    sim_->step();
    const Pose2D pose = sim_->pose();
    distance_ += std::hypot(pose.x - last_pose_.x, pose.y - last_pose_.y);
    last_pose_ = pose;
    if (sim_->stepCount() % clock_every == 0) publishClock();
    // Lockstep: publish at the boundary too, so that the tracker sees the pose the stride ended at.
    const bool boundary = boundary_time_ >= 0.0;
    if (sim_->stepCount() % publish_every != 0 && !boundary) continue;
    if (boundary) publishClock();
    publishState();
    ros::spinOnce();
    if (boundary) {
      waitForCommand(boundary_time_);
      boundary_time_ = -1.0;
    }
    if (params_.real_time_factor > 0.0) {
      const ros::WallTime due = wall_start + ros::WallDuration((sim_->time() - sim_start) / params_.real_time_factor);
      const ros::WallTime now = ros::WallTime::now();
      if (due > now) (due - now).sleep();
    }
  }
}

}  // namespace llama_bullet_sim
