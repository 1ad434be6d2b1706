#include "llama_bullet_sim/plan_follower.h"

#include <chrono>
#include <cmath>
#include <fstream>
#include <nlohmann/json.hpp>

#include "llama_bullet_sim/start_stop_controller.h"

namespace llama_bullet_sim {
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
                   number(pred, "duration_s", "predicted.", &p.predicted_duration_s)}) {
    if (!t.ok()) return t;
  }
  if (j.contains("start")) {
    Pose2D start;
    for (Status t : {object(j, "start", ""), number(j.at("start"), "x", "start.", &start.x),
                     number(j.at("start"), "y", "start.", &start.y), number(j.at("start"), "yaw", "start.", &start.yaw)}) {
      if (!t.ok()) return t;
    }
    p.start = start;
  }
  if (j.contains("goal")) {
    Goal goal;
    for (Status t : {object(j, "goal", ""), number(j.at("goal"), "x", "goal.", &goal.x),
                     number(j.at("goal"), "y", "goal.", &goal.y),
                     number(j.at("goal"), "tolerance", "goal.", &goal.tolerance)}) {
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

Status OpenLoopFollower::initialize(const PlanFile& plan, const Scenario& /*scenario*/,
                                    const FollowerOptions& /*options*/) {
  if (plan.strides.empty()) return Status::failure("the plan has no strides (status " + plan.status + ")");
  strides_ = plan.strides;
  sent_ = 0;
  status_ = FollowerStatus();
  return Status::success();
}

StrideCommand OpenLoopFollower::command(std::size_t i) const {
  return i < strides_.size() ? strides_[i].command : kStandCommand;
}

std::array<StrideCommand, 2> OpenLoopFollower::begin(const Pose2D& /*pose*/) {
  sent_ = 2;
  return {command(0), command(1)};
}

StrideCommand OpenLoopFollower::next(const Pose2D& /*measured*/, const StrideRecord& /*finished*/) {
  ++status_.decisions;
  return command(sent_++);
}

Status PlanRunOptions::validate() const {
  if (!config.scenario) return Status::failure("a plan run needs a scenario");
  if (controller.type != ControllerType::kTrot) return Status::failure("a plan run needs the trot controller");
  if (!(std::isfinite(stand_before_start) && stand_before_start >= 0.0)) {
    return Status::failure("stand_before_start must be >= 0 s");
  }
  if (!(std::isfinite(time_limit) && time_limit >= 0.0)) return Status::failure("time_limit must be >= 0 s");
  return config.validate();
}

Status runPlan(const PlanRunOptions& options, const PlanFile& plan, PlanFollower* follower,
               const std::function<void(const StrideRecord&)>& on_stride, RunSummary* summary,
               PlanRunReport* report) {
  Status s = options.validate();
  if (!s.ok()) return s;
  ControllerChoice choice = options.controller;
  choice.start_stop = true;
  choice.wait_for_command = true;
  std::unique_ptr<Simulator> sim;
  s = createSimulation(options.config, choice, &sim);
  if (!s.ok()) return s;
  const auto* gate = dynamic_cast<const StartStopController*>(sim->controller());
  if (!gate) return Status::failure("internal: the plan run's controller is not a StartStopController");

  PlanRunReport out;
  std::optional<StrideRecord> finished;
  sim->setStrideCallback([&](const StrideRecord& r) {
    finished = r;
    if (on_stride) on_stride(r);
  });
  auto send = [&](const StrideCommand& c) {
    out.commands.push_back(c);
    return applyNavigationCommand(sim.get(), c);
  };

  RunMonitor monitor(*sim);
  const auto t0 = std::chrono::steady_clock::now();
  const long stand_steps = static_cast<long>(std::ceil(options.stand_before_start / sim->timeStep() - 1e-9));
  while (sim->stepCount() < stand_steps) {
    sim->step();
    monitor.update(*sim);
  }
  const double limit = options.time_limit > 0.0
                           ? options.time_limit
                           : sim->time() + 2.0 * plan.predicted_duration_s + 20.0;
  for (const StrideCommand& c : follower->begin(sim->pose())) {
    s = send(c);
    if (!s.ok()) return s;
  }
  bool trotted = false;
  while (true) {
    sim->step();
    monitor.update(*sim);
    if (!gate->standing()) trotted = true;
    if (out.executed.empty() && sim->firstStrideStart() >= 0.0) out.executed.push_back(sim->pose());
    if (finished) {
      out.executed.push_back(finished->end_pose);
      s = send(follower->next(finished->end_pose, *finished));
      finished.reset();
      if (!s.ok()) return s;
    }
    if (options.stop_on_fall && sim->fallen()) {
      out.end_reason = "fell";
      break;
    }
    if (options.stop_at_goal && monitor.reachedGoal()) {
      out.end_reason = "goal";
      break;
    }
    if (trotted && gate->standing()) {
      out.end_reason = "stopped";
      break;
    }
    if (sim->time() >= limit) {
      out.end_reason = "time_limit";
      break;
    }
  }
  *summary = monitor.summary(*sim);
  summary->wall_time_s = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  out.follower = follower->status();
  *report = std::move(out);
  return Status::success();
}

}  // namespace llama_bullet_sim
