// Gait experiments (docs/gait_calibration.md): the Table II trot in the
// simulator, turning, the measurement window, Eq. 5, the sweep trend check and
// the two experiment tools end to end. Everything is deterministic: the
// simulator has no random source.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdlib>
#include <fstream>
#include <sstream>
#include <utility>
#include <vector>

#include "llama_controller/gait_params.h"
#include "llama_experiments/gait_experiment.h"

namespace llama_experiments {

using llama_world::StrideRecord;
namespace {

GaitExperiment tableTwo(double duration) {
  GaitExperiment e;
  EXPECT_TRUE(loadTableOneParams(&e.sim).ok());
  e.duration = duration;
  return e;
}

double stridePeriodInSteps(double f, double dt) { return std::ceil(1.0 / f / dt - 1e-9) * dt; }

TEST(GaitExperiment, TableTwoTrotForTenSecondsIsUprightAndFasterThanOneMetrePerSecond) {
  GaitRunResult r;
  const GaitExperiment e = tableTwo(10.0);
  ASSERT_TRUE(runGaitExperiment(e, &r).ok());
  const GaitMetrics& m = r.metrics;
  EXPECT_FALSE(m.fell) << m.fall_reason;
  ASSERT_TRUE(m.window_reached);
  EXPECT_GT(m.forward_speed, 1.0);
  EXPECT_GT(m.forward_distance, 1.0 * (m.window_end - m.window_start));
  EXPECT_LT(m.max_tilt, 0.3);
  EXPECT_DOUBLE_EQ(m.command.f, 4.74);
  EXPECT_DOUBLE_EQ(m.command.dy, 0.0);
  // The window leaves out the 1 s start-up and stride 1 (the amplitude ramp).
  EXPECT_NEAR(m.window_start, 1.0 + stridePeriodInSteps(4.74, e.sim.physics.time_step), 1.5e-3);
  EXPECT_NEAR(m.window_end, 10.0, 1e-9);
  EXPECT_GT(m.power, 0.0);
  EXPECT_NEAR(m.power, m.energy / (m.window_end - m.window_start), 1e-6);
  const double weight = 64.0 * 9.81;
  EXPECT_NEAR(m.cost_of_transport, m.power / (weight * m.forward_speed), 1e-9);
}

TEST(GaitExperiment, OppositeTurnGainsTurnOppositeWays) {
  // Fig. 4 protocol at the edge of the control domain: 1 s standing, 3 s straight, then DY = +-0.12.
  double yaw_rate[2];
  for (int i = 0; i < 2; ++i) {
    GaitExperiment e = tableTwo(10.0);
    e.initial_command = GaitCommand{4.74, 0.0};
    e.turn_command = GaitCommand{4.74, i == 0 ? 0.12 : -0.12};
    e.straight_duration = 3.0;
    GaitRunResult r;
    ASSERT_TRUE(runGaitExperiment(e, &r).ok());
    EXPECT_FALSE(r.metrics.fell) << r.metrics.fall_reason;
    ASSERT_TRUE(r.metrics.window_reached);
    // The window opens one whole stride after the turn took effect.
    EXPECT_GT(r.metrics.window_start, 1.0 + 3.0 + 1.0 / 4.74);
    yaw_rate[i] = r.metrics.yaw_rate;
  }
  EXPECT_GT(yaw_rate[0], 0.1);   // + turns left (CCW)
  EXPECT_LT(yaw_rate[1], -0.1);  // - turns right
}

/// Standard deviation of vy and of the mean power over the settled strides (2 or more after the start-up).
std::pair<double, double> strideScatter(const std::string& gait_file, double f) {
  GaitExperiment e = tableTwo(20.0);
  e.controller.gait_file = gait_file;
  e.initial_command = GaitCommand{f, 0.0};
  std::vector<StrideRecord> strides;
  e.on_step = [&strides](const Simulator& sim) {
    for (std::size_t i = strides.size(); i < sim.strides().size(); ++i) strides.push_back(sim.strides()[i]);
  };
  GaitRunResult r;
  EXPECT_TRUE(runGaitExperiment(e, &r).ok());
  EXPECT_FALSE(r.metrics.fell) << r.metrics.fall_reason;
  double n = 0, vy = 0, vy2 = 0, p = 0, p2 = 0;
  for (const StrideRecord& s : strides) {
    if (s.startup || s.strides_since_change < 2) continue;
    ++n;
    vy += s.vy;
    vy2 += s.vy * s.vy;
    p += s.mean_power;
    p2 += s.mean_power * s.mean_power;
  }
  EXPECT_GT(n, 40);
  return {std::sqrt(std::max(0.0, vy2 / n - (vy / n) * (vy / n))),
          std::sqrt(std::max(0.0, p2 / n - (p / n) * (p / n)))};
}

TEST(GaitExperiment, TrunkFeedbackMakesTheSlowTrotRepeatStrideByStride) {
  // At 2.5 Hz the open-loop trot of the paper rocks sideways over about three strides, so single
  // strides at one command differ; the shipped trunk feedback (gait.yaml) damps that.
  llama_controller::GaitParams open_loop;
  llama_controller::GaitBounds bounds;
  ASSERT_TRUE(llama_controller::loadGaitParams(llama_controller::defaultGaitFile(), &open_loop, &bounds).ok());
  ASSERT_GT(open_loop.lateral_velocity_gain, 0.0);
  open_loop.lateral_velocity_gain = open_loop.attitude_gain = open_loop.attitude_damping = 0.0;
  const std::string open_file = ::testing::TempDir() + "/open_loop_gait.yaml";
  ASSERT_TRUE(llama_controller::saveGaitParams(open_file, open_loop, bounds).ok());
  const auto open = strideScatter(open_file, 2.5);
  const auto closed = strideScatter(llama_controller::defaultGaitFile(), 2.5);
  EXPECT_GT(open.first, 0.03);   // vy [m/s]
  EXPECT_GT(open.second, 60.0);  // power [W]
  EXPECT_LT(closed.first, 0.01);
  EXPECT_LT(closed.second, 40.0);
}

TEST(GaitExperiment, TraceStartsAtZeroAndIsEvenlySampled) {
  GaitExperiment e = tableTwo(1.5);
  e.trace_period = 0.1;
  GaitRunResult r;
  ASSERT_TRUE(runGaitExperiment(e, &r).ok());
  ASSERT_EQ(r.trace.size(), 16u);  // t = 0, 0.1, ..., 1.5
  EXPECT_DOUBLE_EQ(r.trace.front().t, 0.0);
  for (size_t i = 1; i < r.trace.size(); ++i) EXPECT_NEAR(r.trace[i].t - r.trace[i - 1].t, 0.1, 5e-4);
  // Standing for 1 s: the robot has not moved yet at t = 1.
  EXPECT_LT(std::hypot(r.trace[10].x - r.trace[0].x, r.trace[10].y - r.trace[0].y), 0.01);
}

TEST(GaitExperiment, RunEndingBeforeTheWindowReportsNoWindow) {
  GaitRunResult r;
  ASSERT_TRUE(runGaitExperiment(tableTwo(1.1), &r).ok());  // ends inside the ramp stride
  EXPECT_FALSE(r.metrics.window_reached);
  EXPECT_GT(gaitCost(r.metrics, 1.1), 1.0 + M_PI);  // worse than any upright run
}

TEST(GaitExperiment, BadInputIsRejected) {
  GaitRunResult r;
  GaitExperiment e = tableTwo(-1.0);
  EXPECT_NE(runGaitExperiment(e, &r).error.find("duration"), std::string::npos);
  e = tableTwo(1.0);
  e.turn_command = GaitCommand{NAN, 0.0};
  EXPECT_NE(runGaitExperiment(e, &r).error.find("turn command"), std::string::npos);
  e = tableTwo(1.0);
  e.controller.gait_file = "/nonexistent/gait.yaml";
  EXPECT_NE(runGaitExperiment(e, &r).error.find("/nonexistent/gait.yaml"), std::string::npos);
}

TEST(GaitCost, IsEquationFive) {
  GaitMetrics m;
  m.window_reached = true;
  m.forward_speed = 1.55;
  m.max_yaw_deviation = 0.05;
  EXPECT_DOUBLE_EQ(gaitCost(m, 10.0), 1.05 / std::pow(2.55, 3));
  m.forward_speed = -0.5;  // backwards counts as standing still
  EXPECT_DOUBLE_EQ(gaitCost(m, 10.0), 1.05);
  m.max_yaw_deviation = 20.0;  // heading lost: capped at pi
  EXPECT_DOUBLE_EQ(gaitCost(m, 10.0), 1.0 + M_PI);
  // Falling is worse than any upright run, and falling later is better.
  GaitMetrics early = m, late = m;
  early.fell = late.fell = true;
  early.fall_time = 2.0;
  late.fall_time = 8.0;
  EXPECT_GT(gaitCost(late, 10.0), 1.0 + M_PI);
  EXPECT_GT(gaitCost(early, 10.0), gaitCost(late, 10.0));
  EXPECT_LE(gaitCost(early, 10.0), 10.0);
}

SweepPoint point(double f, double dy, double omega, double v, double p, bool fell = false) {
  SweepPoint s;
  s.command = GaitCommand::trot(f, dy);
  s.result.metrics.window_reached = true;
  s.result.metrics.fell = fell;
  s.result.metrics.yaw_rate = omega;
  s.result.metrics.forward_speed = v;
  s.result.metrics.power = p;
  return s;
}

TEST(SweepTrends, CountsEachKindOfViolation) {
  std::vector<SweepPoint> good = {point(3.0, -0.1, -1.0, 0.5, 2000), point(3.0, 0.0, 0.0, 1.0, 1000),
                                  point(3.0, 0.1, 1.1, 0.4, 2100), point(3.0, 0.2, 2.0, 0.3, 2500)};
  SweepTrends t = checkSweepTrends(good);
  EXPECT_EQ(t.runs, 4);
  EXPECT_EQ(t.falls + t.sign_violations + t.monotony_violations + t.speed_violations + t.power_violations, 0);
  EXPECT_EQ(t.pairs, 6);

  std::vector<SweepPoint> bad = good;
  bad[0] = point(3.0, -0.1, 0.2, 0.9, 900);  // turns the wrong way, fast and cheap
  bad[3] = point(3.0, 0.2, 1.0, 0.3, 2500);  // turns less than at 0.1
  bad.push_back(point(4.0, 0.1, 0.0, 0.0, 0.0, true));
  t = checkSweepTrends(bad);
  EXPECT_EQ(t.runs, 5);
  EXPECT_EQ(t.falls, 1);
  EXPECT_EQ(t.sign_violations, 1);
  EXPECT_EQ(t.monotony_violations, 1);  // 0.2 turns less than 0.1
  EXPECT_GT(t.speed_violations, 0);
  EXPECT_GT(t.power_violations, 0);
}

std::string readFile(const std::string& path) {
  std::ifstream in(path);
  std::stringstream s;
  s << in.rdbuf();
  return s.str();
}

TEST(GaitTools, OptimiserWritesALoadableGaitFileWithinTheBounds) {
  const std::string out = ::testing::TempDir() + "/optimised_gait.yaml";
  std::remove(out.c_str());
  const std::string cmd = std::string(GAIT_OPTIMIZE) + " --max-evals 3 --duration 2 --out " + out + " --json > " +
                          ::testing::TempDir() + "/optimise.json 2> /dev/null";
  ASSERT_EQ(std::system(cmd.c_str()), 0) << cmd;
  llama_controller::GaitParams p;
  llama_controller::GaitBounds b;
  const Status s = llama_controller::loadGaitParams(out, &p, &b);
  ASSERT_TRUE(s.ok()) << s.error;
  EXPECT_NE(readFile(::testing::TempDir() + "/optimise.json").find("\"evaluations\": 3"), std::string::npos);
}

TEST(GaitTools, SweepWritesOneRowPerRunAndTheFourPlots) {
  const std::string dir = ::testing::TempDir() + "/sweep_test";
  const std::string cmd = std::string(GAIT_SWEEP) + " --out-dir " + dir +
                          " --f 4.74 --dy -0.06,0.06 --duration 6 --straight 1 --jobs 2 --plot-script " +
                          PLOT_GAIT_SWEEP + " --json > " + dir + ".json 2> /dev/null";
  ASSERT_EQ(std::system(cmd.c_str()), 0) << cmd;
  std::istringstream rows(readFile(dir + "/sweep.csv"));
  int lines = 0;
  for (std::string line; std::getline(rows, line);) ++lines;
  EXPECT_EQ(lines, 3);  // header + 2 runs
  for (const char* png :
       {"fig4_trajectories.png", "fig5a_power_vs_omega.png", "fig5b_speed_vs_omega.png", "fig5c_speed_vs_power.png"}) {
    EXPECT_GT(readFile(dir + "/" + png).size(), 1000u) << png;
  }
}

}  // namespace
}  // namespace llama_experiments
