// Both bundled scenarios with the installed stride model.
#include <gtest/gtest.h>
#include <sys/stat.h>

#include <cstdio>
#include <cstdlib>
#include <fstream>
#include <map>
#include <random>
#include <set>
#include <sstream>

#include "sbmpo_planner/plan_io.h"
#include "sbmpo_planner/stride_model_adapter.h"
#include "test_helpers.h"

namespace sbmpo_planner {
namespace {

std::shared_ptr<const StrideModelAdapter> defaultModel() {
  static std::shared_ptr<const StrideModelAdapter> model = [] {
    std::shared_ptr<const StrideModelAdapter> m;
    const Status s = StrideModelAdapter::load(defaultStrideModelFile(), Propagation::kPaper, &m);
    EXPECT_TRUE(s.ok()) << s.error;
    return m;
  }();
  return model;
}

PlanningProblem loadProblem(const std::string& name) {
  llama_world::Scenario sc;
  const Status s = llama_world::loadScenario(scenariosDir() + "/" + name + ".yaml", &sc);
  EXPECT_TRUE(s.ok()) << s.error;
  return problemFromScenario(sc);
}

Plan planWith(const PlanningProblem& problem, const std::string& cost, PlannerParams params = PlannerParams()) {
  params.cost = test::parsed(cost, parseCostKind);
  auto planner = test::makePlanner(params, defaultModel());
  EXPECT_NE(planner, nullptr);
  EXPECT_TRUE(planner->setMap(problem.grid).ok());
  return planner->solve(problem.start, problem.goal);
}

class ScenarioPlans : public ::testing::TestWithParam<std::string> {};

TEST_P(ScenarioPlans, BothCostsGiveExactCollisionFreePlansWithTheExpectedTradeOff) {
  // The installed config (what sbmpo_plan, the node and the main job use) and the paper's planner
  // (PlannerParams defaults: no keep-clear zone, turn margin or transition energies).
  const PlanningProblem problem = loadProblem(GetParam());
  PlannerParams shipped;
  ASSERT_TRUE(loadPlannerParams(defaultParamsFile(), &shipped).ok());
  const double span = std::hypot(problem.goal.x - problem.start.x, problem.goal.y - problem.start.y);
  for (const bool paper : {false, true}) {
    const PlannerParams params = paper ? PlannerParams() : shipped;
    const Plan energy = planWith(problem, "energy", params);
    const Plan distance = planWith(problem, "distance", params);
    for (const Plan* p : {&energy, &distance}) {
      ASSERT_EQ(p->status, PlanStatus::kExact) << p->message;
      EXPECT_TRUE(problem.goal.contains(p->strides.back().end.x, p->strides.back().end.y));
      EXPECT_FALSE(test::planCollides(*p, *defaultModel(), problem.grid, PlannerParams().footprint));
      EXPECT_LT(test::repropagationError(*p, *defaultModel()), 1e-9);
    }
    // The energy plan spends less.
    EXPECT_LT(energy.energy, distance.energy) << GetParam();
    if (!paper) {
      // Each is best at what it optimises up to merging, which keeps one state per xy cell: the
      // distance plan is at most a cell longer than the energy plan (with the inner-stroke model
      // the gap distance plan is 0.12 m longer, 0.7 %; docs/planner.md).
      EXPECT_LE(distance.distance, energy.distance + params.xy_resolution) << GetParam();
    } else if (GetParam() == "gap") {
      EXPECT_LE(distance.distance, energy.distance) << GetParam();
    }
    // (With the paper's parameters the scattered distance search loses the route through the field
    // to merging, 23.99 m against the energy plan's 22.93 m: a known limit, docs/planner.md.)
    // The start-goal distances of the bundled scenarios (Fig. 8: about 16-17 m, Fig. 9: 22 m).
    EXPECT_GT(distance.distance, span - problem.goal.tolerance);
  }
}

TEST_P(ScenarioPlans, TheFineConfigPlansExactlyAndThreadsTheScatteredField) {
  // config/sbmpo_fine.yaml (clearance-adaptive cells, more headings and samples): exact,
  // collision-free plans with the energy trade-off; on scattered the distance plan goes through the
  // field (22.7 m) where the shipped config's goes around it (24.2 m).
  const PlanningProblem problem = loadProblem(GetParam());
  PlannerParams shipped, fine;
  ASSERT_TRUE(loadPlannerParams(defaultParamsFile(), &shipped).ok());
  const std::string fine_file = defaultParamsFile().substr(0, defaultParamsFile().rfind('/')) + "/sbmpo_fine.yaml";
  ASSERT_TRUE(loadPlannerParams(fine_file, &fine).ok()) << loadPlannerParams(fine_file, &fine).error;
  ASSERT_GT(fine.fine_xy_factor, 1);
  const Plan energy = planWith(problem, "energy", fine);
  const Plan distance = planWith(problem, "distance", fine);
  for (const Plan* p : {&energy, &distance}) {
    ASSERT_EQ(p->status, PlanStatus::kExact) << p->message;
    EXPECT_FALSE(test::planCollides(*p, *defaultModel(), problem.grid, fine.footprint));
  }
  EXPECT_LT(energy.energy, distance.energy) << GetParam();
  if (GetParam() == "scattered") {
    EXPECT_LT(distance.distance, planWith(problem, "distance", shipped).distance - 1.0);
  }
}

INSTANTIATE_TEST_SUITE_P(Bundled, ScenarioPlans, ::testing::Values("gap", "scattered"));

/// The top-level "key: value" pairs of a parameter file, comments dropped.
std::map<std::string, std::string> yamlPairs(const std::string& file) {
  std::map<std::string, std::string> pairs;
  std::ifstream in(file);
  std::string line;
  while (std::getline(in, line)) {
    line = line.substr(0, line.find('#'));
    const std::size_t colon = line.find(':');
    if (line.empty() || line[0] == ' ' || colon == std::string::npos) continue;
    std::string value = line.substr(colon + 1);
    value.erase(0, value.find_first_not_of(' '));
    value.erase(value.find_last_not_of(' ') + 1);
    pairs[line.substr(0, colon)] = value;
  }
  return pairs;
}

/// The keys config/@p name, an overlay on the shipped parameter file (base: sbmpo.yaml), sets, with
/// the shipped value and its own (each must differ: an overlay states only what differs), and the
/// file's parameters in @p params.
std::map<std::string, std::pair<std::string, std::string>> differencesFromShipped(const std::string& name,
                                                                                  PlannerParams* params) {
  const std::string file = defaultParamsFile().substr(0, defaultParamsFile().rfind('/')) + "/" + name;
  const std::map<std::string, std::string> shipped = yamlPairs(defaultParamsFile()), other = yamlPairs(file);
  EXPECT_GT(shipped.size(), 20u);
  EXPECT_EQ(other.count("base") ? other.at("base") : "(none)", "sbmpo.yaml") << name;
  std::map<std::string, std::pair<std::string, std::string>> diff;
  for (const auto& kv : other) {
    if (kv.first == "base") continue;
    const auto it = shipped.find(kv.first);
    const std::string ours = it == shipped.end() ? "(none)" : it->second;
    EXPECT_NE(ours, kv.second) << name << " repeats " << kv.first;
    diff[kv.first] = {ours, kv.second};
  }
  const Status s = loadPlannerParams(file, params);
  EXPECT_TRUE(s.ok()) << s.error;
  return diff;
}

std::set<std::string> keysOf(const std::map<std::string, std::pair<std::string, std::string>>& diff) {
  std::set<std::string> keys;
  for (const auto& kv : diff) keys.insert(kv.first);
  return keys;
}

TEST(PaperConfig, IsTheShippedConfigWithoutTheStacksAdditions) {
  // config/sbmpo_paper.yaml (the paper's cost, for comparing planning times with the paper): the
  // shipped file with the start and transition energies, the turn margin and the keep-clear
  // penalty at 0, and nothing else changed; it plans both scenarios exactly, the energy plan
  // spending less.
  PlannerParams params;
  const auto diff = differencesFromShipped("sbmpo_paper.yaml", &params);
  const std::set<std::string> expected = {"transition_energy_per_hz", "start_energy_per_hz", "turn_margin",
                                          "soft_penalty"};
  ASSERT_EQ(keysOf(diff), expected);
  for (const auto& kv : diff) {
    EXPECT_NE(std::stod(kv.second.first), 0.0) << kv.first;
    EXPECT_EQ(std::stod(kv.second.second), 0.0) << kv.first;
  }
  for (const char* scenario : {"gap", "scattered"}) {
    const PlanningProblem problem = loadProblem(scenario);
    const Plan energy = planWith(problem, "energy", params);
    const Plan distance = planWith(problem, "distance", params);
    ASSERT_EQ(energy.status, PlanStatus::kExact) << energy.message;
    ASSERT_EQ(distance.status, PlanStatus::kExact) << distance.message;
    EXPECT_LT(energy.energy, distance.energy) << scenario;
  }
}

TEST(FastConfig, IsTheShippedConfigWithTheTurnSamplerAndPlansBothScenarios) {
  // config/sbmpo_fast.yaml (docs/planner.md "A turn-rate sampler"): the shipped file with the turns
  // sampler, its sample count and cell sizes, and nothing else changed. With LLAMA's model every
  // stride runs at 4.74 Hz, the domain's top, where straight strides spend least per metre. Exact,
  // collision-free plans on both scenarios; the energy plan spends less than the distance plan.
  PlannerParams params;
  const auto diff = differencesFromShipped("sbmpo_fast.yaml", &params);
  const std::set<std::string> expected = {"sampler", "samples_per_expansion", "xy_resolution", "heading_cells"};
  ASSERT_EQ(keysOf(diff), expected);
  EXPECT_EQ(params.sampler, SamplerKind::kTurns);
  for (const char* scenario : {"gap", "scattered"}) {
    const PlanningProblem problem = loadProblem(scenario);
    const Plan energy = planWith(problem, "energy", params);
    const Plan distance = planWith(problem, "distance", params);
    for (const Plan* p : {&energy, &distance}) {
      ASSERT_EQ(p->status, PlanStatus::kExact) << p->message;
      EXPECT_FALSE(test::planCollides(*p, *defaultModel(), problem.grid, params.footprint));
      EXPECT_LT(test::repropagationError(*p, *defaultModel()), 1e-9);
      for (const PlannedStride& s : p->strides) EXPECT_NEAR(s.control.f, defaultModel()->domain().f_max, 1e-9);
    }
    EXPECT_LT(energy.energy, distance.energy) << scenario;
    EXPECT_LE(distance.distance, energy.distance + params.xy_resolution) << scenario;
  }
}

TEST(StrideModelAdapter, PredictsLikeTheLibraryAndBoundsEnergyPerMetre) {
  const auto model = defaultModel();
  ASSERT_NE(model, nullptr);
  const stride_model::Prediction raw = model->strideModel().predict(3.3, 0.05);
  const Prediction p = model->predict({3.3, 0.05});
  EXPECT_EQ(p.omega, raw.omega);
  EXPECT_EQ(p.vx, raw.vx);
  EXPECT_EQ(p.power, raw.power);
  EXPECT_EQ(model->domain().f_max, model->strideModel().domain().f_max);
  const double bound = model->energyPerMetreLowerBound();
  std::mt19937_64 rng(23);
  const ControlDomain& d = model->domain();
  std::uniform_real_distribution<double> uf(d.f_min, d.f_max), ud(d.dy_min, d.dy_max);
  double sampled_min = 1e300;
  for (int i = 0; i < 100000; ++i) {
    const Prediction q = model->predict({uf(rng), ud(rng)});
    const double e = q.power / q.speed();
    ASSERT_GE(e, bound);
    sampled_min = std::min(sampled_min, e);
  }
  EXPECT_GT(bound, 0.99 * sampled_min);  // certified and tight
  std::shared_ptr<const StrideModelAdapter> missing;
  EXPECT_FALSE(StrideModelAdapter::load("/nonexistent/model.json", Propagation::kPaper, &missing).ok());
  // A model of another gait reads its second input as yaw or lateral, not DY: refused.
  const Status s =
      StrideModelAdapter::load(stride_model::defaultModelFile(llama_world::Gait::kTurn), Propagation::kPaper, &missing);
  EXPECT_NE(s.error.find("is a model of the turn"), std::string::npos) << s.error;
}

TEST(PlanIo, JsonHasTheDesignFieldsAndRoundTrips) {
  const PlanningProblem problem = loadProblem("gap");
  const Plan plan = planWith(problem, "energy");
  const nlohmann::json j = planToJson(plan, "gap", "energy", "m");
  for (const char* key : {"scenario", "cost", "status", "planning_time_ms", "expansions", "predicted", "strides"}) {
    EXPECT_TRUE(j.contains(key)) << key;
  }
  for (const char* key : {"distance_m", "energy_J", "duration_s"}) EXPECT_TRUE(j["predicted"].contains(key)) << key;
  for (const char* key : {"f", "dy", "duration_s", "x", "y", "yaw"}) EXPECT_TRUE(j["strides"][0].contains(key)) << key;
  const std::string file = ::testing::TempDir() + "/sbmpo_plan_roundtrip.json";
  ASSERT_TRUE(writeJsonFile(file, j).ok());
  Plan back;
  ASSERT_TRUE(loadPlanFile(file, &back).ok());
  EXPECT_EQ(back.status, plan.status);
  ASSERT_EQ(back.strides.size(), plan.strides.size());
  EXPECT_DOUBLE_EQ(back.strides.back().end.x, plan.strides.back().end.x);
  EXPECT_DOUBLE_EQ(back.energy, plan.energy);
  EXPECT_FALSE(planFromJson(nlohmann::json::object(), &back).ok());
}

// ---- the command-line tool ----

struct ToolRun {
  int code;
  std::string out, err;
};

ToolRun runTool(const std::string& args) {
  const std::string dir = ::testing::TempDir();
  const std::string out = dir + "/sbmpo_plan_stdout.txt", err = dir + "/sbmpo_plan_stderr.txt";
  const int status = std::system((std::string(SBMPO_PLAN_EXE) + " " + args + " > " + out + " 2> " + err).c_str());
  auto slurp = [](const std::string& f) {
    std::ifstream in(f);
    std::stringstream ss;
    ss << in.rdbuf();
    return ss.str();
  };
  return {WIFEXITED(status) ? WEXITSTATUS(status) : -1, slurp(out), slurp(err)};
}

int lines(const std::string& s) { return static_cast<int>(std::count(s.begin(), s.end(), '\n')); }

TEST(SbmpoPlanTool, PrintsThePlanJsonAndWritesTheFile) {
  const std::string out = ::testing::TempDir() + "/sbmpo_plan_gap.json";
  const ToolRun r = runTool("--scenario " + scenariosDir() + "/gap.yaml --cost distance --json --out " + out);
  ASSERT_EQ(r.code, 0) << r.err;
  const nlohmann::json j = nlohmann::json::parse(r.out);
  EXPECT_EQ(j["status"], "exact");
  EXPECT_EQ(j["cost"], "distance");
  Plan plan;
  EXPECT_TRUE(loadPlanFile(out, &plan).ok());
  EXPECT_EQ(plan.strides.size(), j["strides"].size());
}

TEST(SbmpoPlanTool, RefusesBadInputWithOneLine) {
  const std::string data = SBMPO_TEST_DATA;
  for (const std::string& args : std::vector<std::string>{
           "--scenario /nonexistent.yaml --cost energy", "--scenario " + data + "/start_in_obstacle.yaml --cost energy",
           "--scenario " + data + "/goal_in_obstacle.yaml --cost distance",
           "--scenario " + scenariosDir() + "/gap.yaml --cost time",
           "--scenario " + scenariosDir() + "/gap.yaml --cost energy --model /nonexistent.json"}) {
    const ToolRun r = runTool(args);
    EXPECT_EQ(r.code, 2) << args << ": " << r.err;
    EXPECT_EQ(lines(r.err), 1) << args << ": " << r.err;
  }
  const ToolRun r = runTool("--scenario " + data + "/start_in_obstacle.yaml --cost energy");
  EXPECT_NE(r.err.find("invalid_start"), std::string::npos) << r.err;
}

TEST(SbmpoPlanTool, ExitsNonZeroWhenNoPlanExists) {
  const ToolRun r = runTool("--scenario " + std::string(SBMPO_TEST_DATA) + "/unreachable.yaml --cost energy --json");
  EXPECT_EQ(r.code, 3) << r.err;
  EXPECT_EQ(lines(r.err), 1) << r.err;
  EXPECT_EQ(nlohmann::json::parse(r.out)["status"], "no_path");
}

// A scenario name that is not UTF-8 is written with replacement characters, not thrown on.
TEST(SbmpoPlanTool, WritesAPlanForANameThatIsNotUtf8) {
  std::ifstream in(scenariosDir() + "/gap.yaml");
  std::stringstream text;
  text << in.rdbuf();
  std::string yaml = text.str();
  const std::size_t at = yaml.find("name: gap");
  ASSERT_NE(at, std::string::npos);
  yaml.replace(at, 9, "name: \"gap \xff\xfe\"");
  const std::string file = ::testing::TempDir() + "/not_utf8.yaml", out = ::testing::TempDir() + "/not_utf8.json";
  std::ofstream(file) << yaml;
  const ToolRun r = runTool("--scenario " + file + " --cost energy --json --out " + out);
  ASSERT_EQ(r.code, 0) << r.err;
  EXPECT_NE(nlohmann::json::parse(r.out)["scenario"].get<std::string>().find("\xef\xbf\xbd"), std::string::npos);
  Plan plan;
  EXPECT_TRUE(loadPlanFile(out, &plan).ok());
}

// A run that ends without a plan, or cannot write, leaves what --out names as it was.
TEST(SbmpoPlanTool, AFailedRunLeavesTheOutputAsItWas) {
  const std::string out = ::testing::TempDir() + "/sbmpo_plan_kept.json";
  std::ofstream(out) << "{\"kept\": true}\n";
  const ToolRun r =
      runTool("--scenario " + std::string(SBMPO_TEST_DATA) + "/unreachable.yaml --cost energy --out " + out);
  EXPECT_EQ(r.code, 3) << r.err;
  std::ifstream in(out);
  std::stringstream kept;
  kept << in.rdbuf();
  EXPECT_EQ(kept.str(), "{\"kept\": true}\n");
  const std::string dir = ::testing::TempDir() + "/sbmpo_plan_out_dir";
  ::mkdir(dir.c_str(), 0755);
  const ToolRun d = runTool("--scenario " + scenariosDir() + "/gap.yaml --cost energy --out " + dir);
  EXPECT_NE(d.code, 0);
  EXPECT_EQ(lines(d.err), 1) << d.err;
  EXPECT_NE(d.err.find("not a regular file"), std::string::npos) << d.err;
  struct stat st;
  EXPECT_TRUE(::stat(dir.c_str(), &st) == 0 && S_ISDIR(st.st_mode));
}

}  // namespace
}  // namespace sbmpo_planner
