// Navigation pieces of the simulator: the start/stop trot and open-loop plan runs.
#include <gtest/gtest.h>

#include <cmath>
#include <nlohmann/json.hpp>

#include "llama_bullet_sim/plan_follower.h"
#include "llama_bullet_sim/start_stop_controller.h"
#include "test_util.h"

namespace llama_bullet_sim {
namespace {

std::unique_ptr<Simulator> startStopSim(bool wait_for_command) {
  SimConfig config;
  EXPECT_TRUE(loadTableOneParams(&config).ok());
  ControllerChoice choice;
  choice.start_stop = true;
  choice.wait_for_command = wait_for_command;
  std::unique_ptr<Simulator> sim;
  EXPECT_TRUE(createSimulation(config, choice, &sim).ok());
  return sim;
}

double planarSpeed(const Simulator& sim) {
  const Eigen::Vector3d& v = sim.state().base_linear_velocity;
  return std::hypot(v.x(), v.y());
}

TEST(StartStopController, StandsUntilCommandedThenRunsTheFirstTwoCommands) {
  auto sim = startStopSim(true);
  std::vector<StrideRecord> strides;
  sim->setStrideCallback([&](const StrideRecord& r) { strides.push_back(r); });
  sim->run(1.0);
  EXPECT_TRUE(strides.empty());
  EXPECT_LT(std::hypot(sim->pose().x, sim->pose().y), 0.02);
  // Two commands at once: the first is stride 1's, the second is latched for stride 2.
  ASSERT_TRUE(applyNavigationCommand(sim.get(), {3.0, 0.05}).ok());
  ASSERT_TRUE(applyNavigationCommand(sim.get(), {4.0, -0.05}).ok());
  sim->run(1.0 + 1.0 + 1.0 / 3.0 + 1.0 / 4.0 + 0.05);  // start-up, stride 1, stride 2
  ASSERT_EQ(strides.size(), 2u);
  EXPECT_EQ(strides[0].index, 1);
  EXPECT_TRUE(strides[0].startup);
  EXPECT_DOUBLE_EQ(strides[0].f, 3.0);
  EXPECT_DOUBLE_EQ(strides[0].dy, 0.05);
  EXPECT_NEAR(strides[0].duration, 1.0 / 3.0, 1e-3);
  EXPECT_NEAR(strides[0].start_time, 2.0, 1e-3);  // 1 s standing + the trot's 1 s start-up
  EXPECT_DOUBLE_EQ(strides[1].f, 4.0);
  EXPECT_DOUBLE_EQ(strides[1].dy, -0.05);
  EXPECT_FALSE(strides[1].startup);
}

TEST(StartStopController, StandCommandStopsAtTheNextBoundaryWithoutFalling) {
  auto sim = startStopSim(true);
  std::vector<StrideRecord> strides;
  sim->setStrideCallback([&](const StrideRecord& r) { strides.push_back(r); });
  ASSERT_TRUE(applyNavigationCommand(sim.get(), {4.74, 0.0}).ok());
  sim->run(3.0);  // start-up and about 9 strides at full speed
  const auto* gate = dynamic_cast<const StartStopController*>(sim->controller());
  ASSERT_NE(gate, nullptr);
  ASSERT_FALSE(gate->standing());
  EXPECT_GT(planarSpeed(*sim), 1.0);
  const std::size_t before = strides.size();
  ASSERT_TRUE(applyNavigationCommand(sim.get(), kStandCommand).ok());
  EXPECT_TRUE(gate->standRequested());
  // Within two strides: the running one and one slowest straight stride.
  sim->run(sim->time() + 1.0 / 4.74 + 1.0 / 2.5 + 0.002);
  EXPECT_TRUE(gate->standing());
  ASSERT_EQ(strides.size(), before + 2);
  EXPECT_DOUBLE_EQ(strides.back().f, 2.5);
  EXPECT_DOUBLE_EQ(strides.back().dy, 0.0);
  sim->run(sim->time() + 2.0);
  EXPECT_EQ(strides.size(), before + 2);  // no stride opens while standing
  EXPECT_FALSE(sim->fallen()) << sim->fall().reason;
  EXPECT_LT(planarSpeed(*sim), 0.05);
  // A new command starts again, counting strides from 1.
  ASSERT_TRUE(applyNavigationCommand(sim.get(), {3.5, 0.0}).ok());
  sim->run(sim->time() + 1.0 + 2.0 / 3.5 + 0.01);
  ASSERT_EQ(strides.size(), before + 4);
  EXPECT_EQ(strides[before + 2].index, 1);
  EXPECT_TRUE(strides[before + 2].startup);
  EXPECT_FALSE(sim->fallen());
}

TEST(StartStopController, CommandBeforeTheBoundaryCancelsTheStand) {
  auto sim = startStopSim(false);  // trots from the start like the plain trot controller
  sim->run(2.0);
  const auto* gate = dynamic_cast<const StartStopController*>(sim->controller());
  ASSERT_FALSE(gate->standing());
  ASSERT_TRUE(applyNavigationCommand(sim.get(), kStandCommand).ok());
  ASSERT_TRUE(applyNavigationCommand(sim.get(), {4.0, 0.0}).ok());
  sim->run(3.0);
  EXPECT_FALSE(gate->standing());
}

TEST(StartStopController, StandNeedsTheStartStopController) {
  SimConfig config;
  ASSERT_TRUE(loadTableOneParams(&config).ok());
  std::unique_ptr<Simulator> sim;
  ASSERT_TRUE(createSimulation(config, ControllerChoice(), &sim).ok());
  const Status s = applyNavigationCommand(sim.get(), kStandCommand);
  EXPECT_FALSE(s.ok());
  EXPECT_NE(s.error.find("start/stop"), std::string::npos) << s.error;
}

nlohmann::json straightPlan(int n, double f) {
  nlohmann::json strides = nlohmann::json::array();
  for (int i = 0; i < n; ++i) {
    strides.push_back({{"f", f}, {"dy", 0.0}, {"duration_s", 1.0 / f}, {"x", 0.3 * (i + 1)}, {"y", 0.0}, {"yaw", 0.0}});
  }
  return {{"scenario", "open"},
          {"cost", "energy"},
          {"status", "exact"},
          {"planning_time_ms", 1.5},
          {"expansions", 10},
          {"predicted", {{"distance_m", 0.3 * n}, {"energy_J", 100.0 * n}, {"duration_s", n / f}}},
          {"start", {{"x", 0.0}, {"y", 0.0}, {"yaw", 0.0}}},
          {"goal", {{"x", 0.3 * n}, {"y", 0.0}, {"tolerance", 0.3}}},
          {"strides", strides}};
}

PlanRunOptions openField(double goal_x) {
  PlanRunOptions o;
  EXPECT_TRUE(loadTableOneParams(&o.config).ok());
  Scenario sc;
  sc.name = "open";
  sc.bounds = {-5, 15, -5, 5};
  sc.goal = {goal_x, 0.0, 0.3};
  o.config.scenario = sc;
  return o;
}

TEST(PlanRun, OpenLoopSendsThePlanThenStops) {
  PlanFile plan;
  ASSERT_TRUE(parsePlanJson(straightPlan(6, 4.0), &plan).ok());
  OpenLoopFollower follower;
  ASSERT_TRUE(follower.initialize(plan, *openField(50.0).config.scenario, {}).ok());
  RunSummary summary;
  PlanRunReport report;
  int seen = 0;
  ASSERT_TRUE(runPlan(
                  openField(50.0), plan, &follower, [&](const StrideRecord&) { ++seen; }, &summary, &report)
                  .ok());
  EXPECT_EQ(report.end_reason, "stopped");
  EXPECT_EQ(summary.strides, 7);  // the plan's 6 and the slow stride of the stop
  EXPECT_EQ(seen, 7);
  EXPECT_FALSE(summary.reached_goal);
  EXPECT_FALSE(summary.fell);
  EXPECT_EQ(report.follower.decisions, 7);
  ASSERT_GE(report.commands.size(), 7u);
  EXPECT_DOUBLE_EQ(report.commands[5].f, 4.0);
  EXPECT_TRUE(isStandCommand(report.commands[6]));
  EXPECT_EQ(report.executed.size(), 8u);  // the first stride's start and 7 stride ends
  EXPECT_GT(report.executed.back().x, 1.0);
}

TEST(PlanRun, EndsAtTheGoal) {
  PlanFile plan;
  ASSERT_TRUE(parsePlanJson(straightPlan(30, 4.0), &plan).ok());
  OpenLoopFollower follower;
  ASSERT_TRUE(follower.initialize(plan, *openField(2.0).config.scenario, {}).ok());
  RunSummary summary;
  PlanRunReport report;
  ASSERT_TRUE(runPlan(openField(2.0), plan, &follower, nullptr, &summary, &report).ok());
  EXPECT_EQ(report.end_reason, "goal");
  EXPECT_TRUE(summary.reached_goal);
  EXPECT_LT(summary.strides, 30);
}

TEST(PlanRun, RefusesAPlanWithoutStrides) {
  PlanFile plan;
  nlohmann::json j = straightPlan(0, 4.0);
  j["status"] = "no_path";
  ASSERT_TRUE(parsePlanJson(j, &plan).ok());
  EXPECT_FALSE(plan.found());
  OpenLoopFollower follower;
  EXPECT_FALSE(follower.initialize(plan, Scenario(), {}).ok());
}

TEST(PlanRun, RefusesAPlanWhoseControlsLieOutsideTheDomainNamingTheStride) {
  // The simulator would clamp them, so the run would not be the plan's (it used to run with exit 0).
  nlohmann::json j = straightPlan(4, 4.0);
  j["strides"][2]["f"] = 6.0;
  PlanFile plan;
  ASSERT_TRUE(parsePlanJson(j, &plan).ok());
  OpenLoopFollower follower;
  const Status s = follower.initialize(plan, *openField(50.0).config.scenario, {});
  EXPECT_FALSE(s.ok());
  EXPECT_NE(s.error.find("plan stride 3: command f = 6"), std::string::npos) << s.error;
}

}  // namespace
}  // namespace llama_bullet_sim
