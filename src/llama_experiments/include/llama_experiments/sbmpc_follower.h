#pragma once

#include <memory>
#include <string>
#include <vector>

#include "llama_bullet_sim/plan_follower.h"
#include "sbmpo_planner/sbmpc_tracker.h"

namespace llama_experiments {

using sbmpo_planner::Plan;
using sbmpo_planner::SbmpcTracker;
using sbmpo_planner::Status;
using sbmpo_planner::TrackerDecision;

/// The SBMPC tracker as llama_bullet_sim's PlanFollower, so that `llama_sim_run --tracker sbmpc`
/// runs the same loop as the tracker node.
class SbmpcFollower : public llama_bullet_sim::PlanFollower {
 public:
  /// Loads the stride model, the planner parameters (cost set to the plan's) and the tracker
  /// parameters named by @p options (installed defaults when empty), sets the scenario's map.
  Status initialize(const llama_bullet_sim::PlanFile& plan, const llama_bullet_sim::Scenario& scenario,
                    const llama_bullet_sim::FollowerOptions& options) override;
  std::array<llama_bullet_sim::GaitCommand, 2> begin(const llama_bullet_sim::Pose2D& pose) override;
  llama_bullet_sim::GaitCommand next(const llama_bullet_sim::Pose2D& measured,
                                     const llama_bullet_sim::StrideRecord& finished) override;
  const llama_bullet_sim::FollowerStatus& status() const override { return status_; }
  std::string name() const override { return "sbmpc"; }

  /// @pre initialize() succeeded.
  const SbmpcTracker& tracker() const { return *tracker_; }
  /// Every decision so far.
  const std::vector<TrackerDecision>& decisions() const { return decisions_; }

 private:
  std::unique_ptr<SbmpcTracker> tracker_;
  Plan plan_;
  std::vector<TrackerDecision> decisions_;
  llama_bullet_sim::FollowerStatus status_;
};

/// Command of a decision in the simulator's terms (kStandCommand when it stands).
llama_bullet_sim::GaitCommand toGaitCommand(const TrackerDecision& decision);

}  // namespace llama_experiments
