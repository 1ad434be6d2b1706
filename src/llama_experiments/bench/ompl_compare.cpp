// Peer comparison: the bundled scenarios solved by SBMPO and by OMPL 1.5 control planners (SST,
// RRT, KPIECE1, PDST) that use the same stride model as state propagator (one control per stride,
// duration 1 / f), the same stride collision check and the same costs. Prints, per problem and
// planner, the time to the first solution and the cost after equal time budgets (median over
// trials) as a Markdown table.
// Run: rosrun llama_experiments ompl_compare [--trials N] [--budgets 0.1,1] [--first-cap S] [--seed S]
#include <ompl/base/Goal.h>
#include <ompl/base/OptimizationObjective.h>
#include <ompl/base/ProjectionEvaluator.h>
#include <ompl/base/goals/GoalRegion.h>
#include <ompl/base/spaces/RealVectorStateSpace.h>
#include <ompl/base/spaces/SE2StateSpace.h>
#include <ompl/control/PathControl.h>
#include <ompl/control/SimpleSetup.h>
#include <ompl/control/planners/kpiece/KPIECE1.h>
#include <ompl/control/planners/pdst/PDST.h>
#include <ompl/control/planners/rrt/RRT.h>
#include <ompl/control/planners/sst/SST.h>
#include <ompl/control/spaces/RealVectorControlSpace.h>
#include <ompl/util/Console.h>
#include <ompl/util/RandomNumbers.h>
#include <CLI/CLI.hpp>

#include <algorithm>
#include <chrono>
#include <cstdio>
#include <limits>
#include <sstream>

#include "sbmpo_planner/plan_io.h"
#include "sbmpo_planner/planner.h"
#include "sbmpo_planner/stride_model_adapter.h"

namespace ob = ompl::base;
namespace oc = ompl::control;
using sbmpo_planner::GaitCommand;
using sbmpo_planner::Planner;
using sbmpo_planner::PlanningProblem;
using sbmpo_planner::Pose2D;

namespace {

using Clock = std::chrono::steady_clock;

/// The state: the trunk pose (SE2) plus, in a weightless component, the cost of the stride that
/// produced it (-1 marks a colliding stride, which the validity checker refuses). SST's motion
/// cost between a parent and a child is the child's stride cost.
ob::StateSpacePtr makeSpace(const sbmpo_planner::OccupancyGrid& grid) {
  auto se2 = std::make_shared<ob::SE2StateSpace>();
  ob::RealVectorBounds b(2);
  b.setLow(0, grid.origin_x);
  b.setHigh(0, grid.origin_x + grid.width * grid.resolution);
  b.setLow(1, grid.origin_y);
  b.setHigh(1, grid.origin_y + grid.height * grid.resolution);
  se2->setBounds(b);
  auto cost = std::make_shared<ob::RealVectorStateSpace>(1);
  cost->setBounds(-1.0, 1e6);
  auto space = std::make_shared<ob::CompoundStateSpace>();
  space->addSubspace(se2, 1.0);
  space->addSubspace(cost, 0.0);
  return space;
}

const ob::SE2StateSpace::StateType& pose(const ob::State* s) {
  return *s->as<ob::CompoundState>()->as<ob::SE2StateSpace::StateType>(0);
}
double& strideCost(ob::State* s) {
  return s->as<ob::CompoundState>()->as<ob::RealVectorStateSpace::StateType>(1)->values[0];
}
double strideCost(const ob::State* s) {
  return s->as<ob::CompoundState>()->as<ob::RealVectorStateSpace::StateType>(1)->values[0];
}

class XYProjection : public ob::ProjectionEvaluator {
 public:
  explicit XYProjection(const ob::StateSpacePtr& space) : ob::ProjectionEvaluator(space) {}
  unsigned int getDimension() const override { return 2; }
  void defaultCellSizes() override { cellSizes_ = {0.5, 0.5}; }
  void project(const ob::State* s, Eigen::Ref<Eigen::VectorXd> out) const override {
    out[0] = pose(s).getX();
    out[1] = pose(s).getY();
  }
};

class StridePropagator : public oc::StatePropagator {
 public:
  StridePropagator(const oc::SpaceInformationPtr& si, const Planner& planner)
      : oc::StatePropagator(si), planner_(planner) {}
  void propagate(const ob::State* from, const oc::Control* control, double /*duration*/, ob::State* to) const override {
    const double* u = control->as<oc::RealVectorControlSpace::ControlType>()->values;
    const Pose2D s{pose(from).getX(), pose(from).getY(), pose(from).getYaw()};
    const GaitCommand c{u[0], u[1]};
    const sbmpo_planner::Stride st = planner_.model().propagate(s, c);
    auto* p = to->as<ob::CompoundState>()->as<ob::SE2StateSpace::StateType>(0);
    p->setXY(st.end.x, st.end.y);
    p->setYaw(st.end.yaw);
    strideCost(to) = planner_.strideCollisionFree(s, c) ? planner_.costFunction().stepCost(st) : -1.0;
  }
  bool canPropagateBackward() const override { return false; }

 private:
  const Planner& planner_;
};

class StrideCostObjective : public ob::OptimizationObjective {
 public:
  explicit StrideCostObjective(const ob::SpaceInformationPtr& si) : ob::OptimizationObjective(si) {}
  ob::Cost stateCost(const ob::State* /*s*/) const override { return identityCost(); }
  ob::Cost motionCost(const ob::State* /*a*/, const ob::State* b) const override {
    return ob::Cost(std::max(0.0, strideCost(b)));
  }
};

class DiscGoal : public ob::GoalRegion {
 public:
  DiscGoal(const ob::SpaceInformationPtr& si, const sbmpo_planner::GoalRegion& g) : ob::GoalRegion(si), g_(g) {
    setThreshold(0.0);
  }
  double distanceGoal(const ob::State* s) const override {
    return std::hypot(pose(s).getX() - g_.x, pose(s).getY() - g_.y) - g_.tolerance;
  }

 private:
  sbmpo_planner::GoalRegion g_;
};

/// SST with its best exact solution visible to a termination condition (its solution vector also
/// holds approximate ones; the cost of the best exact one is infinite until there is one).
class ObservableSST : public oc::SST {
 public:
  using oc::SST::SST;
  bool hasSolution() const { return std::isfinite(prevSolutionCost_.value()); }
};

double pathCost(const oc::PathControl& path) {
  double c = 0.0;
  for (std::size_t i = 1; i < path.getStateCount(); ++i) c += strideCost(path.getState(i));
  return c;
}

/// One OMPL run: a fresh setup and planner, solve() until @p budget seconds or, with
/// @p stop_at_first, the first exact solution; NaN when no exact solution.
double runOmpl(const std::string& name, const PlanningProblem& pr, const Planner& planner, double budget,
               bool stop_at_first, double* elapsed) {
  auto space = makeSpace(pr.grid);
  space->registerDefaultProjection(std::make_shared<XYProjection>(space));
  auto cspace = std::make_shared<oc::RealVectorControlSpace>(space, 2);
  ob::RealVectorBounds cb(2);
  const sbmpo_planner::ControlDomain& d = planner.model().domain();
  cb.setLow(0, d.f_min);
  cb.setHigh(0, d.f_max);
  cb.setLow(1, d.dy_min);
  cb.setHigh(1, d.dy_max);
  cspace->setBounds(cb);
  oc::SimpleSetup ss(cspace);
  const oc::SpaceInformationPtr& si = ss.getSpaceInformation();
  si->setPropagationStepSize(1.0);
  si->setMinMaxControlDuration(1, 1);  // one control per stride
  const sbmpo_planner::CollisionChecker& checker = planner.collisionChecker();
  ss.setStateValidityChecker([&checker, si](const ob::State* s) {
    return strideCost(s) >= 0.0 && si->satisfiesBounds(s) &&
           !checker.blocked(pose(s).getX(), pose(s).getY(), pose(s).getYaw());
  });
  ss.setStatePropagator(std::make_shared<StridePropagator>(si, planner));
  ob::ScopedState<> start(space);
  auto* sp = start->as<ob::CompoundState>()->as<ob::SE2StateSpace::StateType>(0);
  sp->setXY(pr.start.x, pr.start.y);
  sp->setYaw(pr.start.yaw);
  strideCost(start.get()) = 0.0;
  ss.setStartState(start);
  ss.setGoal(std::make_shared<DiscGoal>(si, pr.goal));
  ss.getProblemDefinition()->setOptimizationObjective(std::make_shared<StrideCostObjective>(si));
  if (name == "SST")
    ss.setPlanner(std::make_shared<ObservableSST>(si));
  else if (name == "RRT")
    ss.setPlanner(std::make_shared<oc::RRT>(si));
  else if (name == "KPIECE1")
    ss.setPlanner(std::make_shared<oc::KPIECE1>(si));
  else
    ss.setPlanner(std::make_shared<oc::PDST>(si));
  ss.setup();
  const Clock::time_point t0 = Clock::now();
  ob::PlannerTerminationCondition ptc = ob::timedPlannerTerminationCondition(budget);
  // SST keeps improving its solution and hands it to the problem only when solve() returns: the
  // termination condition watches its best solution to stop at the first one.
  bool seen = false;
  Clock::time_point first_seen;
  auto* sst = dynamic_cast<ObservableSST*>(ss.getPlanner().get());
  if (stop_at_first && sst != nullptr) {
    ptc = ob::plannerOrTerminationCondition(ptc, ob::PlannerTerminationCondition([&] {
                                              if (!seen && sst->hasSolution()) {
                                                seen = true;
                                                first_seen = Clock::now();
                                              }
                                              return seen;
                                            }));
  } else if (stop_at_first) {
    ptc = ob::plannerOrTerminationCondition(ptc, ob::exactSolnPlannerTerminationCondition(ss.getProblemDefinition()));
  }
  const ob::PlannerStatus status = ss.solve(ptc);
  *elapsed = std::chrono::duration<double>((seen ? first_seen : Clock::now()) - t0).count();
  if (status != ob::PlannerStatus::EXACT_SOLUTION || !ss.haveExactSolutionPath())
    return std::numeric_limits<double>::quiet_NaN();
  return pathCost(ss.getSolutionPath());
}

double median(std::vector<double> v, int* found) {
  v.erase(std::remove_if(v.begin(), v.end(), [](double x) { return std::isnan(x); }), v.end());
  *found = static_cast<int>(v.size());
  if (v.empty()) return std::numeric_limits<double>::quiet_NaN();
  std::sort(v.begin(), v.end());
  return v.size() % 2 ? v[v.size() / 2] : 0.5 * (v[v.size() / 2 - 1] + v[v.size() / 2]);
}

std::string cell(double value, int found, int trials, const char* fmt) {
  if (found == 0) return "none";
  char buf[64];
  std::snprintf(buf, sizeof buf, fmt, value);
  std::string s(buf);
  if (found < trials) s += " (" + std::to_string(found) + "/" + std::to_string(trials) + ")";
  return s;
}

}  // namespace

int main(int argc, char** argv) {
  CLI::App app{"SBMPO against OMPL control planners on the bundled scenarios."};
  int trials = 5;
  std::string budgets_text = "0.1,1";
  double first_cap = 10.0;
  unsigned seed = 1;
  app.add_option("--trials", trials, "OMPL runs per planner and problem");
  app.add_option("--budgets", budgets_text, "time budgets [s], comma separated");
  app.add_option("--first-cap", first_cap, "longest wait for a first solution [s]");
  app.add_option("--seed", seed, "OMPL's global seed");
  CLI11_PARSE(app, argc, argv);
  std::vector<double> budgets;
  std::stringstream bs(budgets_text);
  for (std::string t; std::getline(bs, t, ',');) budgets.push_back(std::stod(t));
  ompl::RNG::setSeed(seed);
  ompl::msg::setLogLevel(ompl::msg::LOG_ERROR);

  std::shared_ptr<const sbmpo_planner::StrideModelAdapter> model;
  sbmpo_planner::Status s = sbmpo_planner::StrideModelAdapter::load(sbmpo_planner::defaultStrideModelFile(),
                                                                    sbmpo_planner::Propagation::kPaper, &model);
  if (!s.ok()) {
    std::fprintf(stderr, "ompl_compare: %s\n", s.error.c_str());
    return 2;
  }
  std::printf("| scenario | cost | planner | first solution [s] |");
  for (double b : budgets) std::printf(" cost after %g s |", b);
  std::printf("\n|---|---|---|---|");
  for (std::size_t i = 0; i < budgets.size(); ++i) std::printf("---|");
  std::printf("\n");
  for (const std::string scenario : {"gap", "scattered"}) {
    llama_world::Scenario sc;
    s = llama_world::loadScenario(sbmpo_planner::scenariosDir() + "/" + scenario + ".yaml", &sc);
    if (!s.ok()) {
      std::fprintf(stderr, "ompl_compare: %s\n", s.error.c_str());
      return 2;
    }
    const PlanningProblem pr = sbmpo_planner::problemFromScenario(sc);
    for (const std::string cost : {"energy", "distance"}) {
      sbmpo_planner::PlannerParams params;
      sbmpo_planner::loadPlannerParams(sbmpo_planner::defaultParamsFile(), &params);
      parseCostKind(cost, &params.cost);  // "energy" or "distance", given here
      std::unique_ptr<Planner> planner;
      s = Planner::create(params, model, &planner);
      if (s.ok()) s = planner->setMap(pr.grid);
      if (!s.ok()) {
        std::fprintf(stderr, "ompl_compare: %s\n", s.error.c_str());
        return 2;
      }
      // SBMPO is deterministic: the median of repeated solves; its cost is the same at any budget
      // beyond its planning time.
      std::vector<double> times;
      sbmpo_planner::Plan plan;
      for (int i = 0; i < 21; ++i) {
        plan = planner->solve(pr.start, pr.goal);
        times.push_back(plan.planning_time_ms * 1e-3);
      }
      int found = 0;
      const double t = median(times, &found);
      const char* cost_fmt = cost == "energy" ? "%.0f J" : "%.2f m";
      // In the OMPL planners' terms (their objective): the steady strides' costs, without the start,
      // the transitions or the keep-clear penalty that SBMPO's own cost adds (and optimised with).
      double steady = 0.0;
      for (const sbmpo_planner::PlannedStride& st : plan.strides)
        steady += cost == "energy" ? st.energy - st.transition_energy : st.length;
      std::printf("| %s | %s | SBMPO (this package) | %.4f |", scenario.c_str(), cost.c_str(), t);
      for (double b : budgets)
        std::printf(" %s |", b >= t && plan.found() ? cell(steady, 1, 1, cost_fmt).c_str() : "none");
      std::printf("\n");
      std::fflush(stdout);
      for (const std::string name : {"SST", "RRT", "KPIECE1", "PDST"}) {
        std::vector<double> first;
        std::vector<std::vector<double>> at(budgets.size());
        for (int k = 0; k < trials; ++k) {
          double elapsed = 0.0;
          const double c = runOmpl(name, pr, *planner, first_cap, true, &elapsed);
          first.push_back(std::isnan(c) ? std::numeric_limits<double>::quiet_NaN() : elapsed);
          for (std::size_t b = 0; b < budgets.size(); ++b) {
            at[b].push_back(runOmpl(name, pr, *planner, budgets[b], false, &elapsed));
          }
        }
        const double f = median(first, &found);
        std::printf("| %s | %s | OMPL %s | %s |", scenario.c_str(), cost.c_str(), name.c_str(),
                    cell(f, found, trials, "%.3f").c_str());
        for (std::size_t b = 0; b < budgets.size(); ++b) {
          const double m = median(at[b], &found);
          std::printf(" %s |", cell(m, found, trials, cost_fmt).c_str());
        }
        std::printf("\n");
        std::fflush(stdout);
      }
    }
  }
  return 0;
}
