// The simulator as a stride source: the trot through planned commands, and the committed default
// model against the simulator's steady trot.
#include <gtest/gtest.h>

#include <cstdio>
#include <map>
#include <memory>
#include <set>

#include "llama_experiments/sim_stride_source.h"
#include "stride_model/run_plan.h"
#include "stride_model/stride_model.h"

namespace llama_experiments {
namespace {

using namespace stride_model;

// The committed default model against the simulator's steady trot: at the Table II point and at a
// slow turning one, 40 strides after the start-up and 5 settling strides; their mean forward speed
// and mean power (energy over time) are within 10 % of the model's prediction.
TEST(DefaultModel, PredictsTheSimulatorsSteadyTrotWithin10Percent) {
  StrideModel model;
  const Status loaded = StrideModel::load(defaultModelFile(), &model);
  ASSERT_TRUE(loaded.ok()) << loaded.error;
  std::unique_ptr<StrideSource> source;
  ASSERT_TRUE(makeSimulatorStrideSource(&source).ok());
  for (const auto& point : {std::pair<double, double>{4.74, 0.0}, std::pair<double, double>{3.0, 0.06}}) {
    RunSpec spec;
    spec.id = 1;
    spec.kind = "sweep";
    spec.startup_strides = 3;
    spec.segments = {{llama_world::GaitCommand::trot(point.first, point.second), 48}};
    std::vector<StrideRecord> strides;
    const Status s = source->run(spec, [&](const StrideRecord& x) {
      strides.push_back(x);
      return Status::success();
    });
    ASSERT_TRUE(s.ok()) << s.error;
    ASSERT_EQ(strides.size(), 48u);
    double vx = 0.0, energy = 0.0, time = 0.0;
    int n = 0;
    for (std::size_t i = 8; i < strides.size(); ++i) {  // after start-up (3) and settling (5)
      vx += strides[i].vx;
      energy += strides[i].energy;
      time += strides[i].duration;
      ++n;
    }
    vx /= n;
    const double power = energy / time;
    const Prediction p = model.predict(point.first, point.second);
    EXPECT_NEAR(vx, p.vx, 0.10 * p.vx) << "f " << point.first << " dy " << point.second;
    EXPECT_NEAR(power, p.power, 0.10 * p.power) << "f " << point.first << " dy " << point.second;
    std::printf("default model at f %.2f dy %.2f: simulated vx %.3f m/s, P %.0f W; model vx %.3f m/s, P %.0f W\n",
                point.first, point.second, vx, power, p.vx, p.power);
  }
}

TEST(SimulatorSource, RunsTheTrotThroughThePlannedCommands) {
  std::unique_ptr<StrideSource> source;
  const Status made = makeSimulatorStrideSource(&source);
  ASSERT_TRUE(made.ok()) << made.error;
  EXPECT_EQ(source->source(), "simulation");
  RunSpec spec;
  spec.id = 5;
  spec.kind = "random";
  spec.startup_strides = 2;
  spec.segments = {{llama_world::GaitCommand::trot(4.0, 0.0), 4},
                   {llama_world::GaitCommand::trot(3.0, 0.1), 3},
                   {llama_world::GaitCommand::trot(4.74, -0.06), 2}};
  std::vector<StrideRecord> strides;
  const Status s = source->run(spec, [&](const StrideRecord& x) {
    strides.push_back(x);
    return Status::success();
  });
  ASSERT_TRUE(s.ok()) << s.error;
  ASSERT_EQ(strides.size(), 9u);
  const double planned_f[] = {4.0, 4.0, 4.0, 4.0, 3.0, 3.0, 3.0, 4.74, 4.74};
  const double planned_dy[] = {0.0, 0.0, 0.0, 0.0, 0.1, 0.1, 0.1, -0.06, -0.06};
  for (std::size_t i = 0; i < strides.size(); ++i) {
    EXPECT_EQ(strides[i].f, planned_f[i]) << "stride " << i;  // each stride ran its own command
    EXPECT_EQ(strides[i].dy, planned_dy[i]) << "stride " << i;
    if (i < 2) {
      EXPECT_TRUE(strides[i].startup);
    }
    EXPECT_NEAR(strides[i].duration, 1.0 / planned_f[i], 0.05 / planned_f[i]);
    EXPECT_GT(strides[i].mean_power, 0.0);
    EXPECT_NEAR(strides[i].energy, strides[i].mean_power * strides[i].duration, 1e-6 * strides[i].energy);
  }
  EXPECT_GT(strides[3].vx, 0.5);      // trotting forward at 4 Hz
  EXPECT_GT(strides[6].omega, 0.05);  // turning left with dy > 0
}

}  // namespace
}  // namespace llama_experiments
