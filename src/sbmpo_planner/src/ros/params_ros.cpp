#include "sbmpo_planner/ros/params_ros.h"

namespace sbmpo_planner {
namespace {

// A typed option from its text parameter (default: the current value); the error names the parameter.
template <class E>
Status readOption(const ros::NodeHandle& nh, const std::string& key, E* out, Status (*parse)(const std::string&, E*)) {
  std::string text = toString(*out);
  nh.param(key, text, text);
  const Status s = parse(text, out);
  return s.ok() ? s : Status::failure(nh.resolveName(key) + ": " + s.error);
}

}  // namespace

Status PlannerRosParams::validate() const {
  const Status s = planner.validate();
  if (!s.ok()) return s;
  if (global_frame.empty()) return Status::failure("global_frame must not be empty");
  if (base_frame.empty()) return Status::failure("base_frame must not be empty");
  if (tree_max_edges < 0) return Status::failure("tree_max_edges must be >= 0");
  return Status::success();
}

Status loadParams(const ros::NodeHandle& nh, PlannerRosParams* params) {
  PlannerRosParams p = *params;
  PlannerParams& q = p.planner;
  LLAMA_RETURN_IF_ERROR(readOption(nh, "cost", &q.cost, parseCostKind));
  LLAMA_RETURN_IF_ERROR(readOption(nh, "sampler", &q.sampler, parseSamplerKind));
  nh.param("samples_per_expansion", q.samples_per_expansion, q.samples_per_expansion);
  nh.param("turn_frequency", q.turn_frequency, q.turn_frequency);
  int seed = static_cast<int>(q.seed);
  nh.param("seed", seed, seed);
  if (seed < 0) return Status::failure(nh.resolveName("seed") + " must be >= 0");
  q.seed = static_cast<std::uint64_t>(seed);
  nh.param("xy_resolution", q.xy_resolution, q.xy_resolution);
  nh.param("heading_cells", q.heading_cells, q.heading_cells);
  nh.param("fine_xy_factor", q.fine_xy_factor, q.fine_xy_factor);
  nh.param("fine_clearance", q.fine_clearance, q.fine_clearance);
  LLAMA_RETURN_IF_ERROR(readOption(nh, "propagation", &q.propagation, parsePropagation));
  LLAMA_RETURN_IF_ERROR(readOption(nh, "heuristic", &q.heuristic, parseHeuristicKind));
  nh.param("heuristic_resolution", q.heuristic_resolution, q.heuristic_resolution);
  nh.param("turn_bound_bearing", q.turn_bound_bearing, q.turn_bound_bearing);
  nh.param("wall_min_length", q.wall_min_length, q.wall_min_length);
  nh.param("max_walls", q.max_walls, q.max_walls);
  LLAMA_RETURN_IF_ERROR(readOption(nh, "wall_selection", &q.wall_selection, parseWallSelection));
  nh.param("footprint/length", q.footprint.length, q.footprint.length);
  nh.param("footprint/width", q.footprint.width, q.footprint.width);
  nh.param("footprint/inflation", q.footprint.inflation, q.footprint.inflation);
  nh.param("max_expansions", q.max_expansions, q.max_expansions);
  nh.param("time_limit", q.time_limit, q.time_limit);
  nh.param("allow_approximate", q.allow_approximate, q.allow_approximate);
  nh.param("goal_tolerance", q.goal_tolerance, q.goal_tolerance);
  nh.param("transition_energy_per_hz", q.transition_energy_per_hz, q.transition_energy_per_hz);
  nh.param("start_energy_per_hz", q.start_energy_per_hz, q.start_energy_per_hz);
  nh.param("transition_distance_per_hz", q.transition_distance_per_hz, q.transition_distance_per_hz);
  nh.param("turn_margin", q.turn_margin, q.turn_margin);
  nh.param("refine_on_exhaustion", q.refine_on_exhaustion, q.refine_on_exhaustion);
  nh.param("shift_on_exhaustion", q.shift_on_exhaustion, q.shift_on_exhaustion);
  nh.param("soft_inflation", q.soft_inflation, q.soft_inflation);
  nh.param("soft_penalty", q.soft_penalty, q.soft_penalty);
  nh.param("model_file", p.model_file, p.model_file);
  nh.param("global_frame", p.global_frame, p.global_frame);
  nh.param("base_frame", p.base_frame, p.base_frame);
  nh.param("publish_tree", p.publish_tree, p.publish_tree);
  nh.param("tree_max_edges", p.tree_max_edges, p.tree_max_edges);
  const Status s = p.validate();
  if (!s.ok()) return Status::failure(nh.getNamespace() + ": " + s.error);
  *params = p;
  return Status::success();
}

}  // namespace sbmpo_planner
