#include "sbmpo_planner/goal_result.h"

#include <algorithm>

namespace sbmpo_planner {

void TotalsHistory::add(const TotalsSample& s, double span) {
  if (!samples_.empty() && s.time < samples_.back().time) return;
  samples_.push_back(s);
  while (samples_.size() > 2 && samples_.front().time < s.time - span) samples_.pop_front();
}

bool TotalsHistory::at(double time, TotalsSample* out) const {
  if (samples_.empty()) return false;
  if (time <= samples_.front().time) {
    *out = samples_.front();
  } else if (time >= samples_.back().time) {
    *out = samples_.back();
  } else {
    const auto hi = std::lower_bound(samples_.begin(), samples_.end(), time,
                                     [](const TotalsSample& s, double t) { return s.time < t; });
    const auto lo = hi - 1;
    const double w = hi->time > lo->time ? (time - lo->time) / (hi->time - lo->time) : 1.0;
    *out = {time, lo->energy + w * (hi->energy - lo->energy), lo->distance + w * (hi->distance - lo->distance)};
  }
  out->time = time;
  return true;
}

namespace {
nlohmann::json points(const std::vector<Pose2D>& poses) {
  nlohmann::json list = nlohmann::json::array();
  for (const Pose2D& s : poses) list.push_back({s.x, s.y});
  return list;
}
}  // namespace

nlohmann::json toJson(const GoalResult& r) {
  return {{"scenario", r.scenario},
          {"cost", r.cost},
          {"outcome", r.outcome},
          {"reason", r.reason},
          {"reached_goal", r.reached_goal},
          {"collisions", r.collisions},
          {"fell", r.fell},
          {"strides", r.strides},
          {"distance_m", r.distance_m},
          {"energy_J", r.energy_J},
          {"duration_s", r.duration_s},
          {"planning_time_ms", r.planning_time_ms},
          {"predicted",
           {{"distance_m", r.predicted_distance_m},
            {"energy_J", r.predicted_energy_J},
            {"duration_s", r.predicted_duration_s}}},
          {"replans", r.replans},
          {"corrections", r.corrections},
          {"planned", points(r.planned)},
          {"executed", points(r.executed)}};
}

StandWatch::Action StandWatch::update(double time, bool still, bool in_region) {
  if (!still || in_region) {
    since_ = -1.0;
    return Action::kWait;
  }
  if (since_ < 0.0) since_ = time;
  if (time - since_ < settle_time_) return Action::kWait;
  since_ = -1.0;
  return plans_ >= max_plans_ ? Action::kAbort : Action::kPlanAgain;
}

}  // namespace sbmpo_planner
