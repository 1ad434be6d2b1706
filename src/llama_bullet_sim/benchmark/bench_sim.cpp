// Physics steps per second of the whole robot: standing on four feet (the
// issue's figure) and trotting (Table II gait at 4.74 Hz). One thread.
//   rosrun llama_bullet_sim bench_sim
#include <benchmark/benchmark.h>

#include "llama_bullet_sim/controller_factory.h"

namespace llama_bullet_sim {
namespace {

std::unique_ptr<Simulator> settled(ControllerType type, double settle_time) {
  SimConfig config;
  std::unique_ptr<Simulator> sim;
  if (!loadTableOneParams(&config).ok()) return nullptr;
  ControllerChoice choice;
  choice.type = type;
  if (!createSimulation(config, choice, &sim).ok()) return nullptr;
  sim->run(settle_time);
  return sim;
}

void report(benchmark::State& state, const Simulator& sim) {
  const double steps = static_cast<double>(state.iterations());
  state.counters["steps_per_s"] = benchmark::Counter(steps, benchmark::Counter::kIsRate);
  state.counters["real_time_factor"] = benchmark::Counter(steps * sim.timeStep(), benchmark::Counter::kIsRate);
}

void BM_StandingStep(benchmark::State& state) {
  auto sim = settled(ControllerType::kStand, 1.0);
  if (!sim) return state.SkipWithError("cannot create the simulation");
  for (const FootState& f : sim->feet()) {
    if (!f.contact) return state.SkipWithError("not standing on four feet");
  }
  for (auto _ : state) sim->step();
  for (const FootState& f : sim->feet()) {
    if (!f.contact) return state.SkipWithError("lost a foot contact while measuring");
  }
  report(state, *sim);
}
BENCHMARK(BM_StandingStep)->Unit(benchmark::kMicrosecond)->MinTime(3.0);

void BM_TrotStep(benchmark::State& state) {
  auto sim = settled(ControllerType::kTrot, 3.0);
  if (!sim) return state.SkipWithError("cannot create the simulation");
  for (auto _ : state) {
    sim->step();
    if (sim->fallen()) return state.SkipWithError("the robot fell");
  }
  report(state, *sim);
}
BENCHMARK(BM_TrotStep)->Unit(benchmark::kMicrosecond)->MinTime(3.0);

}  // namespace
}  // namespace llama_bullet_sim

BENCHMARK_MAIN();
