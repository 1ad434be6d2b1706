// Cost of the trot controller per physics step (called 2000 times per simulated second).
//   rosrun llama_controller bench_controller
#include <benchmark/benchmark.h>

#include <cmath>
#include <cstdlib>
#include <iostream>
#include <vector>

#include "llama_controller/trot_controller.h"

namespace llama_controller {
namespace {

constexpr double kDt = 0.0005;

llama_description::RobotDescription description() {
  llama_description::RobotDescription d;
  const auto s = llama_description::loadRobotDescription(llama_description::defaultUrdfFile(), &d);
  if (!s.ok()) {
    std::cerr << "bench_controller: " << s.error << "\n";
    std::exit(1);
  }
  return d;
}

/// A moving joint state, so that no evaluation is constant-folded.
RobotState state(const TrotController& c, long k) {
  RobotState s;
  s.time = k * kDt;
  s.q = c.standingJointAngles();
  for (int j = 0; j < llama_description::kNumJoints; ++j) {
    s.q(j) += 0.05 * std::sin(0.01 * k + j);
    s.qd(j) = 0.5 * std::cos(0.01 * k + j);
  }
  return s;
}

// update() while trotting (start-up skipped), for all 12 joints.
void BM_TrotUpdate(benchmark::State& bench) {
  GaitParams p;
  p.startup_duration = 0.0;
  TrotController c(description(), p);
  c.setCommand({4.0, 0.08});
  long k = 0;
  RobotState s = state(c, 0);
  for (auto _ : bench) {
    s.time = (k++) * kDt;
    s.q(0) += 1e-9;
    benchmark::DoNotOptimize(c.update(s, kDt));
  }
  bench.counters["strides"] = c.strideIndex();
}
BENCHMARK(BM_TrotUpdate);

// One simulated second of control: 2000 updates.
void BM_TrotOneSimulatedSecond(benchmark::State& bench) {
  GaitParams p;
  p.startup_duration = 0.0;
  TrotController c(description(), p);
  std::vector<RobotState> states;
  for (long k = 0; k < 2000; ++k) states.push_back(state(c, k));
  double offset = 0.0;  // each iteration is the next simulated second
  for (auto _ : bench) {
    for (RobotState& s : states) {
      s.time += offset;
      benchmark::DoNotOptimize(c.update(s, kDt));
      s.time -= offset;
    }
    offset += 1.0;
  }
}
BENCHMARK(BM_TrotOneSimulatedSecond)->Unit(benchmark::kMicrosecond);

// The kinematics of one leg: coordinates and Jacobian.
void BM_LegEvaluate(benchmark::State& bench) {
  const LegKinematics k(description().legs[0]);
  LegJointVector q(0.05, 0.6, -1.2);
  VirtualVector x;
  Eigen::Matrix3d j;
  for (auto _ : bench) {
    q(1) += 1e-9;
    k.evaluate(q, &x, &j);
    benchmark::DoNotOptimize(x);
    benchmark::DoNotOptimize(j);
  }
}
BENCHMARK(BM_LegEvaluate);

}  // namespace
}  // namespace llama_controller

BENCHMARK_MAIN();
