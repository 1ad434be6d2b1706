// Planning time and expansions of SBMPO on the bundled scenarios (Google Benchmark), map
// preparation, incremental replanning, and the comparison with a reference run with 10x the
// samples and a 4x finer grid.
// Run: rosrun sbmpo_planner bench_planner [--params=FILE] [--scenarios=A.yaml,B.yaml] [--benchmark_filter=...]
// --params takes planner parameters other than the installed config/sbmpo.yaml; --scenarios other
// problems than the bundled gap and scattered (named by their file stems).
#include <benchmark/benchmark.h>

#include <algorithm>
#include <cstdio>
#include <map>
#include <memory>
#include <random>
#include <stdexcept>
#include <string>
#include <utility>
#include <vector>

#include "sbmpo_planner/distance_field.h"
#include "sbmpo_planner/plan_io.h"
#include "sbmpo_planner/planner.h"
#include "sbmpo_planner/stride_model_adapter.h"

namespace sbmpo_planner {
namespace {

std::shared_ptr<const StrideModelAdapter> model() {
  static const std::shared_ptr<const StrideModelAdapter> m = [] {
    std::shared_ptr<const StrideModelAdapter> a;
    const Status s = StrideModelAdapter::load(defaultStrideModelFile(), Propagation::kPaper, &a);
    if (!s.ok()) throw std::runtime_error(s.error);
    return a;
  }();
  return m;
}

/// The problems benchmarked, name -> scenario file: the bundled two, or --scenarios=A.yaml,B.yaml.
std::vector<std::pair<std::string, std::string>>& scenarioFiles() {
  static std::vector<std::pair<std::string, std::string>> files = {{"gap", scenariosDir() + "/gap.yaml"},
                                                                   {"scattered", scenariosDir() + "/scattered.yaml"}};
  return files;
}

std::string scenarioFile(const std::string& name) {
  for (const auto& f : scenarioFiles()) {
    if (f.first == name) return f.second;
  }
  throw std::runtime_error("no scenario named " + name);
}

const PlanningProblem& problem(const std::string& name) {
  static std::map<std::string, PlanningProblem> cache;
  auto it = cache.find(name);
  if (it == cache.end()) {
    llama_world::Scenario sc;
    const Status s = llama_world::loadScenario(scenarioFile(name), &sc);
    if (!s.ok()) throw std::runtime_error(s.error);
    it = cache.emplace(name, problemFromScenario(sc)).first;
  }
  return it->second;
}

std::string& paramsFile() {
  static std::string file = defaultParamsFile();
  return file;
}

PlannerParams defaults(const std::string& cost) {
  PlannerParams p;
  const Status s = loadPlannerParams(paramsFile(), &p);
  if (!s.ok()) throw std::runtime_error(s.error);
  parseCostKind(cost, &p.cost);  // "energy" or "distance", given here
  return p;
}

std::unique_ptr<Planner> makePlanner(const PlannerParams& p, const PlanningProblem& pr) {
  std::unique_ptr<Planner> planner;
  Status s = Planner::create(p, model(), &planner);
  if (s.ok()) s = planner->setMap(pr.grid);
  if (!s.ok()) throw std::runtime_error(s.error);
  return planner;
}

void report(benchmark::State& state, const Plan& plan) {
  state.counters["expansions"] = static_cast<double>(plan.expansions);
  state.counters["strides"] = static_cast<double>(plan.strides.size());
  state.counters["energy_J"] = plan.energy;
  state.counters["distance_m"] = plan.distance;
  state.counters["plan_cost"] = plan.cost;  // with the keep-clear penalties (what BM_Reference compares)
  state.counters["exact"] = plan.status == PlanStatus::kExact ? 1.0 : 0.0;
}

void BM_Plan(benchmark::State& state, const std::string& scenario, const std::string& cost) {
  const PlanningProblem& pr = problem(scenario);
  auto planner = makePlanner(defaults(cost), pr);
  Plan plan = planner->solve(pr.start, pr.goal);  // builds the cached primitives once
  std::vector<double> times;                      // each solve's own planning_time_ms
  times.reserve(static_cast<size_t>(state.max_iterations));
  for (auto _ : state) {
    plan = planner->solve(pr.start, pr.goal);
    // (DoNotOptimize(plan.cost) of Debian's Google Benchmark 1.7 overwrote the double with garbage
    // under GCC 12: the plan's cost counter read 1e+230.)
    benchmark::DoNotOptimize(plan.expansions);
    times.push_back(plan.planning_time_ms);
  }
  report(state, plan);
  // The median of this repetition's solves (the time column is their mean, which a stall of the
  // machine during a few solves moves; the median planning time is this one).
  if (!times.empty()) {
    std::nth_element(times.begin(), times.begin() + static_cast<std::ptrdiff_t>(times.size() / 2), times.end());
    state.counters["solve_median_ms"] = times[times.size() / 2];
  }
  state.counters["graph_strides"] =
      static_cast<double>(planner->stats().edges);  // in the graph (blocked ones included)
  state.counters["checked"] = static_cast<double>(planner->stats().strides_checked);  // for collisions
  state.counters["walls"] =
      static_cast<double>(planner->stats().heuristic_walls);  // the geodesic heuristic goes around
}

void BM_SetMap(benchmark::State& state, const std::string& scenario) {
  const PlanningProblem& pr = problem(scenario);
  auto planner = makePlanner(defaults("energy"), pr);
  for (auto _ : state) benchmark::DoNotOptimize(planner->setMap(pr.grid).ok());
}

/// A 50 m x 50 m map at 0.05 m (10^6 cells) with 200 seeded cylinders of 0.3-1.0 m.
const OccupancyGrid& largeField() {
  static const OccupancyGrid grid = [] {
    llama_world::Scenario s;
    s.bounds = {0.0, 50.0, 0.0, 50.0};
    s.resolution = 0.05;
    std::mt19937 rng(1);
    std::uniform_real_distribution<double> u(1.0, 49.0), r(0.3, 1.0);
    for (int i = 0; i < 200; ++i) {
      llama_world::Obstacle o;
      o.type = llama_world::ObstacleType::kCylinder;
      o.x = u(rng);
      o.y = u(rng);
      o.radius = r(rng);
      s.obstacles.push_back(o);
    }
    return llama_world::rasterize(s);
  }();
  return grid;
}

/// The obstacle heuristic's set-up (DistanceField): its cells, once per map (@p per_goal false),
/// and its wavefront, once per goal (true), on @p grid (nullptr: the large field above).
void BM_Heuristic(benchmark::State& state, const std::string& scenario, bool per_goal) {
  const OccupancyGrid& grid = scenario.empty() ? largeField() : problem(scenario).grid;
  const PlannerParams p = defaults("energy");
  CollisionChecker checker(p.footprint);
  if (!checker.setMap(grid).ok()) throw std::runtime_error("bad map");
  DistanceField field;
  field.setMap(checker, p.heuristic_resolution);
  const GoalRegion goal = scenario.empty() ? GoalRegion{48.0, 48.0, 0.5} : problem(scenario).goal;
  for (auto _ : state) {
    if (per_goal) {
      field.compute(goal);
    } else {
      field.setMap(checker, p.heuristic_resolution);
    }
    benchmark::DoNotOptimize(field.reached());
  }
  state.counters["cells"] = static_cast<double>(field.width()) * field.height();
}

/// A 1.0 m x 0.3 m box across the plan 2/3 of the way, then replan() vs a fresh solve().
void BM_Replan(benchmark::State& state, const std::string& scenario, const std::string& cost, bool incremental) {
  const PlanningProblem& pr = problem(scenario);
  auto planner = makePlanner(defaults(cost), pr);
  const Plan original = planner->solve(pr.start, pr.goal);
  const PlannedStride& at = original.strides[2 * original.strides.size() / 3];
  llama_world::Scenario sc;
  llama_world::loadScenario(scenarioFile(scenario), &sc);
  llama_world::Obstacle box;
  box.x = at.end.x;
  box.y = at.end.y;
  box.yaw = at.end.yaw;
  box.size_x = 0.3;
  box.size_y = 1.0;
  sc.obstacles.push_back(box);
  const OccupancyGrid changed = problemFromScenario(sc).grid;
  Plan plan;
  for (auto _ : state) {
    state.PauseTiming();
    planner->setMap(pr.grid);
    planner->solve(pr.start, pr.goal);
    planner->updateMap(changed);
    state.ResumeTiming();
    plan = incremental ? planner->replan() : planner->solve(pr.start, pr.goal);
  }
  report(state, plan);
}

/// The default plan against the best plan found with 10x the samples and a 4x finer grid (x, y
/// and heading); one iteration, it takes seconds.
void BM_Reference(benchmark::State& state, const std::string& scenario, const std::string& cost) {
  const PlanningProblem& pr = problem(scenario);
  const PlannerParams base = defaults(cost);
  PlannerParams fine = base;
  fine.samples_per_expansion *= 10;
  fine.xy_resolution /= 4.0;
  fine.heading_cells *= 4;
  // Uniform cells: 0.075 m everywhere is already finer than the default's near-obstacle cells
  // (fine_xy_factor); four times those as well ran out of memory on scattered (bad_alloc at 9.6 GB).
  fine.fine_xy_factor = 1;
  fine.time_limit = 600.0;
  fine.max_expansions = 50000000;
  const Plan plan = makePlanner(base, pr)->solve(pr.start, pr.goal);
  Plan ref;
  for (auto _ : state) ref = makePlanner(fine, pr)->solve(pr.start, pr.goal);
  report(state, ref);
  state.counters["default_cost"] = plan.cost;
  state.counters["reference_cost"] = ref.cost;
  state.counters["excess_pct"] = 100.0 * (plan.cost / ref.cost - 1.0);
  state.counters["reference_ms"] = ref.planning_time_ms;
}

void registerAll() {
  for (const auto& file : scenarioFiles()) {
    const std::string& scenario = file.first;
    for (const std::string cost : {"energy", "distance"}) {
      benchmark::RegisterBenchmark(("BM_Plan/" + scenario + "/" + cost).c_str(), BM_Plan, scenario, cost)
          ->Unit(benchmark::kMillisecond)
          ->Repetitions(10)
          // The fastest repetition too: on a shared VM it scatters far less than the median, which
          // makes it the better figure for comparing two builds run one after the other.
          ->ComputeStatistics("min", [](const std::vector<double>& v) { return *std::min_element(v.begin(), v.end()); })
          ->ReportAggregatesOnly(true);
    }
    benchmark::RegisterBenchmark(("BM_SetMap/" + scenario).c_str(), BM_SetMap, scenario)->Unit(benchmark::kMillisecond);
    benchmark::RegisterBenchmark(("BM_Heuristic/" + scenario + "/cells").c_str(), BM_Heuristic, scenario, false)
        ->Unit(benchmark::kMillisecond);
    benchmark::RegisterBenchmark(("BM_Heuristic/" + scenario + "/wavefront").c_str(), BM_Heuristic, scenario, true)
        ->Unit(benchmark::kMillisecond);
    for (const std::string cost : {"energy", "distance"}) {
      benchmark::RegisterBenchmark(("BM_Replan/" + scenario + "/" + cost + "/incremental").c_str(), BM_Replan, scenario,
                                   cost, true)
          ->Unit(benchmark::kMillisecond);
      benchmark::RegisterBenchmark(("BM_Replan/" + scenario + "/" + cost + "/fresh").c_str(), BM_Replan, scenario, cost,
                                   false)
          ->Unit(benchmark::kMillisecond);
    }
  }
  benchmark::RegisterBenchmark("BM_Heuristic/field_50m/cells", BM_Heuristic, std::string(), false)
      ->Unit(benchmark::kMillisecond);
  benchmark::RegisterBenchmark("BM_Heuristic/field_50m/wavefront", BM_Heuristic, std::string(), true)
      ->Unit(benchmark::kMillisecond);
  for (const auto& file : scenarioFiles()) {
    const std::string& scenario = file.first;
    for (const std::string cost : {"energy", "distance"}) {
      benchmark::RegisterBenchmark(("BM_Reference/" + scenario + "/" + cost).c_str(), BM_Reference, scenario, cost)
          ->Unit(benchmark::kMillisecond)
          ->Iterations(1);
    }
  }
}

}  // namespace
}  // namespace sbmpo_planner

int main(int argc, char** argv) {
  // Our own flag first; Google Benchmark refuses flags it does not know.
  int kept = 1;
  for (int i = 1; i < argc; ++i) {
    const std::string arg = argv[i];
    if (arg.rfind("--params=", 0) == 0) {
      sbmpo_planner::paramsFile() = arg.substr(9);
    } else if (arg.rfind("--scenarios=", 0) == 0) {
      // Comma-separated scenario files instead of the bundled two, named by their file stems.
      auto& files = sbmpo_planner::scenarioFiles();
      files.clear();
      std::string list = arg.substr(12);
      for (std::size_t pos = 0; pos <= list.size();) {
        std::size_t end = list.find(',', pos);
        if (end == std::string::npos) end = list.size();
        const std::string path = list.substr(pos, end - pos);
        if (!path.empty()) {
          std::string stem = path.substr(path.find_last_of('/') + 1);
          stem = stem.substr(0, stem.rfind(".yaml"));
          files.emplace_back(stem, path);
        }
        pos = end + 1;
      }
      if (files.empty()) {
        std::fprintf(stderr, "bench_planner: --scenarios needs at least one scenario file\n");
        return 2;
      }
    } else {
      argv[kept++] = argv[i];
    }
  }
  argc = kept;
  std::fprintf(stderr, "bench_planner: parameters from %s\n", sbmpo_planner::paramsFile().c_str());
  try {
    for (const auto& file : sbmpo_planner::scenarioFiles()) sbmpo_planner::problem(file.first);  // loaded once, here
  } catch (const std::exception& e) {
    std::fprintf(stderr, "bench_planner: %s\n", e.what());
    return 2;
  }
  sbmpo_planner::registerAll();
  benchmark::Initialize(&argc, argv);
  if (benchmark::ReportUnrecognizedArguments(argc, argv)) return 1;
  benchmark::RunSpecifiedBenchmarks();
  benchmark::Shutdown();
  return 0;
}
