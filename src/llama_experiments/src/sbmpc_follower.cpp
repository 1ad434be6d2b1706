#include "llama_experiments/sbmpc_follower.h"

#include "llama_bullet_sim/start_stop_controller.h"
#include "sbmpo_planner/plan_io.h"
#include "sbmpo_planner/stride_model_adapter.h"

namespace llama_experiments {

// The planner's vocabulary, in this file only.
using namespace sbmpo_planner;  // NOLINT(build/namespaces)

llama_bullet_sim::GaitCommand toGaitCommand(const TrackerDecision& decision) {
  return decision.stand ? llama_bullet_sim::kStandCommand
                        : llama_bullet_sim::GaitCommand{decision.control.f, decision.control.dy};
}

Status SbmpcFollower::initialize(const llama_bullet_sim::PlanFile& plan, const llama_bullet_sim::Scenario& scenario,
                                 const llama_bullet_sim::FollowerOptions& options) {
  PlannerParams planner_params;
  const std::string params_file = options.params_file.empty() ? defaultParamsFile() : options.params_file;
  Status s = loadPlannerParams(params_file, &planner_params);
  if (!s.ok()) return s;
  (void)parseCostKind(plan.cost, &planner_params.cost);  // a plan of an unknown cost keeps the config's
  TrackerParams tracker_params;
  const std::string tracker_file =
      options.tracker_params_file.empty() ? defaultTrackerParamsFile() : options.tracker_params_file;
  s = loadTrackerParams(tracker_file, &tracker_params);
  if (!s.ok()) return s;
  std::shared_ptr<const StrideModelAdapter> model;
  s = StrideModelAdapter::load(options.model_file.empty() ? defaultStrideModelFile() : options.model_file,
                               planner_params.propagation, &model);
  if (!s.ok()) return s;
  s = SbmpcTracker::create(planner_params, tracker_params, model, &tracker_);
  if (!s.ok()) return s;
  s = tracker_->setMap(problemFromScenario(scenario).grid);
  if (!s.ok()) return Status::failure(scenario.file + ": " + s.error);
  s = planFromPlanFile(plan, scenario, &plan_);
  if (!s.ok()) return s;
  if (!plan_.found() || plan_.strides.empty())
    return Status::failure("the plan has no strides (status " + plan.status + ")");
  decisions_.clear();
  status_ = llama_bullet_sim::FollowerStatus();
  return Status::success();
}

std::array<llama_bullet_sim::GaitCommand, 2> SbmpcFollower::begin(const llama_bullet_sim::Pose2D& /*pose*/) {
  std::array<GaitCommand, 2> first;
  const Status s = tracker_->start(plan_, &first);
  if (!s.ok()) {
    status_.failed = true;
    status_.reason = s.error;
    return {llama_bullet_sim::kStandCommand, llama_bullet_sim::kStandCommand};
  }
  return {llama_bullet_sim::GaitCommand{first[0].f, first[0].dy},
          llama_bullet_sim::GaitCommand{first[1].f, first[1].dy}};
}

llama_bullet_sim::GaitCommand SbmpcFollower::next(const llama_bullet_sim::Pose2D& measured,
                                                  const llama_bullet_sim::StrideRecord& finished) {
  if (status_.failed) return llama_bullet_sim::kStandCommand;
  const TrackerDecision d =
      tracker_->next({measured.x, measured.y, wrapAngle(measured.yaw)}, {finished.f, finished.dy});
  decisions_.push_back(d);
  const TrackerStats& st = tracker_->stats();
  status_.decisions = st.decisions;
  status_.corrections = st.corrections;
  status_.replans = st.repairs + st.resolves;
  status_.late_commands = st.late_commands;
  if (d.action == TrackerAction::kFailed) {
    status_.failed = true;
    status_.reason = d.message;
  }
  return toGaitCommand(d);
}

}  // namespace llama_experiments
