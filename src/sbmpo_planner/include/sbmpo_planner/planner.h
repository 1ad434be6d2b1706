#pragma once

#include <chrono>
#include <cstdint>
#include <memory>
#include <string>
#include <vector>

#include "sbmpo_planner/collision.h"
#include "sbmpo_planner/cost.h"
#include "sbmpo_planner/model.h"
#include "sbmpo_planner/params.h"
#include "sbmpo_planner/sampler.h"
#include "sbmpo_planner/turn_bound.h"
#include "sbmpo_planner/types.h"

namespace sbmpo_planner {

/// Outcome of solve() / replan().
enum class PlanStatus {
  kExact,         //!< a path into the goal region, optimal over the search graph
  kApproximate,   //!< a limit stopped the search; the path ends at the node nearest the goal
                  //!< (or reaches the goal without proof of optimality)
  kTimeout,       //!< the deadline passed before any path into the goal region was found
  kNoPath,        //!< the search space is exhausted, or max_expansions was reached, without a path
  kInvalidStart,  //!< start outside the map or its footprint in collision
  kInvalidGoal,   //!< goal outside the map, inside an obstacle, or no free pose in its region
};
/// "exact", "approximate", "timeout", "no_path", "invalid_start", "invalid_goal".
const char* toString(PlanStatus status);

/// One stride of a plan: the control and what the model predicts for it.
struct PlannedStride {
  GaitCommand control;
  Prediction prediction;
  double duration = 0.0;           //!< [s]
  double energy = 0.0;             //!< [J], transition_energy included
  double transition_energy = 0.0;  //!< [J] of the change of f from the previous stride (params)
  double length = 0.0;             //!< [m]
  double cost = 0.0;               //!< stepCost of the planner's cost function (+ transition for energy)
  Pose2D end;                      //!< predicted pose at the end of the stride
};

/// A plan: the stride sequence and its predicted totals.
struct Plan {
  PlanStatus status = PlanStatus::kNoPath;
  std::string message;  //!< one line describing the outcome
  Pose2D start;
  GoalRegion goal;
  std::vector<PlannedStride> strides;
  double cost = 0.0;              //!< sum of stride costs (J or m)
  double energy = 0.0;            //!< sum of stride energies [J]
  double distance = 0.0;          //!< sum of stride lengths [m]
  double duration = 0.0;          //!< sum of stride durations [s]
  std::size_t expansions = 0;     //!< nodes expanded by this call
  double planning_time_ms = 0.0;  //!< wall time of this call [ms]
  /// exact or approximate: strides hold a path.
  bool found() const { return status == PlanStatus::kExact || status == PlanStatus::kApproximate; }
};

/// Counters of the current search.
struct SearchStats {
  std::size_t nodes = 0;                  //!< grid cells touched (including the virtual goal)
  std::size_t edges = 0;                  //!< live strides in the graph (blocked ones included)
  std::size_t strides_checked = 0;        //!< strides checked for collisions since the last solve(); a stride
                                          //!< is checked only once it could improve its cell (replan() included)
  std::size_t edges_rechecked = 0;        //!< strides re-checked by the last replan()
  std::size_t edges_rekeyed = 0;          //!< strides moved to another cell by the last replan() (fine region changed)
  std::size_t total_expansions = 0;       //!< since the last solve(), replans included
  std::size_t state_changes = 0;          //!< expansions that moved a node's state (cheaper merge), last call
  std::size_t underconsistent = 0;        //!< expansions that raised g to infinity, last call
  std::size_t dropped_controls = 0;       //!< sampled controls refused (non-positive cost or speed)
  double heuristic_cost_per_metre = 0.0;  //!< the heuristic's multiplier
  std::size_t heuristic_walls =
      0;  //!< walls the geodesic heuristic goes around, last solve() (PlannerParams::wall_selection)
  std::size_t heuristic_corners = 0;  //!< corners the obstacle heuristic's wavefront reached, last solve() (0: reused)
  TurnBound turn_bound;               //!< the obstacle heuristic's (no bound: curvature 0), last solve()
  int refinements = 0;                //!< finer searches after exhausted ones, last solve() (refine_on_exhaustion)
  bool shifted = false;               //!< the last solve() searched on shifted cells (shift_on_exhaustion)
};

/// One branch of the search tree (Fig. 1): a propagated stride.
struct TreeEdge {
  Pose2D from;
  Pose2D to;
  bool blocked = false;  //!< the stride collides
};

/// The stride frequency in @p domain's f range whose straight stride (DY at the range's centre,
/// 0 for LLAMA) costs least per metre of chord under @p cost; among equal costs (the distance
/// cost's are all 1) the one that spends least energy per metre. Scans 1,001 frequencies.
double cheapestStraightFrequency(const Model& model, const CostFunction& cost, const ControlDomain& domain);

/// The sampler @p params name, with @p n controls over @p domain; the turns sampler at
/// params.turn_frequency, or at cheapestStraightFrequency() when that is 0.
Status makePlannerSampler(const PlannerParams& params, const Model& model, const CostFunction& cost,
                          const ControlDomain& domain, int n, std::unique_ptr<Sampler>* out);

/// SBMPO (Section II-A): sample controls, propagate them through the model stride by stride,
/// merge the resulting states on an implicit (x, y, theta) grid, and optimise with LPA*.
///
/// Graph: a node is a grid cell; its state is the end state of its cheapest incoming stride
/// (a new state in an occupied cell replaces the old one only when it is cheaper), and its
/// strides start from that state. The goal region is one virtual node reached at zero cost from
/// every node whose state lies in it. LPA* keeps g and rhs per node; when a node's state changes
/// its old strides are removed and new ones generated, so the graph stays consistent with the
/// costs. After updateMap(), replan() re-checks only the strides near the changed cells and
/// repairs the previous search instead of starting over.
///
/// Not thread-safe; one planner per thread (the model may be shared).
class Planner {
 public:
  using Clock = std::chrono::steady_clock;

  /// @pre params.validate() is ok and the sampler's domain lies inside the model's domain.
  Planner(std::shared_ptr<const Model> model, std::unique_ptr<Sampler> sampler, std::unique_ptr<CostFunction> cost,
          const PlannerParams& params);
  ~Planner();
  Planner(const Planner&) = delete;
  Planner& operator=(const Planner&) = delete;

  /// Builds the sampler and cost function named by @p params (validated) over @p model.
  static Status create(const PlannerParams& params, std::shared_ptr<const Model> model, std::unique_ptr<Planner>* out);

  /// New map (any geometry); discards the search.
  Status setMap(const OccupancyGrid& grid);
  /// Obstacles changed in a map of the same geometry: keeps the search so that replan() can repair
  /// it (a different geometry behaves like setMap()).
  Status updateMap(const OccupancyGrid& grid);

  /// Plans from @p start into @p goal from scratch, by the deadline now + params.time_limit.
  Plan solve(const Pose2D& start, const GoalRegion& goal);
  Plan solve(const Pose2D& start, const GoalRegion& goal, Clock::time_point deadline);
  /// Repairs the last search after updateMap() (same start and goal): same cost as solve() on the
  /// new map, usually far fewer expansions. Without a previous solve() it returns kNoPath.
  Plan replan();
  Plan replan(Clock::time_point deadline);
  /// Forgets the search (the map stays).
  void clear();
  bool hasSearch() const;

  /// Energy [J] of changing the stride frequency from @p from_f to @p to_f between consecutive
  /// strides (PlannerParams::transition_energy_per_hz); from a stand (@p from_f <= 0: the plan's
  /// first stride) the start's, PlannerParams::start_energy_per_hz * @p to_f.
  double transitionEnergy(double from_f, double to_f) const {
    return from_f > 0.0 ? params_.transition_energy_per_hz * std::abs(to_f - from_f)
                        : params_.start_energy_per_hz * to_f;
  }
  /// What that change adds to the search cost: its energy for the energy cost; for the distance
  /// cost PlannerParams::transition_distance_per_hz * |df| (nothing from a stand).
  double transitionCost(double from_f, double to_f) const {
    if (energy_cost_) return transitionEnergy(from_f, to_f);
    return from_f > 0.0 ? params_.transition_distance_per_hz * std::abs(to_f - from_f) : 0.0;
  }

  /// True when the stride from @p from with control @p u stays clear of obstacles at every pose.
  bool strideCollisionFree(const Pose2D& from, const GaitCommand& u) const;

  /// Checks LPA*'s invariants on the whole graph (rhs = min over live incoming strides of g + c,
  /// back-pointers, queue membership and keys, strides start at their node's state). For tests;
  /// O(graph). Returns the first violation.
  Status checkInvariants() const;

  const SearchStats& stats() const { return stats_; }
  /// Every stride generated by the current search (live ones).
  std::vector<TreeEdge> searchTree() const;
  const CollisionChecker& collisionChecker() const;
  const PlannerParams& params() const { return params_; }
  const Model& model() const { return *model_; }
  const CostFunction& costFunction() const { return *cost_; }
  const Sampler& sampler() const { return *sampler_; }

 private:
  struct Impl;
  /// A new search from @p start at the current cells (the body of solve()).
  Plan startSearch(const Pose2D& start, const GoalRegion& goal, Clock::time_point deadline, Clock::time_point t0);
  /// Runs LPA* to its end or a limit and builds the plan; @p t0 is when the call began.
  Plan runSearch(Clock::time_point deadline, Clock::time_point t0);
  /// Fills @p plan and returns true when the map, @p start or @p goal must be refused.
  bool refuse(const Pose2D& start, const GoalRegion& goal, Clock::time_point t0, Plan* plan) const;

  std::shared_ptr<const Model> model_;
  std::unique_ptr<Sampler> sampler_;
  std::unique_ptr<CostFunction> cost_;
  PlannerParams params_;
  bool energy_cost_ = false;  //!< cost_ is the energy cost (transitions count in the search)
  SearchStats stats_;
  std::unique_ptr<Impl> impl_;
};

}  // namespace sbmpo_planner
