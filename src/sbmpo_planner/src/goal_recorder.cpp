#include "sbmpo_planner/goal_recorder.h"

#include <cmath>

namespace sbmpo_planner {

void GoalRecorder::simStatus(const SimSample& s) {
  status_ = s;
  have_status_ = true;
  totals_.add(s.totals);
}

void GoalRecorder::start(const std::string& scenario, const std::string& cost) {
  result_ = GoalResult();
  result_.scenario = scenario;
  result_.cost = cost;
  first_stride_start_ = -1.0;
  collisions_at_start_ = have_status_ ? status_.collisions : 0;
  earlier_replans_ = earlier_corrections_ = 0;
}

void GoalRecorder::firstPlanAnswered(const std::string& cost, double planning_time_ms, double distance_m,
                                     double energy_J, double duration_s) {
  result_.cost = cost;
  result_.planning_time_ms = planning_time_ms;
  result_.predicted_distance_m = distance_m;
  result_.predicted_energy_J = energy_J;
  result_.predicted_duration_s = duration_s;
}

void GoalRecorder::firstPlanAccepted(const Plan& plan) {
  result_.planned.assign(1, plan.start);
  for (const PlannedStride& st : plan.strides) result_.planned.push_back(st.end);
}

void GoalRecorder::replanned(const TrackerStats& earlier) {
  earlier_replans_ += earlier.repairs + earlier.resolves + 1;  // + this plan
  earlier_corrections_ += earlier.corrections;
}

int GoalRecorder::stride(double start) {
  if (first_stride_start_ < 0.0) first_stride_start_ = start;
  return ++result_.strides;
}

bool GoalRecorder::odometry(const Pose2D& pose, bool reached) {
  if (reached) result_.reached_goal = true;
  std::vector<Pose2D>& poses = result_.executed;
  // Every 5 cm, and the pose the goal succeeds at (so that the path ends inside the goal region).
  if (!poses.empty() && !reached && std::hypot(poses.back().x - pose.x, poses.back().y - pose.y) < 0.05) return false;
  poses.push_back(pose);
  return true;
}

void GoalRecorder::end(const std::string& outcome, const std::string& reason, double end_time, double wall_time,
                       const TrackerStats* stats) {
  result_.outcome = outcome;
  result_.reason = reason;
  result_.fell = have_status_ && status_.fallen;
  result_.collisions = have_status_ ? status_.collisions - collisions_at_start_ : 0;
  if (stats) {
    result_.replans = earlier_replans_ + stats->repairs + stats->resolves;
    result_.corrections = earlier_corrections_ + stats->corrections;
  }
  end_time_ = end_time;
  end_wall_ = wall_time;
  pending_ = true;
}

bool GoalRecorder::due(double wall_time) const {
  return pending_ && ((have_status_ && status_.totals.time >= end_time_ - 1e-9) || wall_time - end_wall_ > kTotalsWait);
}

const GoalResult& GoalRecorder::finish() {
  pending_ = false;
  TotalsSample end, begin;
  if (first_stride_start_ >= 0.0 && totals_.at(end_time_, &end) && totals_.at(first_stride_start_, &begin)) {
    result_.energy_J = end.energy - begin.energy;
    result_.distance_m = end.distance - begin.distance;
    result_.duration_s = end_time_ - first_stride_start_;
  }
  // The fall flag as of the goal's end, now that the totals up to it arrived.
  result_.fell = result_.fell || (have_status_ && status_.fallen && status_.fall_time <= end_time_ + 1e-9);
  return result_;
}

}  // namespace sbmpo_planner
