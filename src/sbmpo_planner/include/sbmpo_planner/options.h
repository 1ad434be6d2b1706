#pragma once

#include <string>

#include "sbmpo_planner/types.h"

namespace sbmpo_planner {

// The planner's choices, parsed once where a YAML file, a ROS parameter, a command line or a
// service request names them; each parse error names the allowed values.

/// How a stride's body-frame velocities become a pose change.
enum class Propagation {
  /// Eq. 6-8 as printed: theta' = theta + omega t, then the body velocity is rotated by the NEW
  /// heading: x' = x + (vx cos theta' - vy sin theta') t, y' = y + (vx sin theta' + vy cos theta') t.
  /// Inside the stride the trunk moves on the straight chord while its heading turns linearly.
  kPaper,
  /// Exact integration of a constant body twist (vx, vy, omega) over t: the trunk moves on a
  /// circular arc. Same end heading as kPaper; the end position differs by O(|omega| t) v t.
  kArc,
};

Status parsePropagation(const std::string& text, Propagation* out);
const char* toString(Propagation p);

/// What a plan minimises (Section II-B-1).
enum class CostKind {
  kEnergy,    //!< "energy": Eq. 1, the predicted electrical energy
  kDistance,  //!< "distance": the path length
};
Status parseCostKind(const std::string& text, CostKind* out);
const char* toString(CostKind kind);

/// How the controls of an expansion are drawn (sampler.h).
enum class SamplerKind {
  kHalton,  //!< "halton"
  kGrid,    //!< "grid"
  kRandom,  //!< "random"
  kTurns,   //!< "turns": turn rates at one frequency (TurnSampler)
};
Status parseSamplerKind(const std::string& text, SamplerKind* out);
const char* toString(SamplerKind kind);

/// The search's cost-to-go bound (heuristic.h).
enum class HeuristicKind {
  kObstacle,   //!< "obstacle": a wavefront from the goal around every obstacle (distance_field.h)
  kGeodesic,   //!< "geodesic": around the large walls
  kEuclidean,  //!< "euclidean": the straight distance to the goal region
  kNone,       //!< "none": 0 (Dijkstra)
};
Status parseHeuristicKind(const std::string& text, HeuristicKind* out);
const char* toString(HeuristicKind kind);

/// Which large walls the geodesic heuristic goes around.
enum class WallSelection {
  kOnTheWay,  //!< "on_the_way": those the shortest path from the start to the goal runs into
  kAll,       //!< "all"
};
Status parseWallSelection(const std::string& text, WallSelection* out);
const char* toString(WallSelection selection);

}  // namespace sbmpo_planner
