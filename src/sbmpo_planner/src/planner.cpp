#include "sbmpo_planner/planner.h"

#include <chrono>
#include <cmath>
#include <cstddef>
#include <string>

#include "planner_impl.h"

namespace sbmpo_planner {
namespace {

/// Storage for this many expansions is reserved when a planner is made (address space only: pages
/// come as a search touches them), so that the first search does not grow it by copying.
constexpr std::size_t kReservedExpansions = 8192;

}  // namespace

const char* toString(PlanStatus status) {
  switch (status) {
    case PlanStatus::kExact:
      return "exact";
    case PlanStatus::kApproximate:
      return "approximate";
    case PlanStatus::kTimeout:
      return "timeout";
    case PlanStatus::kNoPath:
      return "no_path";
    case PlanStatus::kInvalidStart:
      return "invalid_start";
    case PlanStatus::kInvalidGoal:
      return "invalid_goal";
  }
  return "unknown";
}

Planner::Planner(std::shared_ptr<const Model> model, std::unique_ptr<Sampler> sampler,
                 std::unique_ptr<CostFunction> cost, const PlannerParams& params)
    : model_(std::move(model)),
      sampler_(std::move(sampler)),
      cost_(std::move(cost)),
      params_(params),
      impl_(std::make_unique<Impl>(*this)) {
  energy_cost_ = cost_->name() == "energy";
  impl_->setResolution(0);
  impl_->nodes.reserve(kReservedExpansions * 5 / 4);  // 1.2 nodes per expansion on the bundled problems
  impl_->edges.reserve(kReservedExpansions * static_cast<std::size_t>(sampler_->samplesPerExpansion() + 1));
  impl_->heap.reserve(kReservedExpansions);
  impl_->heading_cs.reserve(kReservedExpansions * 5 / 4);
  impl_->index.reserve(kReservedExpansions * 5 / 4);
}

Planner::~Planner() = default;

Status Planner::create(const PlannerParams& params, std::shared_ptr<const Model> model, std::unique_ptr<Planner>* out) {
  const Status valid = params.validate();
  if (!valid.ok()) return valid;
  if (!model) return Status::failure("planner needs a model");
  if (params.propagation != model->propagation()) {
    return Status::failure(std::string("params.propagation is '") + toString(params.propagation) +
                           "' but the model propagates '" + toString(model->propagation()) + "'");
  }
  // The plan's controls: the model's domain with DY turn_margin inside its bounds.
  ControlDomain domain = model->domain();
  domain.dy_min += params.turn_margin;
  domain.dy_max -= params.turn_margin;
  if (!(domain.dy_min < domain.dy_max)) {
    return Status::failure("turn_margin " + std::to_string(params.turn_margin) +
                           " leaves no DY of the model's range [" + std::to_string(model->domain().dy_min) + ", " +
                           std::to_string(model->domain().dy_max) + "]");
  }
  std::unique_ptr<CostFunction> cost = makeCostFunction(params.cost);
  std::unique_ptr<Sampler> sampler;
  const Status s = makePlannerSampler(params, *model, *cost, domain, params.samples_per_expansion, &sampler);
  if (!s.ok()) return s;
  *out = std::make_unique<Planner>(std::move(model), std::move(sampler), std::move(cost), params);
  return Status::success();
}

Status Planner::setMap(const OccupancyGrid& grid) {
  Status s = impl_->checker.setMap(grid);
  if (s.ok() && impl_->softZone()) s = impl_->soft_checker.setMap(grid);
  if (s.ok() && impl_->softZone()) impl_->zone_masks.build(impl_->checker, impl_->soft_checker);
  impl_->has_map = s.ok();
  impl_->resetSearch();
  if (s.ok()) impl_->updateWalls();
  if (s.ok()) impl_->updateField(false);
  return s;
}

Status Planner::updateMap(const OccupancyGrid& grid) {
  if (!impl_->has_map || !sameGeometry(impl_->checker.grid(), grid)) return setMap(grid);
  const Box2 changed = changedRegion(impl_->checker.grid(), grid);
  Status s = impl_->checker.setMap(grid);
  if (s.ok() && impl_->softZone()) s = impl_->soft_checker.setMap(grid);
  if (s.ok() && impl_->softZone()) impl_->zone_masks.build(impl_->checker, impl_->soft_checker);
  if (!s.ok()) {
    impl_->has_map = false;
    impl_->resetSearch();
    return s;
  }
  impl_->pending.extend(changed);
  impl_->updateWalls();
  impl_->updateField(true);
  impl_->pending_fine.extend(impl_->fineRegionChange(changed));
  return Status::success();
}

void Planner::clear() { impl_->resetSearch(); }
bool Planner::hasSearch() const { return impl_->has_search; }
const CollisionChecker& Planner::collisionChecker() const { return impl_->checker; }

Plan Planner::solve(const Pose2D& start, const GoalRegion& goal) {
  return solve(
      start, goal,
      Clock::now() + std::chrono::duration_cast<Clock::duration>(std::chrono::duration<double>(params_.time_limit)));
}

Plan Planner::solve(const Pose2D& start_in, const GoalRegion& goal, Clock::time_point deadline) {
  const Clock::time_point t0 = Clock::now();
  Impl& m = *impl_;
  stats_ = SearchStats();
  m.setResolution(0);
  m.xy_shift = 0.0;
  Plan plan = startSearch(start_in, goal, deadline, t0);
  std::size_t expansions = plan.expansions;
  // Merging lost the way through: the same cells shifted by half a cell (shift_on_exhaustion),
  // then finer cells (refine_on_exhaustion).
  if (m.last_end == SearchEnd::kExhausted && params_.shift_on_exhaustion && Clock::now() < deadline) {
    m.xy_shift = 0.5;
    stats_.shifted = true;
    plan = startSearch(start_in, goal, deadline, t0);
    expansions += plan.expansions;
    plan.message += " (search 2 on cells shifted by half a cell after an exhausted one; " + std::to_string(expansions) +
                    " expansions in all)";
    if (m.last_end == SearchEnd::kExhausted) m.xy_shift = 0.0;
  }
  while (m.last_end == SearchEnd::kExhausted && stats_.refinements < params_.refine_on_exhaustion &&
         Clock::now() < deadline) {
    m.setResolution(++stats_.refinements);
    plan = startSearch(start_in, goal, deadline, t0);
    expansions += plan.expansions;
    plan.message += " (search " + std::to_string(stats_.refinements + (stats_.shifted ? 2 : 1)) + " on cells of " +
                    std::to_string(1.0 / m.inv_xy) + " m and " + std::to_string(m.heading_cells) +
                    " headings after exhausted coarser ones; " + std::to_string(expansions) + " expansions in all)";
  }
  return plan;
}

Plan Planner::startSearch(const Pose2D& start_in, const GoalRegion& goal, Clock::time_point deadline,
                          Clock::time_point t0) {
  Impl& m = *impl_;
  m.resetSearch();
  m.last_end = SearchEnd::kConverged;  // a refused request ends no search
  Pose2D start = start_in;
  start.yaw = wrapAngle(start.yaw);
  Plan plan;
  if (refuse(start, goal, t0, &plan)) return plan;
  if (sampler_->fixedSet()) {
    m.buildFixedPrimitives();
    stats_.dropped_controls = 0;
    for (std::size_t i = 0; i < m.fixed_count; ++i) stats_.dropped_controls += m.prims[i].valid ? 0 : 1;
  }
  m.start = start;
  m.goal = goal;
  stats_.heuristic_cost_per_metre = params_.heuristic == HeuristicKind::kNone ? 0.0 : m.costPerMetre();
  m.makeHeuristic(stats_.heuristic_cost_per_metre);
  if (params_.heuristic == HeuristicKind::kObstacle &&
      m.field.lowerBound(start.x, start.y) >= DistanceField::kUnreachable) {
    // The wavefront's free space holds every trunk centre's: no search can get there either.
    plan.status = PlanStatus::kNoPath;
    plan.message = "goal unreachable: the obstacles enclose the start or the goal (obstacle heuristic's wavefront)";
    plan.planning_time_ms = std::chrono::duration<double, std::milli>(Clock::now() - t0).count();
    return plan;
  }
  m.findOrCreate(kGoalKey);          // node kGoalNode
  m.findOrCreate(m.cellKey(start));  // node kStartNode
  m.nodes[kStartNode].rhs = 0.0;
  m.nodes[kStartNode].rhs_state = start;
  m.nodes[kStartNode].state = start;
  m.nodes[kStartNode].h_state = m.nodes[kStartNode].h_rhs = m.pot(start);
  m.updateVertex(kStartNode);
  m.has_search = true;
  return runSearch(deadline, t0);
}

Plan Planner::replan() {
  return replan(Clock::now() +
                std::chrono::duration_cast<Clock::duration>(std::chrono::duration<double>(params_.time_limit)));
}

Plan Planner::replan(Clock::time_point deadline) {
  const Clock::time_point t0 = Clock::now();
  Impl& m = *impl_;
  Plan plan;
  if (!m.has_search) {
    plan.status = PlanStatus::kNoPath;
    plan.message = "replan() needs a previous solve() on this map";
    return plan;
  }
  if (refuse(m.start, m.goal, t0, &plan)) return plan;
  stats_.edges_rechecked = 0;
  stats_.edges_rekeyed = 0;
  // Plan from scratch (what a fresh planner does) when the graph is a new one.
  auto from_scratch = [&](const char* why) {
    Plan fresh = solve(m.start, m.goal, deadline);
    fresh.message += std::string(" (replan: ") + why + ", planned from scratch)";
    fresh.planning_time_ms = std::chrono::duration<double, std::milli>(Clock::now() - t0).count();
    return fresh;
  };
  // The geodesic heuristic's walls changed with the map: every reduced cost and with them the
  // merging change.
  if (!m.searchWallsCurrent()) return from_scratch("the heuristic's walls changed");
  if (params_.heuristic == HeuristicKind::kObstacle && !m.field_current)
    return from_scratch("the map freed cells of the obstacle heuristic's wavefront");
  // The last solve() ended on other cells than the params' (after an exhausted search): a fresh
  // solve() on the new map starts on the params' cells again, so the repair would answer for
  // another graph.
  if (stats_.shifted || stats_.refinements > 0) return from_scratch("the last search ran on shifted or finer cells");
  if (!m.pending_fine.empty()) {
    const Box2 region = m.pending_fine;
    m.pending_fine = Box2();
    // The start's own cell changed: the search's root is another node.
    if (m.cellKey(m.start) != m.nodes[kStartNode].key) return from_scratch("the start's grid cell changed");
    stats_.edges_rekeyed = m.rekeyStrides(region);
  }
  if (!m.pending.empty()) {
    // A stride can only change status if its swept footprint reaches a changed cell.
    // (The keep-clear zone reaches farther: a stride can enter or leave it from farther away.)
    // (maskReach(), not reach(): with reach() strides 1-2 cells farther out kept the status of the
    // old map, which checkInvariants() now compares with the checkers.)
    const Box2 region = m.pending.grown(m.softZone() ? m.soft_checker.maskReach() : m.checker.maskReach());
    const std::size_t n_edges = m.edges.size();
    for (std::size_t i = 0; i < n_edges; ++i) {
      Edge& ed = m.edges[i];
      // (An unchecked stride has not been used: it is checked against the new map when it is.)
      if (!ed.alive || ed.prim < 0 || !ed.checked) continue;
      const Primitive& p = m.prims[static_cast<size_t>(ed.prim)];
      const Pose2D from = m.nodes[ed.from].state;
      const Box2 swept{from.x - p.reach, from.y - p.reach, from.x + p.reach, from.y + p.reach};
      if (!swept.intersects(region)) continue;
      ++stats_.edges_rechecked;
      const double c = m.heading_cs[static_cast<size_t>(ed.from)][0],
                   sn = m.heading_cs[static_cast<size_t>(ed.from)][1];
      const bool free = m.strideFree(from, c, sn, p);
      const std::int32_t e = static_cast<std::int32_t>(i);
      const bool near = free && m.strideNear(from, c, sn, p, m.softClearance(from));
      const bool cost_changed = near != ed.near;
      if (cost_changed) ed.near = near;
      if (cost_changed && free && !ed.blocked) {
        // Still free, another cost: the node it leads to takes its best stride again.
        if (m.nodes[ed.to].best_edge == e) {
          m.recomputeRhs(ed.to);
          m.updateVertex(ed.to);
        } else if (std::isfinite(m.nodes[ed.from].g)) {
          m.relax(e);
        }
      } else if (free && ed.blocked) {
        ed.blocked = false;
        if (m.edges[i].to < 0) {
          const std::int32_t v = m.findOrCreate(m.cellKey(m.edges[i].end));
          m.edges[i].to = v;
          m.linkIn(e);
        }
        if (std::isfinite(m.nodes[m.edges[i].from].g)) m.relax(e);
      } else if (!free && !ed.blocked) {
        ed.blocked = true;
        if (m.nodes[ed.to].best_edge == e) {
          m.recomputeRhs(ed.to);
          m.updateVertex(ed.to);
        }
      }
    }
    m.pending = Box2();
  }
  return runSearch(deadline, t0);
}

Plan Planner::runSearch(Clock::time_point deadline, Clock::time_point t0) {
  Impl& m = *impl_;
  std::size_t expansions = 0;
  const SearchEnd end = m.computeShortestPath(deadline, &expansions);
  m.last_end = end;
  stats_.total_expansions += expansions;
  Plan plan = m.finish(end, expansions);
  stats_.nodes = m.nodes.size();
  stats_.edges = m.edges.size();
  plan.planning_time_ms = std::chrono::duration<double, std::milli>(Clock::now() - t0).count();
  return plan;
}

bool Planner::refuse(const Pose2D& start, const GoalRegion& goal, Clock::time_point t0, Plan* plan) const {
  plan->start = start;
  plan->goal = goal;
  std::string why;
  if (!impl_->has_map) {
    plan->status = PlanStatus::kInvalidStart;
    plan->message = "no map set";
  } else if (!impl_->validStart(start, &why)) {
    plan->status = PlanStatus::kInvalidStart;
    plan->message = why;
  } else if (!impl_->validGoal(goal, &why)) {
    plan->status = PlanStatus::kInvalidGoal;
    plan->message = why;
  }
  if (plan->message.empty()) return false;
  plan->planning_time_ms = std::chrono::duration<double, std::milli>(Clock::now() - t0).count();
  return true;
}

bool Planner::strideCollisionFree(const Pose2D& from, const GaitCommand& u) const {
  if (!impl_->has_map || !model_->domain().contains(u)) return false;
  // Build the primitive in a scratch copy so the planner's caches stay untouched.
  Impl& m = *impl_;
  const std::size_t samples_before = m.samples.size();
  Primitive p;
  const bool ok = m.buildPrimitive(u, &p) && m.strideFree(from, std::cos(from.yaw), std::sin(from.yaw), p);
  m.samples.resize(samples_before);
  return ok;
}

}  // namespace sbmpo_planner
