#pragma once

#include <cstdint>
#include <string>

#include "sbmpo_planner/collision.h"
#include "sbmpo_planner/model.h"
#include "sbmpo_planner/options.h"
#include "sbmpo_planner/types.h"

namespace sbmpo_planner {

/// Everything the planner is configured with (config/sbmpo.yaml holds the same defaults).
struct PlannerParams {
  CostKind cost = CostKind::kEnergy;
  SamplerKind sampler = SamplerKind::kHalton;
  int samples_per_expansion = 24;  //!< controls propagated per expansion
  /// [Hz] the turns sampler's stride frequency; 0: the one whose straight stride costs least per
  /// metre under the planner's cost (cheapestStraightFrequency()). Ignored by the other samplers.
  double turn_frequency = 0.0;
  std::uint64_t seed = 0;      //!< Halton skip / random seed
  double xy_resolution = 0.3;  //!< implicit grid cell size in x and y [m]
  int heading_cells = 96;      //!< implicit grid cells over 2 pi of heading
  /// Clearance-adaptive merging: where the collision checker's clearance (CollisionChecker::
  /// clearance()) is below the footprint's reach plus fine_clearance, x/y cells are this many times
  /// smaller (1: off).
  int fine_xy_factor = 1;
  double fine_clearance = 0.1;                    //!< [m] see fine_xy_factor
  Propagation propagation = Propagation::kPaper;  //!< the model's propagation (checked by Planner::create())
  HeuristicKind heuristic = HeuristicKind::kObstacle;
  /// [m] the obstacle heuristic's wavefront cells (a whole number of map cells): finer ones see
  /// narrower ways between obstacles and cost more to set up per goal (docs/planner.md).
  double heuristic_resolution = 0.2;
  /// [rad] the obstacle heuristic also bounds the way a state must turn before it heads for the goal
  /// (TurnBound, from the control set's sharpest turn; fixed control sets only), counting only the
  /// turn beyond this bearing (at least the chords' own offset): a looser relaxation, still a
  /// consistent lower bound, that costs nothing for the states heading within it of their goal.
  /// 0 (the default): the whole turn; pi or more: no turn bound (docs/planner.md).
  double turn_bound_bearing = 0.0;
  double wall_min_length = 2.0;                             //!< [m] shortest wall the geodesic heuristic goes around
  int max_walls = 4;                                        //!< walls the geodesic heuristic uses at most
  WallSelection wall_selection = WallSelection::kOnTheWay;  //!< walls a search goes around (wallsOnTheWay())
  FootprintParams footprint;                                //!< robot footprint for collision checking
  int max_expansions = 200000;                              //!< per solve() / replan() call
  double time_limit = 1.0;                                  //!< [s] deadline of solve() / replan() when none is given
  bool allow_approximate = false;  //!< on a limit, return the path to the node nearest the goal
  /// [J per Hz] energy of a change of the stride frequency between consecutive strides (the
  /// transient after a new command, which the steady-stride model does not see): a stride whose f
  /// differs by |df| from its predecessor's costs this times |df| more energy. 0 is the paper's
  /// model; config/sbmpo.yaml sets the value fitted on the data set (stride_model's
  /// fit_transients.py). Added to the predicted energy of every plan, and to the energy cost.
  double transition_energy_per_hz = 0.0;
  /// [J per Hz] energy of the start from a stand that the steady-stride model does not see (the
  /// acceleration in the plan's first two strides): the first stride of a plan costs this times its
  /// f more. 0 is the paper's model; config/sbmpo.yaml sets the value fitted on navigation runs
  /// (stride_model's fit_transients.py on the main job's bags).
  double start_energy_per_hz = 0.0;
  /// [m per Hz] what a change of the stride frequency adds to the distance cost (not to the
  /// predicted distance): a stride whose f differs by |df| from its predecessor's costs this times
  /// |df| more. The distance cost alone is indifferent to f, so its plans change f at random from
  /// stride to stride, and every change is a transient the steady-stride model does not predict (the
  /// tracker's cross-track error grows with it). 0 is the paper's cost, and the shipped configs keep
  /// it: the transition energy's equivalent in metres (0.149, transition_energy_per_hz over the
  /// cheapest energy per metre) holds f but made the gap plan turn at the limit (docs/navigation.md).
  /// The energy cost ignores it (it has transition_energy_per_hz).
  double transition_distance_per_hz = 0.0;
  /// [m] the plan's turn gains stay this far inside the model's DY range (Planner::create() samples
  /// DY in [dy_min + turn_margin, dy_max - turn_margin]); the SBMPC tracker still corrects over the
  /// whole range. A plan that turns as hard as the robot can leaves the tracker nothing to turn
  /// harder with when the robot is on the outside of the turn, and the error grows for the whole
  /// turn (docs/navigation.md). 0 is the paper's planner, and the shipped configs keep it: with
  /// 0.01-0.03 the bundled plans moved into the scattered field or were not found (merging).
  double turn_margin = 0.0;
  /// Merging keeps one state per cell, so a search can run out of graph on a problem that has a
  /// path (the state that would have got through was merged away). When a search exhausts its
  /// graph without reaching the goal, solve() searches again with cells half as large in x, y and
  /// heading, up to this many times (within the same deadline; each search has max_expansions).
  /// 0 is the paper's planner; the shipped configs set 2.
  int refine_on_exhaustion = 0;
  /// Before the finer searches: search once more on the same cells shifted by half a cell in x and
  /// y. Where the start lies against the cell boundaries decides which states merging keeps, so
  /// an exhausted search usually finds its way on the shifted cells, at the coarse cells' cost.
  bool shift_on_exhaustion = false;
  /// Keep-clear zone (a costmap's inflation cost, in SBMPO's terms): a stride whose footprint,
  /// inflated by footprint.inflation plus soft_inflation, touches an obstacle (or leaves the map)
  /// costs soft_penalty times its step cost more. The hard inflation is what a plan may not cross;
  /// the zone beyond it is what it avoids where room costs little, so that the tracker's error
  /// (0.1-0.3 m in the simulator, docs/navigation.md) does not take the trunk onto the obstacle.
  /// Only the cost changes, not the predicted energy or distance. 0 (either) is the paper's planner.
  double soft_inflation = 0.0;  //!< [m]
  double soft_penalty = 0.0;    //!< fraction of the step cost
  double goal_tolerance = 0.5;  //!< [m] goal radius used when a request gives none

  /// Readable error naming the first bad field, or success.
  Status validate() const;
};

/// Reads a YAML file with the keys of PlannerParams (footprint as a map with length, width,
/// inflation) under llama_description::YamlReader's rules: every key is optional (missing keys keep
/// @p params' values); unknown keys and bad values are errors naming the key. `base: <file>` (a
/// path relative to the file's directory) reads that file first and this one's keys over it; a
/// missing base or a cycle is an error naming the file. The result is validated. @p params is
/// unchanged on failure.
Status loadPlannerParams(const std::string& yaml_file, PlannerParams* params);

/// The installed config/sbmpo.yaml.
std::string defaultParamsFile();
/// The installed scenarios directory (gap.yaml, scattered.yaml).
std::string scenariosDir();

}  // namespace sbmpo_planner
