#include <gtest/gtest.h>

#include <fstream>
#include <functional>
#include <limits>
#include <random>

#include "sbmpo_planner/heuristic.h"
#include "sbmpo_planner/planner.h"
#include "test_helpers.h"

namespace sbmpo_planner {
namespace {

using test::box;
using test::cylinder;
using test::makeGrid;
using test::makePlanner;

OccupancyGrid fieldGrid(const std::vector<llama_world::Obstacle>& extra = {}) {
  // The analytic model turns with a radius of 1.6 m at best: obstacles leave room to steer.
  std::vector<llama_world::Obstacle> obs = {cylinder(4.0, 3.5, 0.35), cylinder(5.5, 2.3, 0.4), box(7.0, 4.3, 0.3, 1.6),
                                            cylinder(8.5, 1.6, 0.3)};
  obs.insert(obs.end(), extra.begin(), extra.end());
  return makeGrid(0.0, 12.0, 0.0, 6.0, 0.05, obs);
}

const Pose2D kStart{1.0, 3.0, 0.0};
const GoalRegion kGoal{11.0, 3.0, 0.4};

void expectSamePlan(const Plan& a, const Plan& b) {
  ASSERT_EQ(a.status, b.status);
  ASSERT_EQ(a.strides.size(), b.strides.size());
  EXPECT_EQ(a.cost, b.cost);
  for (size_t i = 0; i < a.strides.size(); ++i) {
    EXPECT_EQ(a.strides[i].control.f, b.strides[i].control.f);
    EXPECT_EQ(a.strides[i].control.dy, b.strides[i].control.dy);
    EXPECT_EQ(a.strides[i].end.x, b.strides[i].end.x);
    EXPECT_EQ(a.strides[i].end.y, b.strides[i].end.y);
  }
}

// ---- the planner contract, on every sampler ----

class PlannerContract : public ::testing::TestWithParam<std::string> {
 protected:
  PlannerParams params() const {
    PlannerParams p;
    p.sampler = test::parsed(GetParam(), parseSamplerKind);
    p.seed = 5;
    return p;
  }
};

TEST_P(PlannerContract, SolvesClearsAndSolvesAgainIdentically) {
  for (const std::string cost : {"energy", "distance"}) {
    PlannerParams p = params();
    p.cost = test::parsed(cost, parseCostKind);
    auto planner = makePlanner(p);
    ASSERT_NE(planner, nullptr);
    const OccupancyGrid grid = fieldGrid();
    ASSERT_TRUE(planner->setMap(grid).ok());
    const Plan first = planner->solve(kStart, kGoal);
    ASSERT_EQ(first.status, PlanStatus::kExact) << first.message;
    ASSERT_FALSE(first.strides.empty());
    EXPECT_TRUE(planner->checkInvariants().ok()) << planner->checkInvariants().error;
    EXPECT_TRUE(kGoal.contains(first.strides.back().end.x, first.strides.back().end.y));
    EXPECT_LT(test::repropagationError(first, planner->model()), 1e-9);
    EXPECT_FALSE(test::planCollides(first, planner->model(), grid, p.footprint));
    EXPECT_GT(first.expansions, 0u);
    double sum = 0.0;
    for (const PlannedStride& s : first.strides) {
      EXPECT_TRUE(planner->model().domain().contains(s.control));
      sum += s.cost;
    }
    EXPECT_NEAR(sum, first.cost, 1e-9 * first.cost);
    EXPECT_NEAR(cost == "energy" ? first.energy : first.distance, first.cost, 1e-9 * first.cost);

    planner->clear();
    EXPECT_FALSE(planner->hasSearch());
    expectSamePlan(first, planner->solve(kStart, kGoal));

    auto twin = makePlanner(p);  // same seed, separate planner
    twin->setMap(grid);
    expectSamePlan(first, twin->solve(kStart, kGoal));
  }
}

TEST_P(PlannerContract, DifferentSeedsChangeRandomisedSets) {
  if (GetParam() == "grid" || GetParam() == "turns") GTEST_SKIP() << "the " << GetParam() << " sampler has no seed";
  PlannerParams a = params(), b = params();
  b.seed = 99;
  auto pa = makePlanner(a), pb = makePlanner(b);
  pa->setMap(fieldGrid());
  pb->setMap(fieldGrid());
  const Plan x = pa->solve(kStart, kGoal), y = pb->solve(kStart, kGoal);
  ASSERT_TRUE(x.found() && y.found());
  EXPECT_NE(x.cost, y.cost);
}

INSTANTIATE_TEST_SUITE_P(AllSamplers, PlannerContract, ::testing::Values("halton", "grid", "random", "turns"));

TEST(TurnSampler, RunsAtTheFrequencyWhoseStraightStrideCostsLeastPerMetre) {
  // The analytic model's straight stride covers a = 0.33 m whatever f, for P / f = (p0 + p1 f^2) / f
  // of energy: least per metre at f = sqrt(p0 / p1) = 3.651 Hz. Every distance stride costs 1 per
  // metre, so the distance cost takes the same frequency, the one that spends least energy.
  const auto model = std::make_shared<AnalyticModel>();
  const AnalyticModelParams& a = model->params();
  const double best = std::sqrt(a.p0 / a.p1);
  const double step = (a.domain.f_max - a.domain.f_min) / 1000.0;
  for (const std::string cost : {"energy", "distance"}) {
    const std::unique_ptr<CostFunction> c = makeCostFunction(test::parsed(cost, parseCostKind));
    EXPECT_NEAR(cheapestStraightFrequency(*model, *c, a.domain), best, step) << cost;
    PlannerParams p;
    p.cost = test::parsed(cost, parseCostKind);
    p.sampler = SamplerKind::kTurns;
    p.samples_per_expansion = 7;
    std::unique_ptr<Sampler> sampler;
    ASSERT_TRUE(makePlannerSampler(p, *model, *c, a.domain, 7, &sampler).ok());
    std::vector<GaitCommand> set;
    sampler->sample(0, &set);
    ASSERT_EQ(set.size(), 7u);
    for (const GaitCommand& u : set) EXPECT_NEAR(u.f, best, step);
    // The planner's strides all run at it.
    auto planner = makePlanner(p, model);
    ASSERT_NE(planner, nullptr);
    planner->setMap(fieldGrid());
    const Plan plan = planner->solve(kStart, kGoal);
    ASSERT_EQ(plan.status, PlanStatus::kExact) << plan.message;
    for (const PlannedStride& st : plan.strides) EXPECT_EQ(st.control.f, set[0].f);
  }
  // A frequency set in the parameters is taken as it is, and one outside the domain is refused.
  PlannerParams p;
  p.sampler = SamplerKind::kTurns;
  p.turn_frequency = 3.0;
  const std::unique_ptr<CostFunction> c = makeCostFunction(CostKind::kEnergy);
  std::unique_ptr<Sampler> sampler;
  ASSERT_TRUE(makePlannerSampler(p, *model, *c, a.domain, 3, &sampler).ok());
  std::vector<GaitCommand> set;
  sampler->sample(0, &set);
  for (const GaitCommand& u : set) EXPECT_EQ(u.f, 3.0);
  p.turn_frequency = 6.0;
  std::unique_ptr<Planner> refused;
  const Status s = Planner::create(p, model, &refused);
  EXPECT_NE(s.error.find("frequency 6 Hz"), std::string::npos) << s.error;
  p.turn_frequency = -1.0;
  EXPECT_NE(p.validate().error.find("turn_frequency"), std::string::npos);
}

// ---- optimality against brute force ----

/// The cheapest control sequence to the goal region by depth-first enumeration; with @p per_hz,
/// each change of f between consecutive strides adds per_hz |df| (the energy cost's transitions).
double bruteForce(const Planner& planner, const Pose2D& start, const GoalRegion& goal,
                  const std::vector<GaitCommand>& controls, int max_depth, int* deepest, double per_hz = 0.0,
                  double start_per_hz = 0.0) {
  double best = std::numeric_limits<double>::infinity();
  double min_step = std::numeric_limits<double>::infinity();
  for (const GaitCommand& u : controls) {
    min_step = std::min(min_step, planner.costFunction().stepCost(planner.model().propagate(Pose2D{}, u)));
  }
  std::function<void(const Pose2D&, double, int, double)> dfs = [&](const Pose2D& s, double cost, int depth,
                                                                    double prev_f) {
    if (goal.contains(s.x, s.y)) {
      best = std::min(best, cost);
      *deepest = std::max(*deepest, depth);
      return;
    }
    if (depth == max_depth || cost + min_step >= best) return;
    for (const GaitCommand& u : controls) {
      if (!planner.strideCollisionFree(s, u)) continue;
      const Stride st = planner.model().propagate(s, u);
      const double transition = prev_f > 0.0 ? per_hz * std::abs(u.f - prev_f) : start_per_hz * u.f;
      dfs(st.end, cost + planner.costFunction().stepCost(st) + transition, depth + 1, u.f);
    }
  };
  dfs(start, 0.0, 0, -1.0);
  // Completeness of the depth limit: no sequence longer than max_depth can be cheaper (each one also
  // pays at least the cheapest start).
  double min_start = std::numeric_limits<double>::infinity();
  for (const GaitCommand& u : controls) min_start = std::min(min_start, start_per_hz * u.f);
  EXPECT_LT(best, (max_depth + 1) * min_step + min_start);
  return best;
}

/// A planner on @p p (its cost) over the fixed @p controls, with cells fine enough that no two
/// sequences of the brute-force tests merge.
std::unique_ptr<Planner> unmergedPlanner(PlannerParams p, const std::vector<GaitCommand>& controls) {
  p.xy_resolution = 0.001;
  p.heading_cells = 4096;
  std::unique_ptr<CostFunction> c = makeCostFunction(p.cost);
  return std::make_unique<Planner>(test::analyticModel(), std::make_unique<test::ListSampler>(controls), std::move(c),
                                   p);
}

TEST(PlannerOptimality, EqualsBruteForceOnASmallProblem) {
  const std::vector<GaitCommand> controls = {{3.65, 0.0}, {3.0, 0.1}, {4.5, -0.1}};
  // The box blocks the straight line: the optimum must steer around it.
  const OccupancyGrid free_grid = makeGrid(0.0, 4.0, 0.0, 3.0, 0.05);
  const OccupancyGrid grid = makeGrid(0.0, 4.0, 0.0, 3.0, 0.05, {box(1.9, 1.1, 0.2, 0.3)});
  const Pose2D start{0.7, 1.5, 0.0};
  const GoalRegion goal{3.2, 1.5, 0.3};
  for (const std::string cost : {"energy", "distance"}) {
    PlannerParams p;
    p.cost = test::parsed(cost, parseCostKind);
    const auto owned = unmergedPlanner(p, controls);
    Planner& planner = *owned;
    ASSERT_TRUE(planner.setMap(grid).ok());
    const Plan plan = planner.solve(start, goal);
    ASSERT_EQ(plan.status, PlanStatus::kExact) << plan.message;
    int deepest = 0;
    const double best = bruteForce(planner, start, goal, controls, 11, &deepest);
    ASSERT_TRUE(std::isfinite(best));
    EXPECT_NEAR(plan.cost, best, 1e-9 * best) << cost;
    EXPECT_GE(deepest, 6);
    ASSERT_TRUE(planner.setMap(free_grid).ok());
    const double unobstructed = bruteForce(planner, start, goal, controls, 11, &deepest);
    EXPECT_LT(unobstructed, best);  // the obstacle matters
    EXPECT_NEAR(planner.solve(start, goal).cost, unobstructed, 1e-9 * unobstructed);
  }
}

TEST(PlannerOptimality, EqualsBruteForceWithTransitionEnergy) {
  // As above, with a transition energy large enough to change the optimum: the plan's cost is the
  // brute-force optimum of stride energies plus per_hz |df| at every change of f, and its
  // predicted energy is that sum.
  const std::vector<GaitCommand> controls = {{3.65, 0.0}, {3.0, 0.1}, {4.5, -0.1}, {4.5, 0.1}};
  const OccupancyGrid grid = makeGrid(0.0, 4.0, 0.0, 3.0, 0.05, {box(1.9, 1.1, 0.2, 0.3)});
  const Pose2D start{0.7, 1.5, 0.0};
  const GoalRegion goal{3.2, 1.5, 0.3};
  double without = 0.0;
  // The last case adds the start from a stand: start_per_hz times the first stride's f.
  for (const auto& [per_hz, start_per_hz] : {std::pair<double, double>{0.0, 0.0}, {400.0, 0.0}, {400.0, 150.0}}) {
    PlannerParams p;
    p.cost = CostKind::kEnergy;
    p.transition_energy_per_hz = per_hz;
    p.start_energy_per_hz = start_per_hz;
    const auto owned = unmergedPlanner(p, controls);
    Planner& planner = *owned;
    ASSERT_TRUE(planner.setMap(grid).ok());
    const Plan plan = planner.solve(start, goal);
    ASSERT_EQ(plan.status, PlanStatus::kExact) << plan.message;
    int deepest = 0;
    // The start energy is paid once, so the depth bound needs more room with it.
    const double best =
        bruteForce(planner, start, goal, controls, start_per_hz > 0.0 ? 12 : 10, &deepest, per_hz, start_per_hz);
    ASSERT_TRUE(std::isfinite(best));
    EXPECT_NEAR(plan.cost, best, 1e-9 * best) << per_hz;
    double sum = 0.0, transitions = 0.0;
    for (std::size_t i = 0; i < plan.strides.size(); ++i) {
      const double expected = i == 0 ? start_per_hz * plan.strides[0].control.f
                                     : per_hz * std::abs(plan.strides[i].control.f - plan.strides[i - 1].control.f);
      EXPECT_NEAR(plan.strides[i].transition_energy, expected, 1e-9);
      sum += plan.strides[i].energy;
      transitions += plan.strides[i].transition_energy;
    }
    EXPECT_NEAR(plan.energy, sum, 1e-9 * sum);
    EXPECT_NEAR(plan.cost, plan.energy, 1e-9 * plan.energy);  // the energy cost is the energy
    if (per_hz == 0.0) {
      without = best;
      EXPECT_EQ(transitions, 0.0);
    } else {
      EXPECT_GT(best, without);  // the changes of f (and the start) cost energy
    }
  }
}

TEST(PlannerOptimality, TransitionsAddToTheDistancePlansEnergyNotToItsCost) {
  PlannerParams p;
  p.cost = CostKind::kDistance;
  p.transition_energy_per_hz = 100.0;
  auto with = makePlanner(p);
  p.transition_energy_per_hz = 0.0;
  auto without = makePlanner(p);
  with->setMap(fieldGrid());
  without->setMap(fieldGrid());
  const Plan a = with->solve(kStart, kGoal), b = without->solve(kStart, kGoal);
  ASSERT_TRUE(a.found() && b.found());
  EXPECT_EQ(a.cost, b.cost);  // the same search
  double transitions = 0.0;
  for (const PlannedStride& s : a.strides) transitions += s.transition_energy;
  EXPECT_GT(transitions, 0.0);
  EXPECT_NEAR(a.energy, b.energy + transitions, 1e-6 * a.energy);
}

TEST(PlannerOptimality, DistancePlansPayForChangesOfFInTheirCostOnly) {
  // transition_distance_per_hz: the distance plan's cost is the brute-force optimum of stride
  // lengths plus per_hz |df| at every change of f (none from the stand); its distance stays the sum
  // of its stride lengths, and with the price the plan changes f less.
  const std::vector<GaitCommand> controls = {{3.65, 0.0}, {3.0, 0.1}, {4.5, -0.1}, {4.5, 0.1}, {3.0, -0.1}};
  const OccupancyGrid grid = makeGrid(0.0, 4.0, 0.0, 3.0, 0.05, {box(1.9, 1.1, 0.2, 0.3)});
  const Pose2D start{0.7, 1.5, 0.0};
  const GoalRegion goal{3.2, 1.5, 0.3};
  double changes_without = 0.0;
  for (const double per_hz : {0.0, 0.5}) {
    PlannerParams p;
    p.cost = CostKind::kDistance;
    p.transition_distance_per_hz = per_hz;
    const auto owned = unmergedPlanner(p, controls);
    Planner& planner = *owned;
    ASSERT_TRUE(planner.setMap(grid).ok());
    const Plan plan = planner.solve(start, goal);
    ASSERT_EQ(plan.status, PlanStatus::kExact) << plan.message;
    int deepest = 0;
    const double best = bruteForce(planner, start, goal, controls, 11, &deepest, per_hz, 0.0);
    ASSERT_TRUE(std::isfinite(best));
    EXPECT_NEAR(plan.cost, best, 1e-9 * best) << per_hz;
    double length = 0.0, changes = 0.0;
    for (std::size_t i = 0; i < plan.strides.size(); ++i) {
      length += plan.strides[i].length;
      if (i > 0) changes += std::abs(plan.strides[i].control.f - plan.strides[i - 1].control.f);
    }
    EXPECT_NEAR(plan.distance, length, 1e-9 * length);
    EXPECT_NEAR(plan.cost, length + per_hz * changes, 1e-9 * plan.cost);
    if (per_hz == 0.0) {
      changes_without = changes;
      EXPECT_GT(changes, 0.0);  // the price has something to change
    } else {
      EXPECT_LT(changes, changes_without);
    }
  }
}

TEST(PlannerParams, TurnMarginKeepsThePlansTurnGainsInsideTheModelsRange) {
  // Both costs: without the margin the field's plans use turn gains beyond 0.1; with 0.02 none
  // does, and the plan still reaches the goal. (With 0.04 the energy search on this field finds no
  // path: merging, docs/navigation.md.)
  for (const char* cost : {"energy", "distance"}) {
    double widest = 0.0;
    for (const double margin : {0.0, 0.02}) {
      PlannerParams p;
      p.cost = test::parsed(cost, parseCostKind);
      p.turn_margin = margin;
      p.turn_bound_bearing = 4.0;  // with it the field's plans turn less, and the margin changes nothing
      auto planner = makePlanner(p);
      planner->setMap(fieldGrid());
      const Plan plan = planner->solve(kStart, kGoal);
      ASSERT_TRUE(plan.found()) << cost << " " << margin << ": " << plan.message;
      double largest = 0.0;
      for (const PlannedStride& s : plan.strides) largest = std::max(largest, std::abs(s.control.dy));
      if (margin == 0.0) {
        widest = largest;
      } else {
        EXPECT_LE(largest, 0.12 - margin + 1e-12) << cost;
      }
    }
    EXPECT_GT(widest, 0.1) << cost << ": the margin has nothing to change";
  }
}

TEST(PlannerParams, SoftZoneKeepsThePlanClearWhereRoomCostsLittle) {
  // The field's optimal plans pass obstacles at the 0.1 m inflation; with a keep-clear zone of 0.2 m
  // beyond it, priced at half a stride's cost, they keep 0.3 m everywhere for a small detour. The
  // plan's cost holds the penalty of the strides in the zone, its energy and distance do not.
  for (const char* cost : {"energy", "distance"}) {
    PlannerParams p;
    p.cost = test::parsed(cost, parseCostKind);
    auto tight = makePlanner(p);
    tight->setMap(fieldGrid());
    const Plan close = tight->solve(kStart, kGoal);
    ASSERT_TRUE(close.found()) << close.message;
    FootprintParams zone = p.footprint;
    zone.inflation += 0.2;
    EXPECT_TRUE(test::planCollides(close, tight->model(), fieldGrid(), zone)) << cost << ": nothing to keep clear of";

    p.soft_inflation = 0.2;
    p.soft_penalty = 0.5;
    auto planner = makePlanner(p);
    planner->setMap(fieldGrid());
    const Plan clear = planner->solve(kStart, kGoal);
    ASSERT_EQ(clear.status, PlanStatus::kExact) << clear.message;
    EXPECT_FALSE(test::planCollides(clear, planner->model(), fieldGrid(), zone)) << cost;
    EXPECT_LT(test::repropagationError(clear, planner->model()), 1e-9);
    const double detour = std::string(cost) == "energy" ? clear.energy / close.energy : clear.distance / close.distance;
    EXPECT_GE(detour, 1.0 - 1e-9) << cost;
    EXPECT_LT(detour, 1.05) << cost;
    // Out of the zone the cost is the paper's: the sum of the strides' costs, no penalty in it.
    double sum = 0.0;
    for (const PlannedStride& st : clear.strides) sum += st.cost;
    EXPECT_NEAR(clear.cost, sum, 1e-9 * sum);
    EXPECT_NEAR(clear.cost, std::string(cost) == "energy" ? clear.energy : clear.distance, 1e-9 * clear.cost) << cost;
  }
}

TEST(PlannerParams, SoftZonePenaltyIsPaidForEveryStrideInsideIt) {
  // A slot 1.0 m wide and 5 m long in a wall across the map (0.3 m beside the trunk): the zone of
  // 0.2 m beyond the 0.1 m inflation covers it whole, so every stride in it pays the penalty and
  // the plan's cost exceeds its energy by half the energy of those strides.
  const OccupancyGrid grid = makeGrid(0.0, 12.0, 0.0, 6.0, 0.05, {box(6.0, 1.25, 5.0, 2.5), box(6.0, 4.75, 5.0, 2.5)});
  PlannerParams p;
  p.soft_inflation = 0.2;
  p.soft_penalty = 0.5;
  auto planner = makePlanner(p);
  planner->setMap(grid);
  const Plan plan = planner->solve(kStart, kGoal);
  ASSERT_EQ(plan.status, PlanStatus::kExact) << plan.message;
  double penalised = 0.0, sum = 0.0;
  for (const PlannedStride& st : plan.strides) {
    sum += st.cost;
    const double paid = st.cost - st.energy;
    if (paid > 1e-9) {
      EXPECT_NEAR(paid, 0.5 * (st.energy - st.transition_energy), 1e-9 * st.energy);
      penalised += paid;
    }
  }
  EXPECT_NEAR(plan.cost, sum, 1e-9 * sum);
  EXPECT_GT(penalised, 0.1 * plan.energy);  // the corridor is 5 m of the 10 m
  EXPECT_NEAR(plan.cost, plan.energy + penalised, 1e-9 * plan.cost);
}

TEST(PlannerParams, RefineOnExhaustionSearchesFinerCellsWhenMergingLostTheWay) {
  // With the turn margin of 0.04 the energy search on the field runs out of graph (the merged
  // states cannot turn past the obstacles); on finer cells it finds a collision-free plan. (With the
  // turn bound the coarse search keeps the turning states and finds it at once.)
  PlannerParams p;
  p.cost = CostKind::kEnergy;
  p.turn_margin = 0.04;
  p.turn_bound_bearing = 4.0;
  auto coarse = makePlanner(p);
  coarse->setMap(fieldGrid());
  const Plan lost = coarse->solve(kStart, kGoal);
  ASSERT_EQ(lost.status, PlanStatus::kNoPath);
  ASSERT_NE(lost.message.find("exhausted"), std::string::npos) << lost.message;
  EXPECT_EQ(coarse->stats().refinements, 0);
  p.refine_on_exhaustion = 2;
  auto refined = makePlanner(p);
  refined->setMap(fieldGrid());
  const Plan found = refined->solve(kStart, kGoal);
  ASSERT_EQ(found.status, PlanStatus::kExact) << found.message;
  EXPECT_GE(refined->stats().refinements, 1);
  EXPECT_NE(found.message.find("after exhausted coarser ones"), std::string::npos) << found.message;
  EXPECT_FALSE(test::planCollides(found, refined->model(), fieldGrid(), p.footprint));
  // The next solve() starts on the params' cells again, and a search that does not run out is not
  // repeated: the same plan as without the option.
  p.turn_margin = 0.0;
  auto with = makePlanner(p);
  p.refine_on_exhaustion = 0;
  auto without = makePlanner(p);
  with->setMap(fieldGrid());
  without->setMap(fieldGrid());
  EXPECT_EQ(with->solve(kStart, kGoal).cost, without->solve(kStart, kGoal).cost);
  EXPECT_EQ(with->stats().refinements, 0);
  const Plan again = refined->solve(kStart, kGoal);
  EXPECT_EQ(again.cost, found.cost);  // deterministic, and the cells were reset first
}

TEST(PlannerParams, ShiftOnExhaustionFindsTheWayOnHalfShiftedCells) {
  // Where the start lies against the cell boundaries decides which states merging keeps: from
  // starts a centimetre apart the field's energy search (turn margin 0.03) runs out of graph or
  // not (17 of 30 here). With shift_on_exhaustion the exhausted ones search again on cells shifted
  // by half a cell, at the coarse cells' cost, and most find an exact plan (11 of the 17); a
  // search that does not exhaust is not repeated. (With the turn bound none of the 30 exhausts.)
  PlannerParams p;
  p.cost = CostKind::kEnergy;
  p.turn_margin = 0.03;
  p.turn_bound_bearing = 4.0;
  auto plain = makePlanner(p);
  p.shift_on_exhaustion = true;
  auto shifted = makePlanner(p);
  plain->setMap(fieldGrid());
  shifted->setMap(fieldGrid());
  int exhausted = 0, recovered = 0;
  for (int k = 0; k < 30; ++k) {
    const Pose2D start{1.0 + 0.01 * k, 3.0, 0.0};
    const Plan a = plain->solve(start, kGoal);
    const Plan b = shifted->solve(start, kGoal);
    if (a.status == PlanStatus::kExact) {
      EXPECT_FALSE(shifted->stats().shifted);
      EXPECT_EQ(a.cost, b.cost);
      continue;
    }
    ASSERT_NE(a.message.find("exhausted"), std::string::npos) << a.message;
    ++exhausted;
    EXPECT_TRUE(shifted->stats().shifted);
    if (b.status != PlanStatus::kExact) continue;
    ++recovered;
    EXPECT_NE(b.message.find("shifted by half a cell"), std::string::npos) << b.message;
    EXPECT_FALSE(test::planCollides(b, shifted->model(), fieldGrid(), p.footprint));
    EXPECT_TRUE(kGoal.contains(b.strides.back().end.x, b.strides.back().end.y));
    if (recovered == 1) {
      // replan() after it answers like a fresh solve() on the new map, which starts on the
      // params' cells again: it plans from scratch.
      const OccupancyGrid changed = fieldGrid({cylinder(2.0, 5.3, 0.2)});
      ASSERT_TRUE(shifted->updateMap(changed).ok());
      const Plan repaired = shifted->replan();
      EXPECT_NE(repaired.message.find("planned from scratch"), std::string::npos) << repaired.message;
      auto fresh = makePlanner(p);
      fresh->setMap(changed);
      EXPECT_EQ(repaired.cost, fresh->solve(start, kGoal).cost);
      ASSERT_TRUE(shifted->setMap(fieldGrid()).ok());
    }
  }
  EXPECT_GT(exhausted, 0);
  EXPECT_GT(recovered, exhausted / 2);
}

// ---- admissibility ----

/// The true cost-to-go's stand-in: Dijkstra (no heuristic) on a finer grid, same sampler and cost.
std::unique_ptr<Planner> uninformedReference(PlannerParams p, const OccupancyGrid& grid) {
  p.heuristic = HeuristicKind::kNone;
  p.xy_resolution = 0.1;
  p.heading_cells = 64;
  auto reference = makePlanner(p);
  reference->setMap(grid);
  return reference;
}

TEST(PlannerHeuristic, NeverExceedsTheCostToGo) {
  const OccupancyGrid grid = fieldGrid();
  std::mt19937_64 rng(17);
  std::uniform_real_distribution<double> ux(6.5, 10.5), uy(1.0, 5.0), uth(-M_PI, M_PI);
  for (const std::string sampler : {"halton", "random"}) {
    for (const std::string cost : {"energy", "distance"}) {
      PlannerParams p;
      p.cost = test::parsed(cost, parseCostKind);
      p.sampler = test::parsed(sampler, parseSamplerKind);
      auto informed = makePlanner(p);
      informed->setMap(grid);
      auto reference = uninformedReference(p, grid);
      int tested = 0;
      for (int i = 0; i < 40 && tested < 6; ++i) {
        const Pose2D s{ux(rng), uy(rng), uth(rng)};
        const Plan truth = reference->solve(s, kGoal);
        if (truth.status != PlanStatus::kExact) continue;
        const Plan plan = informed->solve(s, kGoal);  // sets the heuristic's cost per metre
        const GoalRegionHeuristic h(kGoal, informed->stats().heuristic_cost_per_metre);
        EXPECT_LE(h.costToGo(s), truth.cost) << sampler << " " << cost;
        if (!plan.found()) continue;  // the coarser grid may merge away the only way out
        EXPECT_LE(h.costToGo(s), plan.cost);
        // And stride by stride: h(start) - h(end) never exceeds the stride's cost (consistency).
        Pose2D from = s;
        for (const PlannedStride& st : plan.strides) {
          EXPECT_LE(h.costToGo(from) - h.costToGo(st.end), st.cost * (1.0 + 1e-12));
          from = st.end;
        }
        ++tested;
      }
      EXPECT_GE(tested, 3);
    }
  }
}

TEST(PlannerHeuristic, GeodesicBoundGoesAroundWallsAndStaysBelowTheCostToGo) {
  // A 4 m wall with a gap at its upper end; the goal behind it.
  const OccupancyGrid grid = makeGrid(0.0, 12.0, 0.0, 6.0, 0.05, {box(6.0, 2.0, 0.3, 4.0)});
  const GoalRegion goal{10.5, 2.0, 0.4};
  CollisionChecker checker;
  ASSERT_TRUE(checker.setMap(grid).ok());
  const std::vector<Box2> walls = extractWalls(checker, 2.0, 4);
  ASSERT_FALSE(walls.empty());
  for (const Box2& w : walls) {  // inside the region no trunk centre can reach
    for (double x = w.x_min; x <= w.x_max; x += 0.05)
      for (double y = w.y_min; y <= w.y_max; y += 0.05) EXPECT_TRUE(checker.blockedForAllHeadings(x, y));
  }
  std::mt19937_64 rng(31);
  std::uniform_real_distribution<double> ux(1.0, 5.0), uy(0.8, 5.2), uth(-M_PI, M_PI);
  for (const std::string cost : {"energy", "distance"}) {
    PlannerParams p;
    p.cost = test::parsed(cost, parseCostKind);
    auto informed = makePlanner(p);
    informed->setMap(grid);
    auto reference = uninformedReference(p, grid);
    int tested = 0;
    for (int i = 0; i < 30 && tested < 5; ++i) {
      const Pose2D s{ux(rng), uy(rng), uth(rng)};
      const Plan truth = reference->solve(s, goal);
      if (truth.status != PlanStatus::kExact) continue;
      informed->solve(s, goal);
      const double w = informed->stats().heuristic_cost_per_metre;
      const GeodesicHeuristic geo(goal, w, walls);
      const GoalRegionHeuristic euclid(goal, w);
      EXPECT_LE(geo.costToGo(s), truth.cost) << cost;
      EXPECT_GE(geo.costToGo(s), euclid.costToGo(s));
      if (s.y < 3.5) {
        EXPECT_GT(geo.costToGo(s), euclid.costToGo(s));  // the wall is in the way
      }
      ++tested;
    }
    EXPECT_GE(tested, 3);
  }
}

TEST(PlannerHeuristic, GeodesicCellCacheAnswersBitForBitTheExactQuery) {
  // Two walls with a gap (the gap scenario's shape), a U of three walls, and walls that touch.
  struct Case {
    std::vector<llama_world::Obstacle> obstacles;
    GoalRegion goal;
  };
  const std::vector<Case> cases = {
      {{box(8.0, -2.8, 0.4, 10.4), box(8.0, 5.8, 0.4, 4.4)}, {16.0, 0.0, 0.5}},
      {{box(8.0, 0.0, 0.4, 8.0), box(10.0, 3.8, 4.4, 0.4), box(10.0, -3.8, 4.4, 0.4)}, {10.0, 0.0, 0.5}},
      {{box(6.0, 0.0, 0.5, 6.0), box(8.0, 2.75, 4.5, 0.5)}, {12.0, -4.0, 0.4}},
  };
  std::mt19937_64 rng(7);
  for (const Case& c : cases) {
    const OccupancyGrid grid = makeGrid(-2.0, 20.0, -8.0, 8.0, 0.05, c.obstacles);
    CollisionChecker checker;
    ASSERT_TRUE(checker.setMap(grid).ok());
    const std::vector<Box2> walls = extractWalls(checker, 2.0, 4);
    ASSERT_GE(walls.size(), 2u);
    const Box2 region = gridBounds(grid);
    const GeodesicHeuristic cached(c.goal, 1.0, walls, region);
    std::uniform_real_distribution<double> ux(region.x_min, region.x_max), uy(region.y_min, region.y_max);
    int around = 0;
    for (int i = 0; i < 40000; ++i) {
      // Random points, and points on cell edges and on the walls' edges and corner lines.
      double x = ux(rng), y = uy(rng);
      // (On the edges of the deepest quarters, which include the cells' own edges.)
      const double edge = GeodesicHeuristic::kCacheCell / (1 << GeodesicHeuristic::kSplitLevels);
      if (i % 4 == 1) x = region.x_min + edge * std::round((x - region.x_min) / edge);
      if (i % 4 == 2) y = walls[static_cast<size_t>(i) % walls.size()].y_max;
      if (i % 4 == 3) x = walls[static_cast<size_t>(i) % walls.size()].x_min;
      const double exact = cached.distanceToGoalExact(x, y);
      ASSERT_EQ(cached.distanceToGoal(x, y), exact) << "at " << x << ", " << y;
      around += exact > std::hypot(x - c.goal.x, y - c.goal.y) ? 1 : 0;
    }
    EXPECT_GT(around, 1000);  // the walls are in the way of many points
    // Most cells are certified; quarters of the rest are too, down to kSplitLevels (the others fall
    // back to the exact query).
    EXPECT_GT(cached.cellsCertified(), cached.cellsClassified() * 3 / 4);
    EXPECT_GT(cached.quartersCertified(), cached.quartersClassified() / 3);
  }
}

/// Reference visibility: the segment from (ax, ay) to (bx, by) meets no open wall, by separating
/// axes (x, y and the segment's normal; strict overlaps only, so touching a wall is seeing past it).
bool segmentClear(double ax, double ay, double bx, double by, const std::vector<Box2>& walls) {
  const double nx = -(by - ay), ny = bx - ax, c = nx * ax + ny * ay;
  for (const Box2& w : walls) {
    if (!(std::max(ax, bx) > w.x_min && std::min(ax, bx) < w.x_max)) continue;
    if (!(std::max(ay, by) > w.y_min && std::min(ay, by) < w.y_max)) continue;
    double lo = std::numeric_limits<double>::infinity(), hi = -lo;
    for (const double x : {w.x_min, w.x_max})
      for (const double y : {w.y_min, w.y_max}) {
        lo = std::min(lo, nx * x + ny * y);
        hi = std::max(hi, nx * x + ny * y);
      }
    if (lo < c && c < hi) return false;
  }
  return true;
}

TEST(VisibilityFan, SeesWhatASegmentTestSeesAndCertifiesSquares) {
  // Overlapping and touching walls; targets in the open and on wall corners (as the geodesic
  // heuristic's are), random points and small squares.
  const std::vector<Box2> walls = {{4.0, -3.0, 4.5, 3.0},
                                   {4.0, 2.5, 9.0, 3.0},
                                   {8.5, -1.0, 9.0, 3.0},
                                   {6.0, -6.0, 7.0, -2.0},
                                   {6.5, -2.5, 10.0, -2.0}};
  std::vector<Eigen::Vector2d> targets = {{12.0, 0.0}, {0.0, 0.0},  {6.3, 0.4},  {4.0, -3.0},
                                          {9.0, 3.0},  {7.0, -6.0}, {10.0, -2.5}};
  // Every corner and every crossing of two walls' sides: half the points fall within 5 cm of one.
  std::vector<Eigen::Vector2d> spots;
  for (const Box2& a : walls)
    for (const Box2& b : walls)
      for (const double x : {a.x_min, a.x_max})
        for (const double y : {b.y_min, b.y_max})
          if (x >= b.x_min && x <= b.x_max && y >= a.y_min && y <= a.y_max) spots.emplace_back(x, y);
  std::mt19937_64 rng(3);
  std::uniform_real_distribution<double> ux(-2.0, 14.0), uy(-8.0, 8.0), side(0.05, 0.6), near(-0.05, 0.05);
  for (const Eigen::Vector2d& t : targets) {
    const VisibilityFan fan(t.x(), t.y(), walls);
    int hidden = 0;
    for (int i = 0; i < 40000; ++i) {
      double x = ux(rng), y = uy(rng);
      if (i % 2) {
        const Eigen::Vector2d& c = spots[static_cast<std::size_t>(i / 2) % spots.size()];
        x = c.x() + near(rng);
        y = c.y() + near(rng);
      }
      const bool clear = segmentClear(t.x(), t.y(), x, y, walls);
      ASSERT_EQ(fan.sees(x, y), clear) << "target " << t.transpose() << ", point " << x << ", " << y;
      hidden += clear ? 0 : 1;
    }
    EXPECT_GT(hidden, 1000) << t.transpose();
    int certified = 0;
    for (int i = 0; i < 3000; ++i) {
      const double x0 = ux(rng), y0 = uy(rng), a = side(rng);
      const int v = fan.squareVisibility(x0, y0, x0 + a, y0 + a);
      if (v < 0) continue;
      ++certified;
      for (int j = 0; j <= 8; ++j)  // its corners, edges and inside
        for (int k = 0; k <= 8; ++k) {
          const double x = j == 8 ? x0 + a : x0 + a * j / 8.0, y = k == 8 ? y0 + a : y0 + a * k / 8.0;
          ASSERT_EQ(fan.sees(x, y), v == 1)
              << "square at " << x0 << ", " << y0 << " side " << a << ": " << x << ", " << y;
        }
    }
    EXPECT_GT(certified, 2400) << t.transpose();  // most small squares are certified
  }
}

TEST(PlannerHeuristic, WallsOnTheWayAreTheOnesTheShortestPathRunsInto) {
  const auto same = [](const Box2& a, const Box2& b) {
    return a.x_min == b.x_min && a.y_min == b.y_min && a.x_max == b.x_max && a.y_max == b.y_max;
  };
  // A wall across the straight line with a gap above it, the wall above the gap, and one beside
  // the way behind the wall: only the first is on the way.
  {
    const std::vector<Box2> walls = {{12.0, -6.0, 12.4, -3.0}, {7.8, 3.6, 8.2, 8.0}, {7.8, -8.0, 8.2, 2.4}};
    const GoalRegion goal{16.0, 0.0, 0.5};
    const std::vector<Box2> taken = wallsOnTheWay(goal, 0.0, 0.0, walls);
    ASSERT_EQ(taken.size(), 1u);
    EXPECT_TRUE(same(taken[0], walls[2]));
    // From high up the line crosses the wall above the gap, and the way around its lower end
    // nothing else; from behind the walls it crosses nothing.
    const std::vector<Box2> high = wallsOnTheWay(goal, 0.0, 7.5, walls);
    ASSERT_EQ(high.size(), 1u);
    EXPECT_TRUE(same(high[0], walls[1]));
    EXPECT_TRUE(wallsOnTheWay(goal, 10.0, 3.0, walls).empty());
  }
  // A U around the start opening away from the goal: the straight line meets its bottom, the way
  // around the bottom's upper end then meets the upper arm, the way around both the lower arm (the
  // bottom's lower end is nearer then); the way out past the upper arm's end meets nothing more.
  // Taken in the candidates' order.
  {
    const std::vector<Box2> walls = {{-3.0, -2.4, 2.4, -2.0}, {-3.0, 2.0, 2.4, 2.4}, {2.0, -2.4, 2.4, 2.4}};
    const GoalRegion goal{10.0, 1.0, 0.5};
    const std::vector<Box2> taken = wallsOnTheWay(goal, 0.0, 0.0, walls);
    ASSERT_EQ(taken.size(), 3u);
    for (size_t i = 0; i < 3; ++i) EXPECT_TRUE(same(taken[i], walls[i])) << i;
    // The path around the walls taken: clear of them, as long as the heuristic's distance, and out
    // of the U past the upper arm's end.
    const GeodesicHeuristic geo(goal, 1.0, taken);
    const std::vector<Eigen::Vector2d> path = geo.pathToGoal(0.0, 0.0);
    ASSERT_GE(path.size(), 4u);
    double length = 0.0;
    for (size_t k = 0; k + 1 < path.size(); ++k) {
      EXPECT_TRUE(segmentClear(path[k].x(), path[k].y(), path[k + 1].x(), path[k + 1].y(), taken)) << k;
      length += (path[k + 1] - path[k]).norm();
    }
    EXPECT_NEAR(length, geo.distanceToGoalExact(0.0, 0.0), 1e-9);
    EXPECT_DOUBLE_EQ(path[1].x(), -3.0);
    EXPECT_DOUBLE_EQ(path[1].y(), 2.0);
  }
  // No walls, or a start that sees the goal: nothing to take.
  EXPECT_TRUE(wallsOnTheWay({5.0, 0.0, 0.5}, 0.0, 0.0, {}).empty());
  EXPECT_TRUE(wallsOnTheWay({5.0, 0.0, 0.5}, 0.0, 0.0, {{2.0, 1.0, 3.0, 4.0}}).empty());
}

TEST(PlannerHeuristic, WallSelectionOnTheWayPlansLikeAllWallsAroundFewerOfThem) {
  // The gap scenario's shape, with a third wall beside the way behind the first.
  const OccupancyGrid grid = makeGrid(-2.0, 20.0, -8.0, 8.0, 0.05,
                                      {box(8.0, -2.8, 0.4, 10.4), box(8.0, 5.8, 0.4, 4.4), box(12.0, -5.0, 0.4, 4.0)});
  const Pose2D start{0.0, 0.0, 0.0};
  const GoalRegion goal{16.0, 0.0, 0.5};
  PlannerParams p;
  p.max_walls = 8;
  std::vector<std::size_t> walls;
  std::vector<double> costs;
  for (const std::string selection : {"all", "on_the_way"}) {
    p.wall_selection = test::parsed(selection, parseWallSelection);
    auto planner = makePlanner(p);
    ASSERT_TRUE(planner->setMap(grid).ok());
    const Plan plan = planner->solve(start, goal);
    ASSERT_EQ(plan.status, PlanStatus::kExact) << selection << ": " << plan.message;
    walls.push_back(planner->stats().heuristic_walls);
    costs.push_back(plan.cost);
  }
  EXPECT_GE(walls[0], 3u);                           // every wall (the c-space shapes may take two rectangles)
  EXPECT_GE(walls[1], 1u);                           // the one across the straight line
  EXPECT_LT(walls[1], walls[0]);                     // not the wall above the gap nor the one beside the way
  EXPECT_NEAR(costs[1], costs[0], 0.02 * costs[0]);  // a lower bound either way; merging may differ
  EXPECT_NE(parseWallSelection("nearest", &p.wall_selection).error.find("wall_selection"), std::string::npos);
}

// ---- LPA*: incremental replanning ----

/// Crossing of the plan with the line x = @p x (the y of the first stride end beyond it).
double crossing(const Plan& plan, double x) {
  for (const PlannedStride& s : plan.strides)
    if (s.end.x > x) return s.end.y;
  return plan.goal.y;
}

TEST(PlannerReplan, AddingAnObstacleAcrossThePlanMatchesAFreshPlan) {
  // The Euclidean heuristic does not depend on the map, so any barrier keeps the graph's merging;
  // the geodesic one stays the same for barriers shorter than its walls (wall_min_length).
  struct Case {
    std::string heuristic;
    double x, length;  // barrier across the plan at x, 0.3 m thick
  };
  // With fine_xy_factor 3 the barrier also changes the clearance-adaptive cells around it; with a
  // keep-clear zone (soft_inflation) strides near it change their cost without being blocked.
  struct Variant {
    int fine;
    double soft;
  };
  for (const Variant& v : {Variant{1, 0.0}, Variant{3, 0.0}, Variant{1, 0.2}})
    for (const Case& c : {Case{"euclidean", 8.0, 2.0}, Case{"geodesic", 10.0, 0.8}}) {
      const int fine = v.fine;
      const std::string& heuristic = c.heuristic;
      for (const std::string cost : {"energy", "distance"}) {
        PlannerParams p;
        p.cost = test::parsed(cost, parseCostKind);
        p.heuristic = test::parsed(heuristic, parseHeuristicKind);
        p.fine_xy_factor = fine;
        p.soft_inflation = v.soft;
        p.soft_penalty = 0.5;
        auto planner = makePlanner(p);
        const OccupancyGrid before = fieldGrid();
        planner->setMap(before);
        const Plan original = planner->solve(kStart, kGoal);
        ASSERT_EQ(original.status, PlanStatus::kExact);
        const OccupancyGrid after = fieldGrid({box(c.x, crossing(original, c.x), 0.3, c.length)});
        ASSERT_TRUE(planner->updateMap(after).ok());
        const Plan repaired = planner->replan();
        ASSERT_EQ(repaired.status, PlanStatus::kExact) << repaired.message;
        EXPECT_TRUE(planner->checkInvariants().ok()) << planner->checkInvariants().error;
        EXPECT_FALSE(test::planCollides(repaired, planner->model(), after, p.footprint));
        EXPECT_GT(repaired.cost, original.cost);
        EXPECT_LT(test::repropagationError(repaired, planner->model()), 1e-9);

        auto fresh = makePlanner(p);
        fresh->setMap(after);
        const Plan scratch = fresh->solve(kStart, kGoal);
        ASSERT_EQ(scratch.status, PlanStatus::kExact);
        EXPECT_NEAR(repaired.cost, scratch.cost, 1e-9 * scratch.cost) << heuristic << " " << cost;
        EXPECT_LT(repaired.expansions, scratch.expansions) << heuristic << " " << cost;
        EXPECT_GT(planner->stats().edges_rechecked, 0u);
        // The barrier narrows the passage, so cells near it became fine ones (fine_xy_factor) and
        // strides ending there moved to them: the repair covers that graph change as well.
        if (fine > 1)
          EXPECT_GT(planner->stats().edges_rekeyed, 0u) << heuristic << " " << cost;
        else
          EXPECT_EQ(planner->stats().edges_rekeyed, 0u);

        // Removing it again returns to the original optimum.
        ASSERT_TRUE(planner->updateMap(before).ok());
        const Plan back = planner->replan();
        ASSERT_EQ(back.status, PlanStatus::kExact);
        EXPECT_NEAR(back.cost, original.cost, 1e-9 * original.cost);
        EXPECT_LT(back.expansions, original.expansions);
        EXPECT_TRUE(planner->checkInvariants().ok()) << planner->checkInvariants().error;
      }
    }
}

TEST(PlannerReplan, ANewHeuristicWallMeansAFreshSearch) {
  PlannerParams p;
  p.cost = CostKind::kDistance;
  auto planner = makePlanner(p);
  planner->setMap(fieldGrid());
  const Plan original = planner->solve(kStart, kGoal);
  ASSERT_EQ(original.status, PlanStatus::kExact);
  const OccupancyGrid after = fieldGrid({box(8.0, crossing(original, 8.0), 0.3, 2.4)});
  planner->updateMap(after);
  const Plan repaired = planner->replan();
  auto fresh = makePlanner(p);
  fresh->setMap(after);
  const Plan scratch = fresh->solve(kStart, kGoal);
  ASSERT_EQ(repaired.status, PlanStatus::kExact);
  expectSamePlan(repaired, scratch);
  EXPECT_EQ(repaired.expansions, scratch.expansions);
}

TEST(PlannerReplan, NothingChangedMeansNothingToDo) {
  auto planner = makePlanner(PlannerParams());
  planner->setMap(fieldGrid());
  const Plan a = planner->solve(kStart, kGoal);
  const Plan b = planner->replan();
  expectSamePlan(a, b);
  EXPECT_EQ(b.expansions, 0u);
  auto fresh = makePlanner(PlannerParams());
  EXPECT_EQ(fresh->replan().status, PlanStatus::kNoPath);  // no search to repair
}

TEST(PlannerLazyChecks, StridesAreCheckedOnlyWhenTheyCouldImproveTheirCell) {
  // Strides enter the graph unchecked and are checked for collisions when a lower bound of their
  // cost could improve their cell. checkInvariants() counts every stride with its true status, so
  // it fails if skipping a check changed any rhs.
  for (const double soft : {0.0, 0.2})
    for (const std::string cost : {"energy", "distance"}) {
      PlannerParams p;
      p.cost = test::parsed(cost, parseCostKind);
      p.soft_inflation = soft;
      p.soft_penalty = 0.5;
      auto planner = makePlanner(p);
      const OccupancyGrid grid = fieldGrid();
      planner->setMap(grid);
      const Plan plan = planner->solve(kStart, kGoal);
      ASSERT_EQ(plan.status, PlanStatus::kExact) << plan.message;
      EXPECT_TRUE(planner->checkInvariants().ok()) << planner->checkInvariants().error;
      EXPECT_FALSE(test::planCollides(plan, planner->model(), grid, p.footprint));
      const SearchStats& st = planner->stats();
      EXPECT_GT(st.strides_checked, 0u);
      EXPECT_LT(st.strides_checked, st.edges) << cost << " " << soft;
      // The search tree reports every stride's true status, checked or not: a free stride ends free.
      std::size_t blocked = 0;
      for (const TreeEdge& e : planner->searchTree()) {
        if (e.blocked)
          ++blocked;
        else
          EXPECT_FALSE(planner->collisionChecker().blocked(e.to.x, e.to.y, e.to.yaw));
      }
      EXPECT_GT(blocked, 0u);
    }
}

// ---- refused requests and limits ----

TEST(PlannerStatus, RefusesBadStartsAndGoals) {
  auto planner = makePlanner(PlannerParams());
  EXPECT_EQ(planner->solve(kStart, kGoal).status, PlanStatus::kInvalidStart);  // no map yet
  planner->setMap(fieldGrid());
  EXPECT_EQ(planner->solve({-1.0, 3.0, 0.0}, kGoal).status, PlanStatus::kInvalidStart);
  EXPECT_EQ(planner->solve({4.0, 3.5, 0.0}, kGoal).status, PlanStatus::kInvalidStart);  // inside a cylinder
  EXPECT_EQ(planner->solve({4.0, 2.9, 0.0}, kGoal).status, PlanStatus::kInvalidStart);  // footprint overlaps it
  EXPECT_EQ(planner->solve({0.2, 3.0, 0.0}, kGoal).status, PlanStatus::kInvalidStart);  // sticks out of the map
  EXPECT_EQ(planner->solve(kStart, {13.0, 3.0, 0.4}).status, PlanStatus::kInvalidGoal);
  EXPECT_EQ(planner->solve(kStart, {5.0, 2.2, 0.3}).status, PlanStatus::kInvalidGoal);  // inside a cylinder
  EXPECT_EQ(planner->solve(kStart, {11.0, 3.0, 0.0}).status, PlanStatus::kInvalidGoal);
  const Plan p = planner->solve({4.0, 2.9, 0.0}, kGoal);
  EXPECT_FALSE(p.message.empty());
  EXPECT_TRUE(p.strides.empty());
}

TEST(PlannerStatus, UnreachableGoalEndsWithNoPath) {
  // A closed ring of walls around the goal: the reachable space is finite.
  const OccupancyGrid grid = fieldGrid(
      {box(10.0, 3.0, 0.2, 2.4), box(11.0, 4.1, 2.2, 0.2), box(11.0, 1.9, 2.2, 0.2), box(12.0, 3.0, 0.2, 2.4)});
  PlannerParams p;
  auto planner = makePlanner(p);
  planner->setMap(grid);
  const Plan plan = planner->solve(kStart, {11.0, 3.0, 0.3});
  EXPECT_EQ(plan.status, PlanStatus::kNoPath) << plan.message;
  EXPECT_LT(plan.expansions, static_cast<size_t>(p.max_expansions));
  EXPECT_TRUE(plan.strides.empty());
}

TEST(PlannerStatus, LimitsStopTheSearch) {
  PlannerParams p;
  p.max_expansions = 50;
  auto planner = makePlanner(p);
  planner->setMap(fieldGrid());
  Plan plan = planner->solve(kStart, kGoal);
  EXPECT_EQ(plan.status, PlanStatus::kNoPath);
  EXPECT_EQ(plan.expansions, 50u);

  p.allow_approximate = true;
  planner = makePlanner(p);
  planner->setMap(fieldGrid());
  plan = planner->solve(kStart, kGoal);
  ASSERT_EQ(plan.status, PlanStatus::kApproximate);
  ASSERT_FALSE(plan.strides.empty());
  const Pose2D& end = plan.strides.back().end;
  EXPECT_LT(std::hypot(end.x - kGoal.x, end.y - kGoal.y), std::hypot(kStart.x - kGoal.x, kStart.y - kGoal.y) - 1.0);

  planner = makePlanner(PlannerParams());
  planner->setMap(fieldGrid());
  plan = planner->solve(kStart, kGoal, Planner::Clock::now() - std::chrono::seconds(1));
  EXPECT_EQ(plan.status, PlanStatus::kTimeout);
  EXPECT_EQ(plan.expansions, 0u);
}

TEST(PlannerStatus, StartInsideTheGoalIsAnEmptyExactPlan) {
  auto planner = makePlanner(PlannerParams());
  planner->setMap(fieldGrid());
  const Plan plan = planner->solve({10.9, 3.0, 0.0}, kGoal);
  EXPECT_EQ(plan.status, PlanStatus::kExact);
  EXPECT_TRUE(plan.strides.empty());
  EXPECT_EQ(plan.cost, 0.0);
}

// ---- parameters ----

TEST(PlannerParams, ValidateNamesTheBadField) {
  EXPECT_TRUE(PlannerParams().validate().ok());
  PlannerParams p;
  EXPECT_NE(parseCostKind("time", &p.cost).error.find("cost must be 'energy' or 'distance'"), std::string::npos);
  p = PlannerParams();
  p.time_limit = 1e308;  // overflowed the deadline's clock: a time-out at once
  EXPECT_EQ(p.validate().error, "time_limit must be in (0, 3600] s");
  p = PlannerParams();
  p.footprint.length = 1e308;  // planned, with cell offsets past int
  EXPECT_EQ(p.validate().error, "footprint: length must be in (0, 50] m");
  p = PlannerParams();
  p.xy_resolution = 0.0;
  EXPECT_NE(p.validate().error.find("xy_resolution"), std::string::npos);
  p = PlannerParams();
  p.footprint.inflation = -0.1;
  EXPECT_NE(p.validate().error.find("inflation"), std::string::npos);
  p = PlannerParams();
  EXPECT_FALSE(parsePropagation("euler", &p.propagation).ok());
  p = PlannerParams();
  p.fine_xy_factor = 0;
  EXPECT_NE(p.validate().error.find("fine_xy_factor"), std::string::npos);
  p = PlannerParams();
  p.fine_clearance = -0.1;
  EXPECT_NE(p.validate().error.find("fine_clearance"), std::string::npos);
  p = PlannerParams();
  p.start_energy_per_hz = std::nan("");
  EXPECT_NE(p.validate().error.find("start_energy_per_hz"), std::string::npos);
  p = PlannerParams();
  p.transition_energy_per_hz = -1.0;
  EXPECT_NE(p.validate().error.find("transition_energy_per_hz"), std::string::npos);
  p = PlannerParams();
  p.transition_distance_per_hz = std::numeric_limits<double>::infinity();
  EXPECT_NE(p.validate().error.find("transition_distance_per_hz"), std::string::npos);
  p = PlannerParams();
  p.refine_on_exhaustion = 5;
  EXPECT_NE(p.validate().error.find("refine_on_exhaustion"), std::string::npos);
  p = PlannerParams();
  p.soft_inflation = -0.1;
  EXPECT_NE(p.validate().error.find("soft_inflation"), std::string::npos);
  p = PlannerParams();
  p.soft_penalty = std::numeric_limits<double>::quiet_NaN();
  EXPECT_NE(p.validate().error.find("soft_penalty"), std::string::npos);
  p = PlannerParams();
  p.turn_margin = -0.01;
  EXPECT_NE(p.validate().error.find("turn_margin"), std::string::npos);
  p = PlannerParams();
  p.turn_margin = 0.12;  // the analytic model's DY range is [-0.12, 0.12]: nothing left
  std::unique_ptr<Planner> none;
  const Status refused = Planner::create(p, test::analyticModel(), &none);
  EXPECT_NE(refused.error.find("turn_margin"), std::string::npos) << refused.error;
  std::unique_ptr<Planner> planner;
  p = PlannerParams();
  p.propagation = Propagation::kArc;  // the analytic model propagates "paper"
  EXPECT_FALSE(Planner::create(p, test::analyticModel(), &planner).ok());
}

TEST(PlannerParams, InstalledConfigHoldsTheDefaults) {
  PlannerParams p;
  p.samples_per_expansion = 1;  // overwritten by the file
  ASSERT_TRUE(loadPlannerParams(defaultParamsFile(), &p).ok()) << loadPlannerParams(defaultParamsFile(), &p).error;
  const PlannerParams d;
  EXPECT_EQ(p.cost, d.cost);
  EXPECT_EQ(p.sampler, d.sampler);
  EXPECT_EQ(p.samples_per_expansion, d.samples_per_expansion);
  EXPECT_EQ(p.xy_resolution, d.xy_resolution);
  EXPECT_EQ(p.heading_cells, d.heading_cells);
  EXPECT_EQ(p.fine_xy_factor, d.fine_xy_factor);
  EXPECT_EQ(p.fine_clearance, d.fine_clearance);
  EXPECT_EQ(p.footprint.length, d.footprint.length);
  EXPECT_EQ(p.footprint.inflation, d.footprint.inflation);
  EXPECT_EQ(p.max_expansions, d.max_expansions);
  EXPECT_EQ(p.time_limit, d.time_limit);
  // The departures: the file sets the fitted transition and start energies, the defaults are the paper's 0.
  EXPECT_GT(p.transition_energy_per_hz, 0.0);
  EXPECT_EQ(d.transition_energy_per_hz, 0.0);
  EXPECT_GT(p.start_energy_per_hz, 0.0);  // and the fitted start from a stand
  EXPECT_EQ(d.start_energy_per_hz, 0.0);
  // The option measured and left off (docs/navigation.md): the paper's distance cost.
  EXPECT_EQ(p.transition_distance_per_hz, d.transition_distance_per_hz);
  EXPECT_GT(p.turn_margin, 0.0);  // the plans' turns leave the tracker room to correct
  EXPECT_EQ(d.turn_margin, 0.0);
  EXPECT_GT(p.refine_on_exhaustion, 0);  // and the finer searches after an exhausted one
  EXPECT_EQ(d.refine_on_exhaustion, 0);
  EXPECT_TRUE(p.shift_on_exhaustion);  // first on half-shifted cells
  EXPECT_FALSE(d.shift_on_exhaustion);
  EXPECT_GT(p.soft_inflation, 0.0);  // and the keep-clear zone, off by default
  EXPECT_GT(p.soft_penalty, 0.0);
  EXPECT_EQ(d.soft_inflation * d.soft_penalty, 0.0);
  PlannerParams q;
  EXPECT_FALSE(loadPlannerParams("/nonexistent/sbmpo.yaml", &q).ok());
  const std::string file = ::testing::TempDir() + "/sbmpo_bad.yaml";
  std::ofstream(file) << "cost: energy\nsamples: 3\n";
  const Status unknown = loadPlannerParams(file, &q);
  EXPECT_NE(unknown.error.find("unknown key 'samples'"), std::string::npos) << unknown.error;
  std::ofstream(file) << "footprint: {length: -1}\n";
  EXPECT_NE(loadPlannerParams(file, &q).error.find("length"), std::string::npos);
  EXPECT_EQ(q.footprint.length, 0.7);  // unchanged on failure
}

TEST(PlannerParams, OverlaysReadTheirBaseFirst) {
  const std::string dir = ::testing::TempDir();
  std::ofstream(dir + "/base_a.yaml") << "samples_per_expansion: 9\nheading_cells: 64\nfootprint: {length: 0.8}\n";
  std::ofstream(dir + "/overlay_a.yaml") << "base: base_a.yaml\nheading_cells: 32\nfootprint: {width: 0.5}\n";
  PlannerParams p;
  Status s = loadPlannerParams(dir + "/overlay_a.yaml", &p);
  ASSERT_TRUE(s.ok()) << s.error;
  EXPECT_EQ(p.samples_per_expansion, 9);  // from the base
  EXPECT_EQ(p.heading_cells, 32);         // the overlay's
  EXPECT_EQ(p.footprint.length, 0.8);
  EXPECT_EQ(p.footprint.width, 0.5);
  std::ofstream(dir + "/cycle_a.yaml") << "base: cycle_b.yaml\n";
  std::ofstream(dir + "/cycle_b.yaml") << "base: cycle_a.yaml\n";
  s = loadPlannerParams(dir + "/cycle_a.yaml", &p);
  EXPECT_NE(s.error.find("cycle"), std::string::npos) << s.error;
  std::ofstream(dir + "/orphan.yaml") << "base: nowhere.yaml\n";
  s = loadPlannerParams(dir + "/orphan.yaml", &p);
  EXPECT_NE(s.error.find("orphan.yaml: base 'nowhere.yaml' not found"), std::string::npos) << s.error;
}

}  // namespace
}  // namespace sbmpo_planner
