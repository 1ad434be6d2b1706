#pragma once

#include <string>

#include "sbmpo_planner/goal_result.h"
#include "sbmpo_planner/planner.h"
#include "sbmpo_planner/sbmpc_tracker.h"

namespace sbmpo_planner {

/// The simulator's status at one instant (llama_msgs/SimStatus without ROS).
struct SimSample {
  TotalsSample totals;  //!< the status' stamp and running totals
  int collisions = 0;   //!< robot-obstacle contacts since the simulation started
  bool fallen = false;
  double fall_time = 0.0;  //!< [s] of sim time the robot fell
};

/// Records one goal's result (GoalResult) for the tracker node: fed at the goal's start, its plans,
/// strides, odometry, the simulator's status and its end, it measures the window from the first
/// commanded stride to the end from the simulator's running totals, which arrive at their own rate
/// and may lag the end (due() says when the totals at the end have arrived, or waited long enough).
class GoalRecorder {
 public:
  /// [s] of wall time the result waits at most for the totals at the goal's end.
  static constexpr double kTotalsWait = 2.0;

  /// A status of the simulator (stamps must not decrease for the totals; an older one only updates
  /// the flags).
  void simStatus(const SimSample& s);
  /// Whether a status arrived.
  bool hasStatus() const { return have_status_; }

  /// A new goal: an empty result named @p scenario and @p cost; collisions count from now on.
  void start(const std::string& scenario, const std::string& cost);
  /// The answer to the goal's first plan request: its prediction (recorded even if the plan is refused).
  void firstPlanAnswered(const std::string& cost, double planning_time_ms, double distance_m, double energy_J,
                         double duration_s);
  /// The goal's first plan was accepted: its start and stride ends are the planned path.
  void firstPlanAccepted(const Plan& plan);
  /// A later plan was accepted: the replaced approach's tracker's replans and corrections add up,
  /// and the new plan counts as one replan.
  void replanned(const TrackerStats& earlier);
  /// A commanded stride of the goal that started at @p start [s of sim time] finished; returns the
  /// goal's finished strides.
  int stride(double start);
  /// Odometry of the running goal at @p pose; @p reached: inside the goal region. True when the pose
  /// was added to the executed path (every 5 cm, and the pose the goal succeeds at).
  bool odometry(const Pose2D& pose, bool reached);
  /// The goal ended at @p end_time [s of sim time], @p wall_time [s of wall time]; @p stats of the
  /// current approach's tracker (nullptr: none). The result is pending until finish().
  void end(const std::string& outcome, const std::string& reason, double end_time, double wall_time,
           const TrackerStats* stats);

  /// An ended goal's result waits for finish().
  bool pending() const { return pending_; }
  /// Pending, and the totals at the end have arrived or kTotalsWait passed since the end (@p wall_time).
  bool due(double wall_time) const;
  /// The result, with the window's energy, distance and duration from the totals; no longer pending.
  const GoalResult& finish();
  const GoalResult& result() const { return result_; }

 private:
  GoalResult result_;
  TotalsHistory totals_;
  SimSample status_;  //!< the latest status
  bool have_status_ = false;
  int collisions_at_start_ = 0;
  double first_stride_start_ = -1.0;                   //!< sim time the goal's first stride began [s]
  int earlier_replans_ = 0, earlier_corrections_ = 0;  //!< of the earlier approaches' trackers
  bool pending_ = false;                               //!< waiting for the totals at end_time_
  double end_time_ = 0.0;                              //!< [s] of sim time
  double end_wall_ = 0.0;                              //!< [s] of wall time
};

}  // namespace sbmpo_planner
