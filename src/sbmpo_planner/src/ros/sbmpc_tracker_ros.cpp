#include "sbmpo_planner/ros/sbmpc_tracker_ros.h"

#include <llama_msgs/GaitCommand.h>
#include <llama_msgs/MakeStridePlan.h>
#include <tf2/utils.h>
#include <algorithm>

#include <cmath>

#include "llama_world/scenario.h"
#include "sbmpo_planner/plan_io.h"
#include "sbmpo_planner/ros/conversions.h"
#include "sbmpo_planner/stride_model_adapter.h"

namespace sbmpo_planner {
namespace {

template <typename T>
Status readParam(const ros::NodeHandle& nh, const std::string& key, T* value) {
  if (!nh.hasParam(key)) return Status::success();
  if (!nh.getParam(key, *value)) return Status::failure("parameter " + nh.resolveName(key) + " has the wrong type");
  return Status::success();
}

// The planner node's StridePlan as the core's Plan, toward @p goal (through the plan file's form,
// so that one function makes Plans of plans from elsewhere).
Status fromStridePlan(const llama_msgs::StridePlan& msg, const GoalRegion& goal, Plan* plan) {
  llama_world::PlanFile file;
  file.cost = msg.cost;
  file.status = msg.status;
  file.message = msg.message;
  file.planning_time_ms = msg.planning_time_ms;
  file.expansions = msg.expansions;
  file.start = llama_world::Pose2D{msg.start.x, msg.start.y, msg.start.theta};
  file.goal = llama_world::GoalRegion{goal.x, goal.y, goal.tolerance};
  file.predicted_distance_m = msg.predicted_distance;
  file.predicted_energy_J = msg.predicted_energy;
  file.predicted_duration_s = msg.predicted_duration;
  for (const llama_msgs::StridePlanElement& e : msg.strides) {
    file.strides.push_back({{e.f, e.dy}, {e.pose.x, e.pose.y, e.pose.theta}, e.duration, e.energy, e.distance});
  }
  return planFromPlanFile(file, llama_world::Scenario(), plan);
}

Pose2D compose(const Pose2D& frame, const Pose2D& local) {
  const double c = std::cos(frame.yaw), s = std::sin(frame.yaw);
  return {frame.x + c * local.x - s * local.y, frame.y + s * local.x + c * local.y, wrapAngle(frame.yaw + local.yaw)};
}

constexpr double kStillSpeed = 0.05;  // [m/s] below this the robot counts as standing still
constexpr int kMaxPlansPerGoal = 3;   // when the robot stands outside the goal region (StandWatch)

}  // namespace

Status TrackerRosParams::validate() const {
  CostKind kind;
  if (!cost.empty() && !parseCostKind(cost, &kind).ok())
    return Status::failure("~cost must be energy, distance or empty");
  if (global_frame.empty()) return Status::failure("~global_frame must not be empty");
  if (!(std::isfinite(goal_tolerance) && goal_tolerance > 0.0))
    return Status::failure("~goal_tolerance must be positive");
  if (!(std::isfinite(stale_strides) && stale_strides > 0.0)) return Status::failure("~stale_strides must be positive");
  if (!(std::isfinite(stale_min_s) && stale_min_s >= 0.0)) return Status::failure("~stale_min_s must be >= 0");
  if (!(std::isfinite(real_time_factor) && real_time_factor >= 0.0))
    return Status::failure("~real_time_factor must be >= 0");
  if (!(std::isfinite(settle_time) && settle_time >= 0.0)) return Status::failure("~settle_time must be >= 0");
  if (!(std::isfinite(plan_timeout) && plan_timeout > 0.0)) return Status::failure("~plan_timeout must be positive");
  if (auto_goal && scenario_file.empty()) return Status::failure("~auto_goal needs ~scenario_file");
  return Status::success();
}

Status loadParams(const ros::NodeHandle& pnh, TrackerRosParams* params) {
  TrackerRosParams p = *params;
  for (Status s :
       {readParam(pnh, "planner_service", &p.planner_service), readParam(pnh, "cost", &p.cost),
        readParam(pnh, "model_file", &p.model_file), readParam(pnh, "params_file", &p.params_file),
        readParam(pnh, "tracker_params_file", &p.tracker_params_file), readParam(pnh, "global_frame", &p.global_frame),
        readParam(pnh, "goal_tolerance", &p.goal_tolerance), readParam(pnh, "stale_strides", &p.stale_strides),
        readParam(pnh, "stale_min_s", &p.stale_min_s), readParam(pnh, "real_time_factor", &p.real_time_factor),
        readParam(pnh, "settle_time", &p.settle_time), readParam(pnh, "plan_timeout", &p.plan_timeout),
        readParam(pnh, "result_file", &p.result_file), readParam(pnh, "scenario_file", &p.scenario_file),
        readParam(pnh, "auto_goal", &p.auto_goal)}) {
    if (!s.ok()) return s;
  }
  const Status s = p.validate();
  if (!s.ok()) return s;
  *params = p;
  return Status::success();
}

SbmpcTrackerRos::SbmpcTrackerRos(ros::NodeHandle nh, ros::NodeHandle pnh)
    : nh_(std::move(nh)), pnh_(std::move(pnh)), tf_listener_(tf_buffer_) {}

Status SbmpcTrackerRos::init() {
  Status s = loadParams(pnh_, &params_);
  if (!s.ok()) return s;
  stand_watch_ = StandWatch(params_.settle_time, kMaxPlansPerGoal);
  s = loadPlannerParams(params_.params_file.empty() ? defaultParamsFile() : params_.params_file, &planner_params_);
  if (!s.ok()) return s;
  s = loadTrackerParams(params_.tracker_params_file.empty() ? defaultTrackerParamsFile() : params_.tracker_params_file,
                        &tracker_params_);
  if (!s.ok()) return s;
  std::shared_ptr<const StrideModelAdapter> model;
  s = StrideModelAdapter::load(params_.model_file.empty() ? defaultStrideModelFile() : params_.model_file,
                               planner_params_.propagation, &model);
  if (!s.ok()) return s;
  model_ = model;
  if (!params_.scenario_file.empty()) {
    llama_world::Scenario scenario;
    s = llama_world::loadScenario(params_.scenario_file, &scenario);
    if (!s.ok()) return s;
    scenario_name_ = scenario.name;
    scenario_goal_ = GoalRegion{scenario.goal.x, scenario.goal.y, scenario.goal.tolerance};
  }

  command_pub_ = nh_.advertise<llama_msgs::GaitCommand>("llama/gait_command", 10);
  path_pub_ = pnh_.advertise<nav_msgs::Path>("executed_path", 1, true);
  goal_pub_ = nh_.advertise<move_base_msgs::MoveBaseActionGoal>("move_base/goal", 1);
  // Odometry and totals come in bursts when the simulator runs as fast as it can: queues of 1 s at
  // 100 Hz, so that the goal check and the executed path see every sample.
  odom_sub_ = nh_.subscribe("odom", 100, &SbmpcTrackerRos::onOdom, this);
  stride_sub_ = nh_.subscribe("llama/stride", 100, &SbmpcTrackerRos::onStride, this);
  status_sub_ = nh_.subscribe("llama/sim_status", 100, &SbmpcTrackerRos::onStatus, this);
  map_sub_ = nh_.subscribe("map", 1, &SbmpcTrackerRos::onMap, this);
  simple_goal_sub_ = nh_.subscribe("move_base_simple/goal", 1, &SbmpcTrackerRos::onSimpleGoal, this);
  planner_client_ = nh_.serviceClient<llama_msgs::MakeStridePlan>(params_.planner_service);
  server_ = std::make_unique<Server>(nh_, "move_base", false);
  server_->registerGoalCallback([this] { onGoal(); });
  server_->registerPreemptCallback([this] { onPreempt(); });
  server_->start();
  timer_ = nh_.createWallTimer(ros::WallDuration(0.02), &SbmpcTrackerRos::onTimer, this);
  ROS_INFO_STREAM("sbmpc_tracker: move_base action ready; plans from " << params_.planner_service << ", model "
                                                                       << model_->describe()
                                                                       << (params_.auto_goal ? ", auto goal" : ""));
  return Status::success();
}

Pose2D SbmpcTrackerRos::toGlobal(const Pose2D& odom_pose) const { return compose(odom_to_global_, odom_pose); }

void SbmpcTrackerRos::onSimpleGoal(const geometry_msgs::PoseStamped::ConstPtr& msg) {
  // Like move_base: a topic goal becomes an action goal of our own server.
  move_base_msgs::MoveBaseActionGoal goal;
  goal.header.stamp = ros::Time::now();
  goal.goal_id.stamp = goal.header.stamp;
  static int counter = 0;
  goal.goal_id.id = "move_base_simple-" + std::to_string(++counter) + "-" + std::to_string(goal.header.stamp.toSec());
  goal.goal.target_pose = *msg;
  goal_pub_.publish(goal);
}

void SbmpcTrackerRos::sendAutoGoal() {
  auto msg = boost::make_shared<geometry_msgs::PoseStamped>();
  msg->header.frame_id = params_.global_frame;
  msg->header.stamp = ros::Time::now();
  msg->pose.position.x = scenario_goal_->x;
  msg->pose.position.y = scenario_goal_->y;
  msg->pose.orientation.w = 1.0;
  ROS_INFO_STREAM("sbmpc_tracker: sending the goal of scenario '" << scenario_name_ << "' (" << scenario_goal_->x
                                                                  << ", " << scenario_goal_->y << ")");
  onSimpleGoal(msg);
  auto_goal_sent_ = true;
}

void SbmpcTrackerRos::onGoal() {
  if (recorder_.pending()) writeResult();
  const bool was_running = phase_ == Phase::kRunning;
  if (was_running) {
    // acceptNewGoal() below preempts the server's goal; close our books on it first.
    endGoal("preempted", "a new goal was received", ros::Time::now().toSec(), false);
    if (recorder_.pending()) writeResult();
  }
  const move_base_msgs::MoveBaseGoal::ConstPtr goal = server_->acceptNewGoal();
  const geometry_msgs::PoseStamped& target = goal->target_pose;
  recorder_.start(scenario_name_, params_.cost);
  executed_path_ = nav_msgs::Path();
  executed_path_.header.frame_id = params_.global_frame;
  const double start_time = ros::Time::now().toSec();
  stand_watch_.reset();
  tracker_.reset();
  // A goal in another frame (rviz's fixed frame, odom) is moved into the global frame once, as
  // move_base does.
  geometry_msgs::Pose in_global;
  const Status in_frame = poseInFrame(tf_buffer_, target, params_.global_frame, kPoseTransformTimeout, &in_global);
  if (!in_frame.ok()) {
    phase_ = Phase::kRunning;  // so that endGoal() answers the server
    endGoal("aborted", "goal: " + in_frame.error, start_time);
    return;
  }
  double tolerance = params_.goal_tolerance;
  if (scenario_goal_ &&
      std::hypot(in_global.position.x - scenario_goal_->x, in_global.position.y - scenario_goal_->y) < 1e-6) {
    tolerance = scenario_goal_->tolerance;
  }
  goal_ = {in_global.position.x, in_global.position.y, tolerance};
  settle_since_ = -1.0;
  phase_ = Phase::kSettling;
  odom_wall_ = goal_wall_ = ros::WallTime::now();
  ROS_INFO_STREAM("sbmpc_tracker: goal (" << goal_.x << ", " << goal_.y << ") within " << goal_.tolerance << " m"
                                          << (was_running ? ", waiting for the robot to stand" : ""));
}

void SbmpcTrackerRos::onPreempt() {
  // A new goal also raises a preempt request; onGoal() handles that case.
  if (server_->isNewGoalAvailable() || phase_ == Phase::kIdle) return;
  endGoal("preempted", "canceled", ros::Time::now().toSec());
}

bool SbmpcTrackerRos::startGoal() {
  if (!map_) {
    endGoal("aborted", "no plan: no map received on " + nh_.resolveName("map"), odom_time_);
    return false;
  }
  try {
    const geometry_msgs::TransformStamped t =
        tf_buffer_.lookupTransform(params_.global_frame, "odom", ros::Time(0), ros::Duration(0.5));
    odom_to_global_ = {t.transform.translation.x, t.transform.translation.y, tf2::getYaw(t.transform.rotation)};
  } catch (const tf2::TransformException& e) {
    ROS_WARN_STREAM("sbmpc_tracker: no " << params_.global_frame << " -> odom transform (" << e.what()
                                         << "), taking them as the same frame");
    odom_to_global_ = Pose2D();
  }
  // Already there: succeed at once, as move_base does, instead of asking for a plan of no strides.
  if (goal_.contains(pose_.x, pose_.y)) {
    endGoal("succeeded", "already in the goal region", odom_time_);
    return false;
  }
  // A publisher drops what it sends before a subscriber has connected. Launched together with the
  // simulator, a plan can be ready before the simulator's subscription is: the commands were
  // lost and the robot stood until the run timed out (found in a batch of runs on a loaded machine).
  const ros::WallTime connect_deadline = ros::WallTime::now() + ros::WallDuration(params_.plan_timeout);
  while (ros::ok() && command_pub_.getNumSubscribers() == 0 && ros::WallTime::now() < connect_deadline) {
    ros::WallDuration(0.005).sleep();
  }
  if (command_pub_.getNumSubscribers() == 0) {
    endGoal("aborted", "nobody subscribes to " + command_pub_.getTopic() + " (is the simulator running?)", odom_time_);
    return false;
  }
  llama_msgs::MakeStridePlan srv;
  srv.request.start = poseStamped(pose_, params_.global_frame, ros::Time::now());
  srv.request.goal = poseStamped({goal_.x, goal_.y, 0.0}, params_.global_frame, ros::Time::now());
  srv.request.cost = params_.cost;
  // The plan must end in the goal region this goal succeeds in (the planner's own goal_tolerance
  // may be larger: a plan ending between the two radii left the robot running past its end), and
  // deep enough inside it that the tracker's cross-track error does not carry the robot past it
  // (TrackerParams::goal_margin; the tracker plans again to the same region).
  srv.request.tolerance = static_cast<float>(planningRegion(goal_, tracker_params_.goal_margin).tolerance);
  if (!planner_client_.waitForExistence(ros::Duration(params_.plan_timeout)) || !planner_client_.call(srv)) {
    endGoal("aborted", "no plan: the planner service " + params_.planner_service + " did not answer", odom_time_);
    return false;
  }
  odom_wall_ = ros::WallTime::now();  // the call blocked the callbacks
  const llama_msgs::StridePlan& sp = srv.response.plan;
  stand_watch_.planned();
  const bool first_plan = stand_watch_.plans() == 1;
  if (first_plan) {  // the goal's prediction is its first plan's
    recorder_.firstPlanAnswered(sp.cost, sp.planning_time_ms, sp.predicted_distance, sp.predicted_energy,
                                sp.predicted_duration);
  }
  Plan plan;
  Status s = fromStridePlan(sp, goal_, &plan);
  if (!srv.response.success || !s.ok() || plan.strides.empty()) {
    endGoal("aborted", "no plan: " + (s.ok() ? srv.response.message : s.error), odom_time_);
    return false;
  }
  if (first_plan) {
    recorder_.firstPlanAccepted(plan);
  } else if (tracker_) {
    recorder_.replanned(tracker_->stats());
  }
  PlannerParams pp = planner_params_;
  s = parseCostKind(sp.cost, &pp.cost);
  std::array<GaitCommand, 2> first;
  if (s.ok()) s = SbmpcTracker::create(pp, tracker_params_, model_, &tracker_);
  if (s.ok()) s = tracker_->setMap(*map_);
  if (s.ok()) s = tracker_->start(plan, &first);
  if (!s.ok()) {
    endGoal("aborted", "tracker: " + s.error, odom_time_);
    return false;
  }
  odom_wall_ = ros::WallTime::now();
  const ros::Time now = ros::Time::now();
  command_time_ = now.toSec();
  sendCommand(first[0], false, now);
  sendCommand(first[1], false, now);
  running_duration_ = 1.0 / first[0].f;
  phase_ = Phase::kRunning;
  ROS_INFO_STREAM("sbmpc_tracker: " << sp.cost << " plan of " << plan.strides.size() << " strides, "
                                    << sp.predicted_distance << " m, " << sp.predicted_energy
                                    << " J predicted, planned in " << sp.planning_time_ms << " ms");
  return true;
}

void SbmpcTrackerRos::sendCommand(const GaitCommand& u, bool stand, const ros::Time& stamp) {
  llama_msgs::GaitCommand msg;
  msg.header.stamp = stamp;
  msg.f = stand ? 0.0 : u.f;  // f = 0: stand (one slowest straight stride, then stand)
  msg.dy = stand ? 0.0 : u.dy;
  command_pub_.publish(msg);
}

void SbmpcTrackerRos::onOdom(const nav_msgs::Odometry::ConstPtr& msg) {
  const Pose2D local{msg->pose.pose.position.x, msg->pose.pose.position.y, tf2::getYaw(msg->pose.pose.orientation)};
  pose_ = toGlobal(local);
  speed_ = std::hypot(msg->twist.twist.linear.x, msg->twist.twist.linear.y);
  odom_time_ = msg->header.stamp.toSec();
  odom_wall_ = ros::WallTime::now();
  if (phase_ != Phase::kRunning) return;
  const bool reached = goal_.contains(pose_.x, pose_.y);
  if (recorder_.odometry(pose_, reached)) {
    executed_path_.poses.push_back(poseStamped(pose_, params_.global_frame, msg->header.stamp));
    executed_path_.header.stamp = msg->header.stamp;
    path_pub_.publish(executed_path_);
  }
  if (reached) endGoal("succeeded", "reached the goal region", odom_time_);
}

void SbmpcTrackerRos::onStride(const llama_msgs::StrideReport::ConstPtr& msg) {
  last_stride_end_ = msg->header.stamp.toSec();
  if (phase_ != Phase::kRunning || !tracker_) return;
  const double start = msg->header.stamp.toSec() - msg->duration;
  if (start < command_time_ - 1e-6) return;  // a stride from before this goal's commands
  const int strides = recorder_.stride(start);
  const Pose2D measured = toGlobal({msg->end_pose.x, msg->end_pose.y, msg->end_pose.theta});
  const TrackerDecision d = tracker_->next(measured, {msg->f, msg->dy});
  ROS_DEBUG_STREAM("sbmpc_tracker: stride "
                   << strides << " at (" << measured.x << ", " << measured.y << ", " << measured.yaw << "), predicted ("
                   << d.predicted.x << ", " << d.predicted.y << ", " << d.predicted.yaw << "), cross-track "
                   << d.cross_track_error << " m, heading error " << d.heading_error << " rad, " << toString(d.action)
                   << " plan stride " << d.stride << ": f " << d.control.f << " DY " << d.control.dy);
  sendCommand(d.control, d.stand, msg->header.stamp);
  running_duration_ = 1.0 / tracker_->running().f;
  move_base_msgs::MoveBaseFeedback feedback;
  feedback.base_position = poseStamped(pose_, params_.global_frame, msg->header.stamp);
  server_->publishFeedback(feedback);
  if (d.action == TrackerAction::kFailed) {
    endGoal("aborted", "no way on: " + d.message, msg->header.stamp.toSec());
  } else if (d.action == TrackerAction::kRepaired || d.action == TrackerAction::kResolved) {
    ROS_INFO_STREAM("sbmpc_tracker: " << toString(d.action) << ": " << d.message);
  }
}

void SbmpcTrackerRos::onStatus(const llama_msgs::SimStatus::ConstPtr& msg) {
  recorder_.simStatus({{msg->header.stamp.toSec(), msg->energy, msg->distance},
                       static_cast<int>(msg->collisions),
                       static_cast<bool>(msg->fallen),
                       msg->fall_time});
  if (phase_ != Phase::kIdle && msg->fallen) {
    endGoal("aborted", "robot fell: " + msg->fall_reason,
            msg->fall_time > 0.0 ? msg->fall_time : msg->header.stamp.toSec());
  }
}

void SbmpcTrackerRos::onMap(const nav_msgs::OccupancyGrid::ConstPtr& msg) {
  OccupancyGrid grid;
  const Status s = fromMsg(*msg, &grid);
  if (!s.ok()) {
    ROS_ERROR_STREAM("sbmpc_tracker: map refused: " << s.error);
    return;
  }
  map_ = grid;
  if (phase_ == Phase::kRunning && tracker_) {
    const Status u = tracker_->updateMap(grid);
    if (!u.ok()) ROS_WARN_STREAM("sbmpc_tracker: map update refused: " << u.error);
  }
}

void SbmpcTrackerRos::onTimer(const ros::WallTimerEvent& /*event*/) {
  if (recorder_.due(ros::WallTime::now().toSec())) writeResult();
  if (params_.auto_goal && !auto_goal_sent_ && map_ && odom_time_ >= 0.0 && recorder_.hasStatus() &&
      planner_client_.exists()) {
    sendAutoGoal();
  }
  if (phase_ == Phase::kIdle) return;
  // Odometry older than stale_strides strides of wall-clock time (at the simulator's pace), and
  // older than stale_min_s.
  const double pace = params_.real_time_factor > 0.0 ? params_.real_time_factor : 1.0;
  const double stale = (ros::WallTime::now() - odom_wall_).toSec();
  if (stale > std::max(params_.stale_strides * running_duration_ / pace, params_.stale_min_s)) {
    endGoal("aborted",
            "odometry stale for " + std::to_string(stale) + " s (more than " + std::to_string(params_.stale_strides) +
                " strides)",
            odom_time_);
    return;
  }
  if (phase_ == Phase::kRunning && tracker_ && tracker_->stopped()) {
    // The tracker stood the robot for the goal region it predicted; the odometry ends the goal
    // when the trunk enters the region. A robot that stands still outside it approaches again.
    const bool still = speed_ < kStillSpeed && odom_time_ >= last_stride_end_;
    const StandWatch::Action a = stand_watch_.update(odom_time_, still, goal_.contains(pose_.x, pose_.y));
    const double off = std::hypot(pose_.x - goal_.x, pose_.y - goal_.y);
    if (a == StandWatch::Action::kAbort) {
      endGoal("aborted",
              "the robot stands " + std::to_string(off) + " m from the goal, outside its " +
                  std::to_string(goal_.tolerance) + " m, after " + std::to_string(stand_watch_.plans()) + " plans",
              odom_time_);
    } else if (a == StandWatch::Action::kPlanAgain) {
      ROS_WARN_STREAM("sbmpc_tracker: the robot stands " << off << " m from the goal, outside its " << goal_.tolerance
                                                         << " m: planning again from here");
      startGoal();
    }
    return;
  }
  if (phase_ == Phase::kSettling) {
    // Plan from a robot that stands still: after the last stride, for settle_time of sim time.
    if (speed_ >= kStillSpeed || odom_time_ < last_stride_end_) {
      settle_since_ = -1.0;
      return;
    }
    if (settle_since_ < 0.0) settle_since_ = odom_time_;
    if (odom_time_ - settle_since_ < params_.settle_time) return;
    // No map yet: wait for it (a while), then startGoal() aborts naming the topic.
    if (!map_ && ros::WallTime::now() - goal_wall_ < ros::WallDuration(kMapWait)) {
      ROS_INFO_STREAM_ONCE("sbmpc_tracker: waiting for the map on " << nh_.resolveName("map"));
      return;
    }
    startGoal();
  }
}

void SbmpcTrackerRos::endGoal(const std::string& outcome, const std::string& reason, double end_time,
                              bool answer_server) {
  if (phase_ == Phase::kIdle) return;
  const bool was_running = phase_ == Phase::kRunning && tracker_;
  if (was_running) sendCommand({}, true, ros::Time::now());
  phase_ = Phase::kIdle;
  if (answer_server && server_->isActive()) {
    move_base_msgs::MoveBaseResult r;
    if (outcome == "succeeded") {
      server_->setSucceeded(r, reason);
    } else if (outcome == "preempted") {
      server_->setPreempted(r, reason);
    } else {
      server_->setAborted(r, reason);
    }
  }
  recorder_.end(outcome, reason, end_time, ros::WallTime::now().toSec(), tracker_ ? &tracker_->stats() : nullptr);
  ROS_INFO_STREAM("sbmpc_tracker: goal " << outcome << ": " << reason);
}

void SbmpcTrackerRos::writeResult() {
  const GoalResult& result = recorder_.finish();
  ROS_INFO_STREAM("sbmpc_tracker: " << result.outcome << ", " << result.strides << " strides, " << result.distance_m
                                    << " m, " << result.energy_J << " J, " << result.duration_s << " s (predicted "
                                    << result.predicted_distance_m << " m, " << result.predicted_energy_J << " J), "
                                    << result.corrections << " corrections, " << result.replans << " replans, "
                                    << result.collisions << " collisions");
  if (params_.result_file.empty()) return;
  const Status s = writeJsonFile(params_.result_file, toJson(result));
  if (!s.ok()) ROS_ERROR_STREAM("sbmpc_tracker: " << s.error);
  ROS_INFO_STREAM("sbmpc_tracker: result written to " << params_.result_file << "; shutting down");
  ros::shutdown();
}

}  // namespace sbmpo_planner
