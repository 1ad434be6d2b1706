#pragma once

#include <nlohmann/json.hpp>
#include <string>

#include "llama_world/plan_file.h"
#include "llama_world/scenario.h"
#include "sbmpo_planner/planner.h"

namespace sbmpo_planner {

/// A planning problem read from a scenario file (DESIGN.md "Scenario").
struct PlanningProblem {
  std::string name;
  OccupancyGrid grid;  //!< rasterised like the simulator does
  Pose2D start;
  GoalRegion goal;
};

/// The grid, start and goal of a loaded scenario.
PlanningProblem problemFromScenario(const llama_world::Scenario& scenario);

/// Parses a status name ("exact", ...).
Status parsePlanStatus(const std::string& text, PlanStatus* out);

/// The plan as a plan file (llama_world::PlanFile): its fields, start and goal, every stride's
/// control, end pose and predictions.
llama_world::PlanFile toPlanFile(const Plan& plan, const std::string& scenario, const std::string& cost,
                                 const std::string& model = "");
/// llama_world::toJson() of toPlanFile(), the plan JSON of docs/design.md.
nlohmann::json planToJson(const Plan& plan, const std::string& scenario, const std::string& cost,
                          const std::string& model = "");

/// Inverse of planToJson() for what a follower needs (status, start, goal, strides with their
/// predictions' totals); errors name the missing or bad field. Parsed by llama_world's
/// parsePlanJson(), the one reader of the format.
Status planFromJson(const nlohmann::json& json, Plan* plan);
/// A plan file as read by llama_world::readPlanFile() as the planner's Plan; start and goal
/// from the file, or from @p scenario when the file has none. Per-stride predictions stay empty.
Status planFromPlanFile(const llama_world::PlanFile& file, const llama_world::Scenario& scenario, Plan* plan);

/// @p json pretty-printed, one line per value; text that is not valid UTF-8 (a scenario name, say)
/// is written with replacement characters rather than thrown on.
std::string jsonText(const nlohmann::json& json);
/// Writes jsonText(@p json) to @p file with llama_description::writeFileAtomically(): an existing
/// file survives any failure; the error names the file.
Status writeJsonFile(const std::string& file, const nlohmann::json& json);
/// Reads a plan file written by writeJsonFile(planToJson(...)).
Status loadPlanFile(const std::string& file, Plan* plan);

}  // namespace sbmpo_planner
