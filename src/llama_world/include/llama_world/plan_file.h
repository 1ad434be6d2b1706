#pragma once

#include <cstddef>
#include <nlohmann/json_fwd.hpp>
#include <optional>
#include <string>
#include <vector>

#include "llama_description/status.h"
#include "llama_world/gait_command.h"
#include "llama_world/goal_region.h"
#include "llama_world/pose.h"

namespace llama_world {

using llama_description::Status;

/// One stride of a plan: the control and what the planner predicts for it.
struct PlanStride {
  GaitCommand command;
  Pose2D end;             //!< predicted pose at the end of the stride
  double duration = 0.0;  //!< [s]
  double energy = 0.0;    //!< predicted [J] (0 when the file gives none)
  double distance = 0.0;  //!< predicted [m] (0 when the file gives none)
};

/// A plan file (docs/design.md "Plan"), as `sbmpo_plan --out` writes it and a follower reads it.
struct PlanFile {
  std::string scenario;
  std::string cost;    //!< "energy" or "distance"
  std::string status;  //!< "exact", "approximate", "timeout", "no_path", ...
  std::string message;
  std::string model;  //!< the stride model the plan was made with (may be empty)
  double planning_time_ms = 0.0;
  std::size_t expansions = 0;
  std::optional<Pose2D> start;     //!< when the file gives one
  std::optional<GoalRegion> goal;  //!< when the file gives one
  double predicted_distance_m = 0.0;
  double predicted_energy_J = 0.0;
  double predicted_duration_s = 0.0;
  double predicted_transition_energy_J = 0.0;  //!< the part of the energy spent on changes of f
  std::vector<PlanStride> strides;
  /// The status names a path ("exact" or "approximate").
  bool found() const { return status == "exact" || status == "approximate"; }
};

/// Reads the DESIGN.md plan fields (scenario, cost, status, planning_time_ms, expansions,
/// predicted, strides; optional message, model, start, goal, per-stride energy_J and distance_m).
/// Errors name the missing or bad field; every number must be finite.
Status parsePlanJson(const nlohmann::json& json, PlanFile* plan);
/// parsePlanJson() of a file; errors start with the file name.
Status readPlanFile(const std::string& file, PlanFile* plan);
/// The plan JSON that parsePlanJson() reads: every field, start and goal when set, model when not empty.
nlohmann::json toJson(const PlanFile& plan);

}  // namespace llama_world
