// The turn in place and the sidestep in the simulator (docs/controller.md "Gaits"): their targets
// from standing, a sweep of each domain's corners, random gait switches, and the sweep tool.
// Deterministic: the simulator has no random source and the switches use fixed seeds.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdlib>
#include <fstream>
#include <random>
#include <sstream>
#include <vector>

#include "llama_controller/gait_params.h"
#include "llama_experiments/gait_experiment.h"

namespace llama_experiments {
namespace {

using llama_controller::kControlDomain;

GaitExperiment fromStanding(const GaitCommand& command, double duration) {
  GaitExperiment e;
  EXPECT_TRUE(loadTableOneParams(&e.sim).ok());
  e.initial_command = command;
  e.duration = duration;
  return e;
}

TEST(Gaits, TurnsInPlaceBothWaysFasterThanOneRadianPerSecondWithTheTrunkCentreStill) {
  for (double yaw : {0.2, -0.2}) {
    // 6 s: the window (from the second turning stride) holds more than a whole turn.
    GaitRunResult r;
    ASSERT_TRUE(runGaitExperiment(fromStanding(GaitCommand::turn(3.5, yaw), 6.0), &r).ok());
    const GaitMetrics& m = r.metrics;
    ASSERT_FALSE(m.fell) << m.fall_reason;
    ASSERT_TRUE(m.window_reached);
    EXPECT_GE(std::abs(m.yaw_rate), 1.0) << "yaw " << yaw;
    EXPECT_GT(m.yaw_rate * yaw, 0.0);
    EXPECT_GT(std::abs(m.yaw_rate) * (m.window_end - m.window_start), M_PI);
    EXPECT_LE(m.max_displacement, 0.15) << "yaw " << yaw;
    EXPECT_LT(m.max_tilt, 0.2);
  }
}

TEST(Gaits, SidestepsBothWaysFasterThanFourTenthsOfAMetrePerSecondKeepingTheHeading) {
  for (double lateral : {0.06, -0.06}) {
    GaitRunResult r;
    ASSERT_TRUE(runGaitExperiment(fromStanding(GaitCommand::sidestep(3.5, lateral), 6.0), &r).ok());
    const GaitMetrics& m = r.metrics;
    ASSERT_FALSE(m.fell) << m.fall_reason;
    ASSERT_TRUE(m.window_reached);
    EXPECT_GE(std::abs(m.lateral_speed), 0.4) << "lateral " << lateral;
    EXPECT_GT(m.lateral_speed * lateral, 0.0);
    EXPECT_LT(std::abs(m.forward_speed), 0.05);
    EXPECT_LT(m.max_yaw_deviation, 0.2);
  }
}

TEST(Gaits, TheCornersOfEachDomainFollowTheTrendsWithoutAFall) {
  GaitExperiment base;
  ASSERT_TRUE(loadTableOneParams(&base.sim).ok());
  base.duration = 8.0;
  base.straight_duration = 2.0;  // from a full-speed trot into the gait
  for (Gait gait : {Gait::kTurn, Gait::kSidestep}) {
    const llama_controller::Bounds b = llama_controller::gaitParameter(gait).bounds;
    std::vector<SweepPoint> points;
    ASSERT_TRUE(runGaitSweep(base, gait, {kControlDomain.frequency.min, kControlDomain.frequency.max},
                             {b.min, 0.5 * b.min, 0.5 * b.max, b.max}, 2, {}, &points)
                    .ok());
    const SweepTrends t = checkSweepTrends(points);
    EXPECT_EQ(t.runs, 8);
    EXPECT_EQ(t.falls, 0) << llama_world::gaitName(gait);
    EXPECT_EQ(t.sign_violations, 0) << llama_world::gaitName(gait);
    EXPECT_EQ(t.monotony_violations, 0) << llama_world::gaitName(gait);
  }
}

/// A random command of a random gait, uniform over its control domain.
GaitCommand randomCommand(std::mt19937* rng) {
  auto uniform = [rng](const llama_controller::Bounds& b) {
    return std::uniform_real_distribution<double>(b.min, b.max)(*rng);
  };
  const auto gait = static_cast<Gait>(std::uniform_int_distribution<int>(0, llama_world::kNumGaits - 1)(*rng));
  const double f = uniform(kControlDomain.frequency);
  return GaitCommand::of(gait, f, uniform(llama_controller::gaitParameter(gait).bounds));
}

TEST(Gaits, RandomGaitSwitchesNeverFall) {
  for (unsigned seed : {1u, 2u, 3u}) {
    std::mt19937 rng(seed);
    GaitExperiment e;
    ASSERT_TRUE(loadTableOneParams(&e.sim).ok());
    e.duration = 25.0;
    // A new command every 0.2-1 s: some last one stride, some are replaced before they start.
    double t = 0.0;
    while (t < e.duration) {
      e.switches.push_back({t, randomCommand(&rng)});
      t += std::uniform_real_distribution<double>(0.2, 1.0)(rng);
    }
    GaitRunResult r;
    ASSERT_TRUE(runGaitExperiment(e, &r).ok());
    EXPECT_FALSE(r.metrics.fell) << "seed " << seed << ": " << r.metrics.fall_reason << " at " << r.metrics.fall_time
                                 << " s";
    EXPECT_GT(e.switches.size(), 30u);
  }
}

std::string readFile(const std::string& path) {
  std::ifstream in(path);
  std::stringstream ss;
  ss << in.rdbuf();
  return ss.str();
}

TEST(GaitTools, TurnSweepWritesItsRowsAndItsThreePlots) {
  const std::string dir = ::testing::TempDir() + "/turn_sweep_test";
  const std::string cmd = std::string(GAIT_SWEEP) + " --gait turn --out-dir " + dir +
                          " --f 3.5 --values -0.2,0.2 --duration 5 --straight 1 --jobs 2 --plot-script " +
                          PLOT_GAIT_SWEEP + " --json > " + dir + ".json 2> /dev/null";
  ASSERT_EQ(std::system(cmd.c_str()), 0) << cmd;
  const std::string csv = readFile(dir + "/sweep.csv");
  EXPECT_EQ(csv.rfind("gait,f,value,", 0), 0u) << csv;
  EXPECT_NE(csv.find("\nturn,3.5,-0.2,0,"), std::string::npos) << csv;
  EXPECT_NE(csv.find("\nturn,3.5,0.2,0,"), std::string::npos) << csv;
  for (const char* png : {"turn_trajectories.png", "turn_response.png", "turn_power.png"}) {
    EXPECT_GT(readFile(dir + "/" + png).size(), 1000u) << png;
  }
  EXPECT_NE(std::system((std::string(GAIT_SWEEP) + " --gait gallop --out-dir " + dir + " 2> /dev/null").c_str()), 0);
}

}  // namespace
}  // namespace llama_experiments
