// Decision time of the SBMPC tracker per stride (Google Benchmark): closed loops over the bundled
// scenarios' plans with the installed stride model, the "robot" played by that model with a bias
// (so that corrections happen). Each decision is timed on its own; the counters give the
// percentiles over every decision of every iteration. "always_correct" sets the tolerances so
// small that every decision runs the receding-horizon search (the worst case per stride).
// Run: rosrun sbmpo_planner bench_tracker [--benchmark_filter=...]
#include <benchmark/benchmark.h>

#include <algorithm>
#include <chrono>
#include <map>
#include <memory>

#include "../test/tracker_loop.h"
#include "sbmpo_planner/plan_io.h"
#include "sbmpo_planner/sbmpc_tracker.h"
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

struct Case {
  PlanningProblem problem;
  PlannerParams params;
  Plan plan;
};

const Case& problemCase(const std::string& scenario, const std::string& cost) {
  static std::map<std::string, Case> cache;
  const std::string key = scenario + "/" + cost;
  auto it = cache.find(key);
  if (it == cache.end()) {
    Case c;
    llama_world::Scenario sc;
    Status s = llama_world::loadScenario(scenariosDir() + "/" + scenario + ".yaml", &sc);
    if (s.ok()) s = loadPlannerParams(defaultParamsFile(), &c.params);
    if (!s.ok()) throw std::runtime_error(s.error);
    parseCostKind(cost, &c.params.cost);  // "energy" or "distance", given here
    c.problem = problemFromScenario(sc);
    std::unique_ptr<Planner> planner;
    s = Planner::create(c.params, model(), &planner);
    if (s.ok()) s = planner->setMap(c.problem.grid);
    if (!s.ok()) throw std::runtime_error(s.error);
    c.plan = planner->solve(c.problem.start, c.problem.goal);
    if (!c.plan.found()) throw std::runtime_error(key + ": no plan");
    it = cache.emplace(key, std::move(c)).first;
  }
  return it->second;
}

double percentile(std::vector<double> v, double q) {
  if (v.empty()) return 0.0;
  std::sort(v.begin(), v.end());
  const std::size_t i = std::min(v.size() - 1, static_cast<std::size_t>(q * static_cast<double>(v.size() - 1) + 0.5));
  return v[i];
}

void BM_TrackerDecision(benchmark::State& state, const std::string& scenario, const std::string& cost,
                        bool always_correct) {
  const Case& c = problemCase(scenario, cost);
  TrackerParams tp;
  Status s = loadTrackerParams(defaultTrackerParamsFile(), &tp);
  if (!s.ok()) throw std::runtime_error(s.error);
  if (always_correct) {
    tp.position_tolerance = 1e-9;
    tp.heading_tolerance = 1e-9;
  }
  // Repairs are events, not per-stride work: keep the start-up solve out of the figure.
  tp.repair = false;
  const test::BiasedModel plant(model(), 0.95, 0.9, 0.05);
  std::vector<double> times_us;
  int corrections = 0, decisions = 0, resolves = 0, reached = 0, runs = 0;
  for (auto _ : state) {
    std::unique_ptr<SbmpcTracker> tracker;
    s = SbmpcTracker::create(c.params, tp, model(), &tracker);
    if (s.ok()) s = tracker->setMap(c.problem.grid);
    if (!s.ok()) throw std::runtime_error(s.error);
    std::array<GaitCommand, 2> first;
    s = tracker->start(c.plan, &first);
    if (!s.ok()) throw std::runtime_error(s.error);
    double total = 0.0;
    const test::LoopResult r = test::runStrideLoop(
        plant, c.plan.start, first,
        [&](const Pose2D& measured, const GaitCommand& executed) -> std::optional<GaitCommand> {
          const auto t0 = std::chrono::steady_clock::now();
          const TrackerDecision d = tracker->next(measured, executed);
          const double us = std::chrono::duration<double, std::micro>(std::chrono::steady_clock::now() - t0).count();
          benchmark::DoNotOptimize(d);
          times_us.push_back(us);
          total += us;
          if (d.stand) return std::nullopt;
          return d.control;
        },
        c.plan.goal, nullptr, 400, 1);
    state.SetIterationTime(total * 1e-6);
    corrections += tracker->stats().corrections;
    decisions += tracker->stats().decisions;
    resolves += tracker->stats().resolves;
    reached += r.reached_goal;
    ++runs;
  }
  state.counters["decisions_per_run"] = static_cast<double>(decisions) / runs;
  state.counters["corrections_per_run"] = static_cast<double>(corrections) / runs;
  state.counters["resolves_per_run"] = static_cast<double>(resolves) / runs;
  state.counters["reached_goal"] = static_cast<double>(reached) / runs;
  state.counters["p50_us"] = percentile(times_us, 0.50);
  state.counters["p99_us"] = percentile(times_us, 0.99);
  state.counters["max_us"] = percentile(times_us, 1.0);
}

void registerAll() {
  for (const std::string scenario : {"gap", "scattered"}) {
    for (const std::string cost : {"energy", "distance"}) {
      for (const bool always : {false, true}) {
        const std::string name =
            "BM_TrackerDecision/" + scenario + "/" + cost + (always ? "/always_correct" : "/default");
        benchmark::RegisterBenchmark(name.c_str(), BM_TrackerDecision, scenario, cost, always)
            ->UseManualTime()
            ->Unit(benchmark::kMicrosecond)
            ->MinTime(0.5);
      }
    }
  }
}

}  // namespace
}  // namespace sbmpo_planner

int main(int argc, char** argv) {
  sbmpo_planner::registerAll();
  benchmark::Initialize(&argc, argv);
  benchmark::RunSpecifiedBenchmarks();
  benchmark::Shutdown();
  return 0;
}
