#pragma once

#include <actionlib/server/simple_action_server.h>
#include <geometry_msgs/PoseStamped.h>
#include <llama_msgs/SimStatus.h>
#include <llama_msgs/StridePlan.h>
#include <llama_msgs/StrideReport.h>
#include <move_base_msgs/MoveBaseAction.h>
#include <nav_msgs/OccupancyGrid.h>
#include <nav_msgs/Odometry.h>
#include <nav_msgs/Path.h>
#include <ros/ros.h>
#include <tf2_ros/buffer.h>
#include <tf2_ros/transform_listener.h>

#include <memory>
#include <optional>
#include <string>

#include "sbmpo_planner/goal_recorder.h"
#include "sbmpo_planner/goal_result.h"
#include "sbmpo_planner/model.h"
#include "sbmpo_planner/sbmpc_tracker.h"

namespace sbmpo_planner {

/// Parameters of sbmpc_tracker_node (private namespace).
struct TrackerRosParams {
  std::string planner_service = "/sbmpo_planner/make_stride_plan";  //!< ~planner_service
  std::string cost;                  //!< ~cost: energy or distance; empty: the planner's own
  std::string model_file;            //!< ~model_file: stride model; empty: the installed default
  std::string params_file;           //!< ~params_file: planner parameters; empty: config/sbmpo.yaml
  std::string tracker_params_file;   //!< ~tracker_params_file; empty: config/sbmpc_tracker.yaml
  std::string global_frame = "map";  //!< ~global_frame: frame of goals and plans
  double goal_tolerance = 0.5;       //!< ~goal_tolerance [m]: success radius (the planner's goal_tolerance)
  double stale_strides = 2.0;        //!< ~stale_strides: abort when odometry is older than this many strides
  double stale_min_s = 6.0;          //!< ~stale_min_s: ... and older than this [s of wall clock] (a loaded
                                     //!< machine may delay a decision; more than the sim's lockstep_timeout)
  /// ~real_time_factor of the simulator: wall-clock timeouts are divided by it (0: as 1).
  double real_time_factor = 1.0;
  double settle_time = 0.3;  //!< ~settle_time [s of sim time] standing still before planning
  double plan_timeout =
      10.0;  //!< ~plan_timeout [s of wall time] for the planner service and for a subscriber of the commands
  std::string result_file;    //!< ~result_file: write the goal's result JSON here, then exit
  std::string scenario_file;  //!< ~scenario_file: names the result; with auto_goal its goal is sent
  bool auto_goal = false;     //!< ~auto_goal: send the scenario's goal once everything is up
  Status validate() const;
};

/// Reads TrackerRosParams from @p pnh; bad values are errors naming the parameter.
Status loadParams(const ros::NodeHandle& pnh, TrackerRosParams* params);

/// The SBMPC tracker node: a move_base action server (move_base_msgs/MoveBaseAction, "move_base")
/// and /move_base_simple/goal. For a goal it waits until the robot stands still, asks the planner
/// node for a stride plan (~make_stride_plan), starts the robot on it and, driven by
/// /llama/stride reports, sends one llama_msgs/GaitCommand per stride on /llama/gait_command
/// (stamped with the report's stamp, which the simulator's lockstep mode waits for), corrected by
/// the SbmpcTracker core. It publishes feedback and ~executed_path, and ends the goal: succeeded
/// when /odom enters the goal disc; aborted with a reason when there is no plan, the robot fell
/// (/llama/sim_status), odometry is stale for more than ~stale_strides strides (wall clock), or the
/// tracker finds no way on; preempted on cancel or a new goal. Every end sends the stand command
/// (GaitCommand f = 0: one slowest straight stride, then stand). With ~result_file the result
/// JSON is written there and the node shuts down.
class SbmpcTrackerRos {
 public:
  SbmpcTrackerRos(ros::NodeHandle nh, ros::NodeHandle pnh);
  /// Loads parameters and the model, subscribes, starts the action server.
  Status init();

 private:
  enum class Phase { kIdle, kSettling, kRunning };
  using Server = actionlib::SimpleActionServer<move_base_msgs::MoveBaseAction>;

  void onGoal();
  void onPreempt();
  void onSimpleGoal(const geometry_msgs::PoseStamped::ConstPtr& msg);
  void onOdom(const nav_msgs::Odometry::ConstPtr& msg);
  void onStride(const llama_msgs::StrideReport::ConstPtr& msg);
  void onStatus(const llama_msgs::SimStatus::ConstPtr& msg);
  void onMap(const nav_msgs::OccupancyGrid::ConstPtr& msg);
  void onTimer(const ros::WallTimerEvent& event);

  /// Plans from the standing robot and starts it; false (goal ended) on failure.
  bool startGoal();
  void sendCommand(const GaitCommand& u, bool stand, const ros::Time& stamp);
  /// Stops the robot and ends the goal (answering the action server unless @p answer_server is
  /// false); the result is written once the recorder has the totals at @p end_time (or gave up).
  void endGoal(const std::string& outcome, const std::string& reason, double end_time, bool answer_server = true);
  void writeResult();
  /// Pose in the global frame of a pose in the odometry frame.
  Pose2D toGlobal(const Pose2D& odom_pose) const;
  void sendAutoGoal();

  ros::NodeHandle nh_, pnh_;
  TrackerRosParams params_;
  PlannerParams planner_params_;
  TrackerParams tracker_params_;
  std::shared_ptr<const Model> model_;
  std::unique_ptr<SbmpcTracker> tracker_;
  std::unique_ptr<Server> server_;
  tf2_ros::Buffer tf_buffer_;
  tf2_ros::TransformListener tf_listener_;
  ros::Subscriber odom_sub_, stride_sub_, status_sub_, map_sub_, simple_goal_sub_;
  ros::Publisher command_pub_, path_pub_, goal_pub_;
  ros::ServiceClient planner_client_;
  ros::WallTimer timer_;

  std::optional<OccupancyGrid> map_;
  std::string scenario_name_;
  std::optional<GoalRegion> scenario_goal_;
  bool auto_goal_sent_ = false;

  Phase phase_ = Phase::kIdle;
  GoalRegion goal_;
  Pose2D odom_to_global_;         //!< pose of the odometry frame in the global frame
  Pose2D pose_;                   //!< latest robot pose (global frame)
  double speed_ = 0.0;            //!< latest planar speed [m/s]
  double odom_time_ = -1.0;       //!< stamp of the latest odometry [s]
  ros::WallTime odom_wall_;       //!< when it arrived
  double last_stride_end_ = 0.0;  //!< [s] of sim time
  double settle_since_ = -1.0;    //!< [s] robot still since (sim time)
  ros::WallTime goal_wall_;       //!< when the current goal arrived
  /// [s] of wall time a goal that arrives before the first map waits for it (the latched map can
  /// reach a node that starts with the simulator after the first goal; CI's 2 loaded cores).
  static constexpr double kMapWait = 10.0;
  double command_time_ = 0.0;      //!< sim time the goal's first commands were sent [s]
  double running_duration_ = 0.4;  //!< duration of the running stride [s]
  /// Plans of the goal so far; a robot stood outside the goal region is planned for again.
  StandWatch stand_watch_;        //!< configured in init() (~settle_time), reset per goal
  GoalRecorder recorder_;         //!< the goal's result, written once its totals arrived
  nav_msgs::Path executed_path_;  //!< ~executed_path: the recorder's executed poses, stamped
};

}  // namespace sbmpo_planner
