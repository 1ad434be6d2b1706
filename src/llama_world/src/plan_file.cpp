#include "llama_world/plan_file.h"

#include <cmath>
#include <fstream>
#include <nlohmann/json.hpp>

#include "llama_description/files.h"

namespace llama_world {
namespace {

using nlohmann::json;

// Reads a required finite number; the error names the field by its path.
Status number(const json& j, const std::string& key, const std::string& path, double* out) {
  if (!j.contains(key)) return Status::failure(path + key + " is missing");
  const json& v = j.at(key);
  if (!v.is_number()) return Status::failure(path + key + " must be a number");
  const double x = v.get<double>();
  if (!std::isfinite(x)) return Status::failure(path + key + " must be finite");
  *out = x;
  return Status::success();
}

Status optionalNumber(const json& j, const std::string& key, const std::string& path, double* out) {
  return j.contains(key) ? number(j, key, path, out) : Status::success();
}

Status string(const json& j, const std::string& key, bool required, std::string* out) {
  if (!j.contains(key)) return required ? Status::failure(key + " is missing") : Status::success();
  if (!j.at(key).is_string()) return Status::failure(key + " must be a string");
  *out = j.at(key).get<std::string>();
  return Status::success();
}

Status object(const json& j, const std::string& key, const std::string& path) {
  if (!j.contains(key)) return Status::failure(path + key + " is missing");
  if (!j.at(key).is_object()) return Status::failure(path + key + " must be an object");
  return Status::success();
}

Status parseStride(const json& e, const std::string& path, PlanStride* st) {
  if (!e.is_object()) return Status::failure(path + " must be an object");
  const std::string p = path + ".";
  for (Status s : {number(e, "f", p, &st->command.f), number(e, "dy", p, &st->command.dy),
                   number(e, "duration_s", p, &st->duration), number(e, "x", p, &st->end.x),
                   number(e, "y", p, &st->end.y), number(e, "yaw", p, &st->end.yaw),
                   optionalNumber(e, "energy_J", p, &st->energy), optionalNumber(e, "distance_m", p, &st->distance)}) {
    if (!s.ok()) return s;
  }
  return Status::success();
}

}  // namespace

Status parsePlanJson(const json& j, PlanFile* plan) {
  if (!j.is_object()) return Status::failure("a plan must be a JSON object");
  PlanFile p;
  for (Status s : {string(j, "scenario", true, &p.scenario), string(j, "cost", true, &p.cost),
                   string(j, "status", true, &p.status), string(j, "message", false, &p.message),
                   string(j, "model", false, &p.model), number(j, "planning_time_ms", "", &p.planning_time_ms),
                   object(j, "predicted", "")}) {
    if (!s.ok()) return s;
  }
  double expansions = 0.0;
  Status s = number(j, "expansions", "", &expansions);
  if (!s.ok()) return s;
  if (expansions < 0.0) return Status::failure("expansions must not be negative");
  p.expansions = static_cast<std::size_t>(expansions);
  const json& pred = j.at("predicted");
  for (Status t : {number(pred, "distance_m", "predicted.", &p.predicted_distance_m),
                   number(pred, "energy_J", "predicted.", &p.predicted_energy_J),
                   number(pred, "duration_s", "predicted.", &p.predicted_duration_s),
                   optionalNumber(pred, "transition_energy_J", "predicted.", &p.predicted_transition_energy_J)}) {
    if (!t.ok()) return t;
  }
  if (j.contains("start")) {
    Pose2D start;
    for (Status t :
         {object(j, "start", ""), number(j.at("start"), "x", "start.", &start.x),
          number(j.at("start"), "y", "start.", &start.y), number(j.at("start"), "yaw", "start.", &start.yaw)}) {
      if (!t.ok()) return t;
    }
    p.start = start;
  }
  if (j.contains("goal")) {
    GoalRegion goal;
    for (Status t :
         {object(j, "goal", ""), number(j.at("goal"), "x", "goal.", &goal.x),
          number(j.at("goal"), "y", "goal.", &goal.y), number(j.at("goal"), "tolerance", "goal.", &goal.tolerance)}) {
      if (!t.ok()) return t;
    }
    p.goal = goal;
  }
  if (!j.contains("strides") || !j.at("strides").is_array()) return Status::failure("strides must be an array");
  const json& strides = j.at("strides");
  for (std::size_t i = 0; i < strides.size(); ++i) {
    PlanStride st;
    s = parseStride(strides[i], "strides[" + std::to_string(i) + "]", &st);
    if (!s.ok()) return s;
    p.strides.push_back(st);
  }
  *plan = std::move(p);
  return Status::success();
}

Status readPlanFile(const std::string& file, PlanFile* plan) {
  LLAMA_RETURN_IF_ERROR(llama_description::refuseNonRegularFile(file));
  std::ifstream in(file);
  if (!in) return Status::failure(file + ": cannot open plan file");
  json j;
  try {
    in >> j;
  } catch (const json::exception& e) {
    return Status::failure(file + ": not JSON: " + e.what());
  }
  const Status s = parsePlanJson(j, plan);
  return s.ok() ? s : Status::failure(file + ": " + s.error);
}

json toJson(const PlanFile& plan) {
  json j;
  j["scenario"] = plan.scenario;
  j["cost"] = plan.cost;
  j["status"] = plan.status;
  j["message"] = plan.message;
  if (!plan.model.empty()) j["model"] = plan.model;
  j["planning_time_ms"] = plan.planning_time_ms;
  j["expansions"] = plan.expansions;
  if (plan.start) j["start"] = {{"x", plan.start->x}, {"y", plan.start->y}, {"yaw", plan.start->yaw}};
  if (plan.goal) j["goal"] = {{"x", plan.goal->x}, {"y", plan.goal->y}, {"tolerance", plan.goal->tolerance}};
  j["predicted"] = {{"distance_m", plan.predicted_distance_m},
                    {"energy_J", plan.predicted_energy_J},
                    {"duration_s", plan.predicted_duration_s},
                    {"transition_energy_J", plan.predicted_transition_energy_J}};
  json strides = json::array();
  for (const PlanStride& s : plan.strides) {
    strides.push_back({{"f", s.command.f},
                       {"dy", s.command.dy},
                       {"duration_s", s.duration},
                       {"x", s.end.x},
                       {"y", s.end.y},
                       {"yaw", s.end.yaw},
                       {"energy_J", s.energy},
                       {"distance_m", s.distance}});
  }
  j["strides"] = strides;
  return j;
}

}  // namespace llama_world
