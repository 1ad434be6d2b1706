#include "sbmpo_planner/params.h"

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <vector>

#include "llama_description/yaml_reader.h"

#include "sbmpo_planner/cost.h"
#include "sbmpo_planner/model.h"

namespace sbmpo_planner {

using llama_description::YamlReader;

Status PlannerParams::validate() const {
  if (!(std::isfinite(turn_frequency) && turn_frequency >= 0.0)) {
    return Status::failure("turn_frequency must be a non-negative number (0: the cheapest per metre)");
  }
  if (samples_per_expansion < 1 || samples_per_expansion > 10000) {
    return Status::failure("samples_per_expansion must be in [1, 10000]");
  }
  if (!(std::isfinite(xy_resolution) && xy_resolution > 0.0)) return Status::failure("xy_resolution must be positive");
  if (heading_cells < 1 || heading_cells > 4096) return Status::failure("heading_cells must be in [1, 4096]");
  if (fine_xy_factor < 1 || fine_xy_factor > 16) return Status::failure("fine_xy_factor must be in [1, 16]");
  if (!(std::isfinite(fine_clearance) && fine_clearance >= 0.0))
    return Status::failure("fine_clearance must be a non-negative number");
  if (!(turn_bound_bearing >= 0.0 && turn_bound_bearing <= 4.0))
    return Status::failure("turn_bound_bearing must be in [0, 4] rad (pi or more: no turn bound)");
  if (!(std::isfinite(heuristic_resolution) && heuristic_resolution > 0.0 && heuristic_resolution <= 10.0))
    return Status::failure("heuristic_resolution must be in (0, 10] m");
  if (!(std::isfinite(wall_min_length) && wall_min_length > 0.0))
    return Status::failure("wall_min_length must be positive");
  if (max_walls < 0 || max_walls > 64) return Status::failure("max_walls must be in [0, 64]");  // 256 corners at most
  LLAMA_RETURN_IF_ERROR(footprint.validate());
  if (max_expansions < 1) return Status::failure("max_expansions must be at least 1");
  // A longer deadline overflows the clock it is added to (it then timed out at once).
  if (!(time_limit > 0.0 && time_limit <= 3600.0)) return Status::failure("time_limit must be in (0, 3600] s");
  if (!(std::isfinite(goal_tolerance) && goal_tolerance > 0.0))
    return Status::failure("goal_tolerance must be positive");
  if (!(std::isfinite(transition_energy_per_hz) && transition_energy_per_hz >= 0.0)) {
    return Status::failure("transition_energy_per_hz must be finite and >= 0");
  }
  if (!(std::isfinite(start_energy_per_hz) && start_energy_per_hz >= 0.0)) {
    return Status::failure("start_energy_per_hz must be finite and >= 0");
  }
  if (!(std::isfinite(transition_distance_per_hz) && transition_distance_per_hz >= 0.0)) {
    return Status::failure("transition_distance_per_hz must be finite and >= 0");
  }
  if (!(std::isfinite(turn_margin) && turn_margin >= 0.0))
    return Status::failure("turn_margin must be finite and >= 0");
  if (refine_on_exhaustion < 0 || refine_on_exhaustion > 4)
    return Status::failure("refine_on_exhaustion must be in [0, 4]");
  if (!(std::isfinite(soft_inflation) && soft_inflation >= 0.0 && soft_inflation <= 2.0)) {
    return Status::failure("soft_inflation must be in [0, 2] m");
  }
  if (!(std::isfinite(soft_penalty) && soft_penalty >= 0.0))
    return Status::failure("soft_penalty must be finite and >= 0");
  return Status::success();
}

namespace {

/// Reads @p file's keys over @p p, after its base's (the `base` key, a path relative to the file's
/// directory); @p chain holds the files being read, so that a cycle is an error.
Status readPlannerParams(const std::string& file, std::vector<std::string>* chain, PlannerParams* p) {
  std::error_code ec;
  const std::string id = std::filesystem::weakly_canonical(file, ec).string();
  if (std::find(chain->begin(), chain->end(), id) != chain->end()) {
    return Status::failure(file + ": 'base' makes a cycle of files");
  }
  YamlReader r;
  LLAMA_RETURN_IF_ERROR(YamlReader::open(file, &r, "a map of planner parameters"));
  std::string base;
  LLAMA_RETURN_IF_ERROR(r.optional("base", &base));
  if (!base.empty()) {
    const std::filesystem::path path = std::filesystem::path(file).parent_path() / base;
    if (!std::filesystem::is_regular_file(path, ec))
      return r.fail("base '" + base + "' not found (" + path.string() + ")");
    chain->push_back(id);
    LLAMA_RETURN_IF_ERROR(readPlannerParams(path.string(), chain, p));
    chain->pop_back();
  }
  LLAMA_RETURN_IF_ERROR(r.optional("cost", &p->cost, parseCostKind));
  LLAMA_RETURN_IF_ERROR(r.optional("sampler", &p->sampler, parseSamplerKind));
  LLAMA_RETURN_IF_ERROR(r.optional("samples_per_expansion", &p->samples_per_expansion));
  LLAMA_RETURN_IF_ERROR(r.optional("turn_frequency", &p->turn_frequency));
  LLAMA_RETURN_IF_ERROR(r.optional("seed", &p->seed));
  LLAMA_RETURN_IF_ERROR(r.optional("xy_resolution", &p->xy_resolution));
  LLAMA_RETURN_IF_ERROR(r.optional("heading_cells", &p->heading_cells));
  LLAMA_RETURN_IF_ERROR(r.optional("fine_xy_factor", &p->fine_xy_factor));
  LLAMA_RETURN_IF_ERROR(r.optional("fine_clearance", &p->fine_clearance));
  LLAMA_RETURN_IF_ERROR(r.optional("propagation", &p->propagation, parsePropagation));
  LLAMA_RETURN_IF_ERROR(r.optional("heuristic", &p->heuristic, parseHeuristicKind));
  LLAMA_RETURN_IF_ERROR(r.optional("heuristic_resolution", &p->heuristic_resolution));
  LLAMA_RETURN_IF_ERROR(r.optional("turn_bound_bearing", &p->turn_bound_bearing));
  LLAMA_RETURN_IF_ERROR(r.optional("wall_min_length", &p->wall_min_length));
  LLAMA_RETURN_IF_ERROR(r.optional("max_walls", &p->max_walls));
  LLAMA_RETURN_IF_ERROR(r.optional("wall_selection", &p->wall_selection, parseWallSelection));
  LLAMA_RETURN_IF_ERROR(r.optional("max_expansions", &p->max_expansions));
  LLAMA_RETURN_IF_ERROR(r.optional("time_limit", &p->time_limit));
  LLAMA_RETURN_IF_ERROR(r.optional("allow_approximate", &p->allow_approximate));
  LLAMA_RETURN_IF_ERROR(r.optional("goal_tolerance", &p->goal_tolerance));
  LLAMA_RETURN_IF_ERROR(r.optional("transition_energy_per_hz", &p->transition_energy_per_hz));
  LLAMA_RETURN_IF_ERROR(r.optional("start_energy_per_hz", &p->start_energy_per_hz));
  LLAMA_RETURN_IF_ERROR(r.optional("transition_distance_per_hz", &p->transition_distance_per_hz));
  LLAMA_RETURN_IF_ERROR(r.optional("turn_margin", &p->turn_margin));
  LLAMA_RETURN_IF_ERROR(r.optional("refine_on_exhaustion", &p->refine_on_exhaustion));
  LLAMA_RETURN_IF_ERROR(r.optional("shift_on_exhaustion", &p->shift_on_exhaustion));
  LLAMA_RETURN_IF_ERROR(r.optional("soft_inflation", &p->soft_inflation));
  LLAMA_RETURN_IF_ERROR(r.optional("soft_penalty", &p->soft_penalty));
  YamlReader fp;
  bool has_footprint;
  LLAMA_RETURN_IF_ERROR(r.child("footprint", &fp, &has_footprint));
  if (has_footprint) {
    LLAMA_RETURN_IF_ERROR(fp.optional("length", &p->footprint.length));
    LLAMA_RETURN_IF_ERROR(fp.optional("width", &p->footprint.width));
    LLAMA_RETURN_IF_ERROR(fp.optional("inflation", &p->footprint.inflation));
    LLAMA_RETURN_IF_ERROR(fp.finish());
  }
  return r.finish();
}

}  // namespace

Status loadPlannerParams(const std::string& yaml_file, PlannerParams* params) {
  PlannerParams p = *params;
  std::vector<std::string> chain;
  LLAMA_RETURN_IF_ERROR(readPlannerParams(yaml_file, &chain, &p));
  const Status valid = p.validate();
  if (!valid.ok()) return Status::failure(yaml_file + ": " + valid.error);
  *params = p;
  return Status::success();
}

std::string defaultParamsFile() { return std::string(SBMPO_PLANNER_SHARE_DIR) + "/config/sbmpo.yaml"; }
std::string scenariosDir() { return std::string(SBMPO_PLANNER_SHARE_DIR) + "/scenarios"; }

}  // namespace sbmpo_planner
