#include "sbmpo_planner/plan_io.h"

#include <fstream>

namespace sbmpo_planner {

PlanningProblem problemFromScenario(const llama_bullet_sim::Scenario& scenario) {
  PlanningProblem p;
  p.name = scenario.name;
  p.grid = llama_bullet_sim::rasterize(scenario);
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

nlohmann::json planToJson(const Plan& plan, const std::string& scenario, const std::string& cost, const std::string& model) {
  nlohmann::json j;
  j["scenario"] = scenario;
  j["cost"] = cost;
  j["status"] = toString(plan.status);
  j["message"] = plan.message;
  if (!model.empty()) j["model"] = model;
  j["planning_time_ms"] = plan.planning_time_ms;
  j["expansions"] = plan.expansions;
  j["start"] = {{"x", plan.start.x}, {"y", plan.start.y}, {"yaw", plan.start.theta}};
  j["goal"] = {{"x", plan.goal.x}, {"y", plan.goal.y}, {"tolerance", plan.goal.tolerance}};
  j["predicted"] = {{"distance_m", plan.distance}, {"energy_J", plan.energy}, {"duration_s", plan.duration}};
  nlohmann::json strides = nlohmann::json::array();
  for (const PlannedStride& s : plan.strides) {
    strides.push_back({{"f", s.control.f},
                       {"dy", s.control.dy},
                       {"duration_s", s.duration},
                       {"x", s.end.x},
                       {"y", s.end.y},
                       {"yaw", s.end.theta},
                       {"energy_J", s.energy},
                       {"distance_m", s.length}});
  }
  j["strides"] = strides;
  return j;
}

Status planFromJson(const nlohmann::json& j, Plan* plan) {
  try {
    Plan p;
    const Status s = parsePlanStatus(j.at("status").get<std::string>(), &p.status);
    if (!s.ok()) return s;
    if (j.contains("message")) p.message = j.at("message").get<std::string>();
    p.planning_time_ms = j.at("planning_time_ms").get<double>();
    p.expansions = j.at("expansions").get<std::size_t>();
    if (j.contains("start")) {
      p.start = {j.at("start").at("x").get<double>(), j.at("start").at("y").get<double>(), j.at("start").at("yaw").get<double>()};
    }
    if (j.contains("goal")) {
      p.goal = {j.at("goal").at("x").get<double>(), j.at("goal").at("y").get<double>(), j.at("goal").at("tolerance").get<double>()};
    }
    const auto& pred = j.at("predicted");
    p.distance = pred.at("distance_m").get<double>();
    p.energy = pred.at("energy_J").get<double>();
    p.duration = pred.at("duration_s").get<double>();
    for (const auto& e : j.at("strides")) {
      PlannedStride st;
      st.control = {e.at("f").get<double>(), e.at("dy").get<double>()};
      st.duration = e.at("duration_s").get<double>();
      st.end = {e.at("x").get<double>(), e.at("y").get<double>(), e.at("yaw").get<double>()};
      if (e.contains("energy_J")) st.energy = e.at("energy_J").get<double>();
      if (e.contains("distance_m")) st.length = e.at("distance_m").get<double>();
      p.strides.push_back(st);
    }
    p.cost = j.value("cost", std::string("energy")) == "distance" ? p.distance : p.energy;
    *plan = std::move(p);
  } catch (const nlohmann::json::exception& e) {
    return Status::failure(std::string("plan JSON: ") + e.what());
  }
  return Status::success();
}

Status writeJsonFile(const std::string& file, const nlohmann::json& json) {
  std::ofstream out(file);
  if (!out) return Status::failure(file + ": cannot open for writing");
  out << json.dump(1) << "\n";
  if (!out) return Status::failure(file + ": write failed");
  return Status::success();
}

Status loadPlanFile(const std::string& file, Plan* plan) {
  std::ifstream in(file);
  if (!in) return Status::failure(file + ": cannot open plan file");
  nlohmann::json j;
  try {
    in >> j;
  } catch (const nlohmann::json::exception& e) {
    return Status::failure(file + ": " + e.what());
  }
  const Status s = planFromJson(j, plan);
  return s.ok() ? s : Status::failure(file + ": " + s.error);
}

}  // namespace sbmpo_planner
