#pragma once

#include <deque>
#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include "sbmpo_planner/types.h"

namespace sbmpo_planner {

/// The simulation's running totals at one instant (the energy and distance of llama_msgs/SimStatus).
struct TotalsSample {
  double time = 0.0;      //!< [s] of sim time
  double energy = 0.0;    //!< [J] since the simulation started
  double distance = 0.0;  //!< [m] since the simulation started
};

/// The recent totals, interpolated linearly in time: the tracker measures a goal's window
/// (first commanded stride to the goal's end) from the simulator's running totals, which arrive
/// at their own rate.
class TotalsHistory {
 public:
  /// Appends a sample (times must not decrease; an older one is ignored); keeps @p span seconds.
  void add(const TotalsSample& s, double span = 120.0);
  /// Totals at @p time: interpolated between the samples around it, the first or last one
  /// outside them. False when empty.
  bool at(double time, TotalsSample* out) const;
  bool empty() const { return samples_.empty(); }
  const TotalsSample& latest() const { return samples_.back(); }
  void clear() { samples_.clear(); }

 private:
  std::deque<TotalsSample> samples_;
};

/// The tracker stands the robot when it predicts the goal region at the end of the running stride,
/// and the goal ends when the trunk enters the region; a robot that passed beside its prediction
/// stands outside. StandWatch decides, sample by sample of odometry while the robot is stood, when
/// to plan the goal again from where it stands, and when to give up.
class StandWatch {
 public:
  enum class Action { kWait, kPlanAgain, kAbort };
  /// @p settle_time [s of sim time] standing still before acting; @p max_plans plans per goal.
  StandWatch(double settle_time, int max_plans) : settle_time_(settle_time), max_plans_(max_plans) {}
  StandWatch() = default;  //!< acts at once and allows no plan: assign a configured one before use
  /// A new goal: no plan yet.
  void reset() {
    plans_ = 0;
    since_ = -1.0;
  }
  /// A plan of the goal was made (the first one included).
  void planned() {
    ++plans_;
    since_ = -1.0;
  }
  /// One sample at @p time: whether the robot stands still, and whether it is inside the region.
  /// kPlanAgain after settle_time standing still outside the region while fewer than max_plans
  /// plans were made, kAbort once max_plans were; kWait otherwise (moving, inside, settling).
  Action update(double time, bool still, bool in_region);
  int plans() const { return plans_; }

 private:
  double settle_time_ = 0.0;
  int max_plans_ = 0;
  int plans_ = 0;
  double since_ = -1.0;  //!< standing still outside the region since [s]
};

/// What the tracker reports when a goal ends (the result JSON of docs/navigation.md).
struct GoalResult {
  std::string scenario;
  std::string cost;
  std::string outcome = "aborted";  //!< "succeeded", "aborted" or "preempted"
  std::string reason;
  bool reached_goal = false;
  int collisions = 0;  //!< robot-obstacle contacts during the goal
  bool fell = false;
  int strides = 0;          //!< finished strides of the goal
  double distance_m = 0.0;  //!< from the first commanded stride to the goal's end
  double energy_J = 0.0;
  double duration_s = 0.0;
  double planning_time_ms = 0.0;
  double predicted_distance_m = 0.0;
  double predicted_energy_J = 0.0;
  double predicted_duration_s = 0.0;
  int replans = 0;
  int corrections = 0;
  std::vector<Pose2D> planned;   //!< plan start and stride ends
  std::vector<Pose2D> executed;  //!< executed path
};

/// The JSON object: scenario, cost, outcome, reason, reached_goal, collisions, fell, strides,
/// distance_m, energy_J, duration_s, planning_time_ms, predicted {distance_m, energy_J,
/// duration_s}, replans, corrections, planned [[x, y], ...], executed [[x, y], ...].
nlohmann::json toJson(const GoalResult& result);

}  // namespace sbmpo_planner
