// Plan files: the DESIGN fields parsed, errors naming the field.
#include <gtest/gtest.h>

#include <fstream>
#include <nlohmann/json.hpp>

#include "llama_world/plan_file.h"

namespace llama_world {
namespace {

std::string writeTemp(const std::string& name, const std::string& text) {
  const std::string path = testing::TempDir() + "/" + name;
  std::ofstream(path) << text;
  return path;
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

TEST(PlanFile, ParsesTheDesignFields) {
  PlanFile p;
  ASSERT_TRUE(parsePlanJson(straightPlan(3, 4.0), &p).ok());
  EXPECT_EQ(p.scenario, "open");
  EXPECT_TRUE(p.found());
  EXPECT_EQ(p.expansions, 10u);
  ASSERT_EQ(p.strides.size(), 3u);
  EXPECT_DOUBLE_EQ(p.strides[2].end.x, 0.9);
  EXPECT_DOUBLE_EQ(p.strides[1].command.f, 4.0);
  ASSERT_TRUE(p.goal.has_value());
  EXPECT_DOUBLE_EQ(p.goal->tolerance, 0.3);
  EXPECT_DOUBLE_EQ(p.predicted_energy_J, 300.0);
}

TEST(PlanFile, ErrorsNameTheField) {
  PlanFile p;
  nlohmann::json j = straightPlan(2, 4.0);
  j["strides"][1].erase("dy");
  Status s = parsePlanJson(j, &p);
  ASSERT_FALSE(s.ok());
  EXPECT_NE(s.error.find("strides[1].dy is missing"), std::string::npos) << s.error;
  j = straightPlan(2, 4.0);
  j["predicted"]["energy_J"] = "lots";
  s = parsePlanJson(j, &p);
  EXPECT_NE(s.error.find("predicted.energy_J must be a number"), std::string::npos) << s.error;
  s = readPlanFile(writeTemp("broken_plan.json", "{\"status\": "), &p);
  EXPECT_NE(s.error.find("broken_plan.json: not JSON"), std::string::npos) << s.error;
}

TEST(PlanFile, ADirectoryIsRefusedByName) {
  PlanFile p;
  const std::string dir = testing::TempDir();
  EXPECT_EQ(readPlanFile(dir, &p).error, dir + ": not a regular file");
}

TEST(PlanFile, WritesWhatItReads) {
  nlohmann::json j = straightPlan(3, 4.0);
  j["message"] = "";
  j["predicted"]["transition_energy_J"] = 0.0;
  for (auto& s : j["strides"]) {
    s["energy_J"] = 0.0;
    s["distance_m"] = 0.0;
  }
  PlanFile p;
  ASSERT_TRUE(parsePlanJson(j, &p).ok());
  EXPECT_EQ(toJson(p), j);
  p.model = "m";
  p.start.reset();
  const nlohmann::json k = toJson(p);
  EXPECT_EQ(k.at("model"), "m");
  EXPECT_FALSE(k.contains("start"));
}

}  // namespace
}  // namespace llama_world
