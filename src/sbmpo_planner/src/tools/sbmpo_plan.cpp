// sbmpo_plan: plans a scenario headlessly (DESIGN.md "Command-line tools").
#include <CLI/CLI.hpp>

#include <cstdio>
#include <iostream>

#include "sbmpo_planner/plan_io.h"
#include "sbmpo_planner/planner.h"
#include "sbmpo_planner/stride_model_adapter.h"

namespace {

constexpr int kBadInput = 2;
constexpr int kNoPlan = 3;

int fail(int code, const std::string& message) {
  std::cerr << "sbmpo_plan: " << message << std::endl;
  return code;
}

}  // namespace

int main(int argc, char** argv) {
  using namespace sbmpo_planner;
  CLI::App app{"Plans a scenario with SBMPO (LPA* over sampled strides) and prints the plan."};
  std::string scenario_file, cost, model_file = defaultStrideModelFile(), params_file = defaultParamsFile(), out_file;
  bool json = false;
  app.add_option("--scenario", scenario_file, "scenario YAML (DESIGN.md format)")->required();
  app.add_option("--cost", cost, "energy or distance")->required()->check(CLI::IsMember({"energy", "distance"}));
  app.add_option("--model", model_file, "stride model file (default: the installed model)");
  app.add_option("--params", params_file, "planner parameters YAML (default: config/sbmpo.yaml)");
  app.add_option("--out", out_file, "write the plan JSON to this file");
  app.add_flag("--json", json, "print the plan JSON on stdout");
  try {
    app.parse(argc, argv);
  } catch (const CLI::ParseError& e) {
    if (e.get_exit_code() == 0) return app.exit(e);
    return fail(kBadInput, e.what());
  }

  llama_world::Scenario scenario;
  Status s = llama_world::loadScenario(scenario_file, &scenario);
  if (!s.ok()) return fail(kBadInput, s.error);
  PlannerParams params;
  s = loadPlannerParams(params_file, &params);
  if (!s.ok()) return fail(kBadInput, s.error);
  params.cost = cost;
  Propagation propagation;
  parsePropagation(params.propagation, &propagation);
  std::shared_ptr<const StrideModelAdapter> model;
  s = StrideModelAdapter::load(model_file, propagation, &model);
  if (!s.ok()) return fail(kBadInput, s.error);
  std::unique_ptr<Planner> planner;
  s = Planner::create(params, model, &planner);
  if (!s.ok()) return fail(kBadInput, s.error);
  const PlanningProblem problem = problemFromScenario(scenario);
  s = planner->setMap(problem.grid);
  if (!s.ok()) return fail(kBadInput, scenario_file + ": " + s.error);

  const Plan plan = planner->solve(problem.start, problem.goal);
  const nlohmann::json j = planToJson(plan, scenario.name, cost, model->describe());
  if (!out_file.empty()) {
    s = writeJsonFile(out_file, j);
    if (!s.ok()) return fail(kBadInput, s.error);
  }
  if (json) {
    std::cout << j.dump(1) << std::endl;
  } else {
    std::printf("%s %s: %s, %zu strides, %.2f m, %.1f J, %.2f s, %zu expansions, %.3f ms\n", scenario.name.c_str(),
                cost.c_str(), toString(plan.status), plan.strides.size(), plan.distance, plan.energy, plan.duration,
                plan.expansions, plan.planning_time_ms);
  }
  if (plan.status == PlanStatus::kInvalidStart || plan.status == PlanStatus::kInvalidGoal) {
    return fail(kBadInput, scenario_file + ": " + toString(plan.status) + ": " + plan.message);
  }
  if (!plan.found()) return fail(kNoPlan, scenario_file + ": " + toString(plan.status) + ": " + plan.message);
  return 0;
}
