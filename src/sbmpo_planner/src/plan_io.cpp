#include "sbmpo_planner/plan_io.h"

#include <fstream>

#include "llama_description/files.h"
#include "llama_world/plan_file.h"

namespace sbmpo_planner {

PlanningProblem problemFromScenario(const llama_world::Scenario& scenario) {
  PlanningProblem p;
  p.name = scenario.name;
  p.grid = llama_world::rasterize(scenario);
  p.start = {scenario.start.x, scenario.start.y, wrapAngle(scenario.start.yaw)};
  p.goal = {scenario.goal.x, scenario.goal.y, scenario.goal.tolerance};
  return p;
}

Status parsePlanStatus(const std::string& text, PlanStatus* out) {
  for (PlanStatus s : {PlanStatus::kExact, PlanStatus::kApproximate, PlanStatus::kTimeout, PlanStatus::kNoPath,
                       PlanStatus::kInvalidStart, PlanStatus::kInvalidGoal}) {
    if (text == toString(s)) {
      *out = s;
      return Status::success();
    }
  }
  return Status::failure("unknown plan status '" + text + "'");
}

llama_world::PlanFile toPlanFile(const Plan& plan, const std::string& scenario, const std::string& cost,
                                 const std::string& model) {
  llama_world::PlanFile f;
  f.scenario = scenario;
  f.cost = cost;
  f.status = toString(plan.status);
  f.message = plan.message;
  f.model = model;
  f.planning_time_ms = plan.planning_time_ms;
  f.expansions = plan.expansions;
  f.start = plan.start;
  f.goal = plan.goal;
  f.predicted_distance_m = plan.distance;
  f.predicted_energy_J = plan.energy;  // transitions included (PlannerParams::transition_energy_per_hz)
  f.predicted_duration_s = plan.duration;
  for (const PlannedStride& s : plan.strides) {
    f.predicted_transition_energy_J += s.transition_energy;
    f.strides.push_back({s.control, s.end, s.duration, s.energy, s.length});
  }
  return f;
}

nlohmann::json planToJson(const Plan& plan, const std::string& scenario, const std::string& cost,
                          const std::string& model) {
  return llama_world::toJson(toPlanFile(plan, scenario, cost, model));
}

Status planFromPlanFile(const llama_world::PlanFile& file, const llama_world::Scenario& scenario, Plan* plan) {
  Plan p;
  Status s = parsePlanStatus(file.status, &p.status);
  if (!s.ok()) return s;
  p.message = file.message;
  p.planning_time_ms = file.planning_time_ms;
  p.expansions = file.expansions;
  const llama_world::Pose2D start = file.start ? *file.start : scenario.start;
  const llama_world::GoalRegion goal = file.goal ? *file.goal : scenario.goal;
  p.start = {start.x, start.y, wrapAngle(start.yaw)};
  p.goal = {goal.x, goal.y, goal.tolerance};
  p.distance = file.predicted_distance_m;
  p.energy = file.predicted_energy_J;
  p.duration = file.predicted_duration_s;
  for (const llama_world::PlanStride& e : file.strides) {
    PlannedStride st;
    st.control = {e.command.f, e.command.dy};
    st.duration = e.duration;
    st.energy = e.energy;
    st.length = e.distance;
    st.end = {e.end.x, e.end.y, wrapAngle(e.end.yaw)};
    p.strides.push_back(st);
  }
  CostKind kind = CostKind::kEnergy;
  (void)parseCostKind(file.cost, &kind);  // another cost's plan is taken as an energy plan
  p.cost = kind == CostKind::kDistance ? p.distance : p.energy;
  *plan = std::move(p);
  return Status::success();
}

Status planFromJson(const nlohmann::json& j, Plan* plan) {
  // One reader of the format for both sides: the simulator's (which cannot link the planner).
  llama_world::PlanFile file;
  const Status s = llama_world::parsePlanJson(j, &file);
  if (!s.ok()) return Status::failure("plan JSON: " + s.error);
  return planFromPlanFile(file, llama_world::Scenario(), plan);
}

std::string jsonText(const nlohmann::json& json) {
  return json.dump(1, ' ', false, nlohmann::json::error_handler_t::replace) + "\n";
}

Status writeJsonFile(const std::string& file, const nlohmann::json& json) {
  return llama_description::writeFileAtomically(file, jsonText(json));
}

Status loadPlanFile(const std::string& file, Plan* plan) {
  llama_world::PlanFile parsed;
  const Status s = llama_world::readPlanFile(file, &parsed);
  if (!s.ok()) return s;
  return planFromPlanFile(parsed, llama_world::Scenario(), plan);
}

}  // namespace sbmpo_planner
