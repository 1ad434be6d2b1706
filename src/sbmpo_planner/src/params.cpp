#include "sbmpo_planner/params.h"

#include <yaml-cpp/yaml.h>

#include <cmath>
#include <set>

#include "sbmpo_planner/cost.h"
#include "sbmpo_planner/model.h"

namespace sbmpo_planner {
namespace {

template <typename T>
Status readKey(const YAML::Node& node, const std::string& key, const std::string& context, T* out) {
  if (!node[key]) return Status::success();
  try {
    *out = node[key].as<T>();
  } catch (const YAML::Exception&) {
    return Status::failure(context + "'" + key + "' has the wrong type");
  }
  return Status::success();
}

Status unknownKeys(const YAML::Node& node, const std::set<std::string>& known, const std::string& context) {
  for (const auto& entry : node) {
    const std::string key = entry.first.as<std::string>();
    if (!known.count(key)) return Status::failure(context + "unknown key '" + key + "'");
  }
  return Status::success();
}

#define SBMPO_RETURN_IF_ERROR(expr) \
  do {                              \
    const Status _s = (expr);       \
    if (!_s.ok()) return _s;        \
  } while (0)

}  // namespace

Status PlannerParams::validate() const {
  std::unique_ptr<CostFunction> c;
  SBMPO_RETURN_IF_ERROR(makeCostFunction(cost, &c));
  if (sampler != "halton" && sampler != "grid" && sampler != "random" && sampler != "turns") {
    return Status::failure("sampler must be 'halton', 'grid', 'random' or 'turns', got '" + sampler + "'");
  }
  if (!(std::isfinite(turn_frequency) && turn_frequency >= 0.0)) {
    return Status::failure("turn_frequency must be a non-negative number (0: the cheapest per metre)");
  }
  if (samples_per_expansion < 1 || samples_per_expansion > 10000) {
    return Status::failure("samples_per_expansion must be in [1, 10000]");
  }
  if (!(std::isfinite(xy_resolution) && xy_resolution > 0.0)) return Status::failure("xy_resolution must be positive");
  if (heading_cells < 1 || heading_cells > 4096) return Status::failure("heading_cells must be in [1, 4096]");
  if (fine_xy_factor < 1 || fine_xy_factor > 16) return Status::failure("fine_xy_factor must be in [1, 16]");
  if (!(std::isfinite(fine_clearance) && fine_clearance >= 0.0)) return Status::failure("fine_clearance must be a non-negative number");
  Propagation p;
  SBMPO_RETURN_IF_ERROR(parsePropagation(propagation, &p));
  if (heuristic != "geodesic" && heuristic != "euclidean" && heuristic != "none") {
    return Status::failure("heuristic must be 'geodesic', 'euclidean' or 'none', got '" + heuristic + "'");
  }
  if (!(std::isfinite(wall_min_length) && wall_min_length > 0.0)) return Status::failure("wall_min_length must be positive");
  if (max_walls < 0 || max_walls > 64) return Status::failure("max_walls must be in [0, 64]");  // 256 corners at most
  if (wall_selection != "on_the_way" && wall_selection != "all") {
    return Status::failure("wall_selection must be 'on_the_way' or 'all', got '" + wall_selection + "'");
  }
  SBMPO_RETURN_IF_ERROR(footprint.validate());
  if (max_expansions < 1) return Status::failure("max_expansions must be at least 1");
  if (!(std::isfinite(time_limit) && time_limit > 0.0)) return Status::failure("time_limit must be positive");
  if (!(std::isfinite(goal_tolerance) && goal_tolerance > 0.0)) return Status::failure("goal_tolerance must be positive");
  if (!(std::isfinite(transition_energy_per_hz) && transition_energy_per_hz >= 0.0)) {
    return Status::failure("transition_energy_per_hz must be finite and >= 0");
  }
  if (!(std::isfinite(start_energy_per_hz) && start_energy_per_hz >= 0.0)) {
    return Status::failure("start_energy_per_hz must be finite and >= 0");
  }
  if (!(std::isfinite(transition_distance_per_hz) && transition_distance_per_hz >= 0.0)) {
    return Status::failure("transition_distance_per_hz must be finite and >= 0");
  }
  if (!(std::isfinite(turn_margin) && turn_margin >= 0.0)) return Status::failure("turn_margin must be finite and >= 0");
  if (refine_on_exhaustion < 0 || refine_on_exhaustion > 4) return Status::failure("refine_on_exhaustion must be in [0, 4]");
  if (!(std::isfinite(soft_inflation) && soft_inflation >= 0.0 && soft_inflation <= 2.0)) {
    return Status::failure("soft_inflation must be in [0, 2] m");
  }
  if (!(std::isfinite(soft_penalty) && soft_penalty >= 0.0)) return Status::failure("soft_penalty must be finite and >= 0");
  return Status::success();
}

Status loadPlannerParams(const std::string& yaml_file, PlannerParams* params) {
  YAML::Node root;
  try {
    root = YAML::LoadFile(yaml_file);
  } catch (const YAML::Exception& e) {
    return Status::failure(yaml_file + ": " + e.what());
  }
  if (!root.IsMap()) return Status::failure(yaml_file + ": expected a map of planner parameters");
  const std::string ctx = yaml_file + ": ";
  SBMPO_RETURN_IF_ERROR(unknownKeys(root,
                                    {"cost", "sampler", "samples_per_expansion", "turn_frequency", "seed", "xy_resolution",
                                     "heading_cells", "fine_xy_factor", "fine_clearance", "propagation", "heuristic", "wall_min_length", "max_walls",
                                     "wall_selection", "footprint", "max_expansions",
                                     "time_limit", "allow_approximate", "goal_tolerance", "transition_energy_per_hz", "start_energy_per_hz",
                                     "transition_distance_per_hz", "turn_margin", "refine_on_exhaustion", "shift_on_exhaustion",
                                     "soft_inflation", "soft_penalty"},
                                    ctx));
  PlannerParams p = *params;
  SBMPO_RETURN_IF_ERROR(readKey(root, "cost", ctx, &p.cost));
  SBMPO_RETURN_IF_ERROR(readKey(root, "sampler", ctx, &p.sampler));
  SBMPO_RETURN_IF_ERROR(readKey(root, "samples_per_expansion", ctx, &p.samples_per_expansion));
  SBMPO_RETURN_IF_ERROR(readKey(root, "turn_frequency", ctx, &p.turn_frequency));
  SBMPO_RETURN_IF_ERROR(readKey(root, "seed", ctx, &p.seed));
  SBMPO_RETURN_IF_ERROR(readKey(root, "xy_resolution", ctx, &p.xy_resolution));
  SBMPO_RETURN_IF_ERROR(readKey(root, "heading_cells", ctx, &p.heading_cells));
  SBMPO_RETURN_IF_ERROR(readKey(root, "fine_xy_factor", ctx, &p.fine_xy_factor));
  SBMPO_RETURN_IF_ERROR(readKey(root, "fine_clearance", ctx, &p.fine_clearance));
  SBMPO_RETURN_IF_ERROR(readKey(root, "propagation", ctx, &p.propagation));
  SBMPO_RETURN_IF_ERROR(readKey(root, "heuristic", ctx, &p.heuristic));
  SBMPO_RETURN_IF_ERROR(readKey(root, "wall_min_length", ctx, &p.wall_min_length));
  SBMPO_RETURN_IF_ERROR(readKey(root, "max_walls", ctx, &p.max_walls));
  SBMPO_RETURN_IF_ERROR(readKey(root, "wall_selection", ctx, &p.wall_selection));
  SBMPO_RETURN_IF_ERROR(readKey(root, "max_expansions", ctx, &p.max_expansions));
  SBMPO_RETURN_IF_ERROR(readKey(root, "time_limit", ctx, &p.time_limit));
  SBMPO_RETURN_IF_ERROR(readKey(root, "allow_approximate", ctx, &p.allow_approximate));
  SBMPO_RETURN_IF_ERROR(readKey(root, "goal_tolerance", ctx, &p.goal_tolerance));
  SBMPO_RETURN_IF_ERROR(readKey(root, "transition_energy_per_hz", ctx, &p.transition_energy_per_hz));
  SBMPO_RETURN_IF_ERROR(readKey(root, "start_energy_per_hz", ctx, &p.start_energy_per_hz));
  SBMPO_RETURN_IF_ERROR(readKey(root, "transition_distance_per_hz", ctx, &p.transition_distance_per_hz));
  SBMPO_RETURN_IF_ERROR(readKey(root, "turn_margin", ctx, &p.turn_margin));
  SBMPO_RETURN_IF_ERROR(readKey(root, "refine_on_exhaustion", ctx, &p.refine_on_exhaustion));
  SBMPO_RETURN_IF_ERROR(readKey(root, "shift_on_exhaustion", ctx, &p.shift_on_exhaustion));
  SBMPO_RETURN_IF_ERROR(readKey(root, "soft_inflation", ctx, &p.soft_inflation));
  SBMPO_RETURN_IF_ERROR(readKey(root, "soft_penalty", ctx, &p.soft_penalty));
  if (root["footprint"]) {
    const YAML::Node fp = root["footprint"];
    if (!fp.IsMap()) return Status::failure(ctx + "'footprint' must be a map");
    const std::string fctx = ctx + "footprint: ";
    SBMPO_RETURN_IF_ERROR(unknownKeys(fp, {"length", "width", "inflation"}, fctx));
    SBMPO_RETURN_IF_ERROR(readKey(fp, "length", fctx, &p.footprint.length));
    SBMPO_RETURN_IF_ERROR(readKey(fp, "width", fctx, &p.footprint.width));
    SBMPO_RETURN_IF_ERROR(readKey(fp, "inflation", fctx, &p.footprint.inflation));
  }
  const Status valid = p.validate();
  if (!valid.ok()) return Status::failure(ctx + valid.error);
  *params = p;
  return Status::success();
}

std::string defaultParamsFile() { return std::string(SBMPO_PLANNER_SHARE_DIR) + "/config/sbmpo.yaml"; }
std::string scenariosDir() { return std::string(SBMPO_PLANNER_SHARE_DIR) + "/scenarios"; }

}  // namespace sbmpo_planner
