// sbmpo_plan: plans a scenario headlessly (DESIGN.md "Command-line tools").
#include <CLI/CLI.hpp>

#include <cstdio>
#include <iostream>

#include "sbmpo_planner/plan_io.h"
#include "sbmpo_planner/planner.h"
#include "sbmpo_planner/stride_model_adapter.h"

namespace {

using namespace sbmpo_planner;

constexpr int kBadInput = 2;
constexpr int kNoPlan = 3;

int fail(int code, const std::string& message) {
  std::cerr << "sbmpo_plan: " << message << std::endl;
  return code;
}

/// The command line.
struct Options {
  std::string scenario_file, cost, model_file = defaultStrideModelFile(), params_file = defaultParamsFile(), out_file;
  bool json = false;
};

/// What a run produced: the plan and its JSON.
struct Result {
  std::string scenario_name;
  Plan plan;
  nlohmann::json json;
};

/// Parses the command line; a non-negative @p exit_code means exit with it (help, or bad usage).
Options parse(int argc, char** argv, int* exit_code) {
  CLI::App app{"Plans a scenario with SBMPO (LPA* over sampled strides) and prints the plan."};
  Options o;
  app.add_option("--scenario", o.scenario_file, "scenario YAML (DESIGN.md format)")->required();
  app.add_option("--cost", o.cost, "energy or distance")->required()->check(CLI::IsMember({"energy", "distance"}));
  app.add_option("--model", o.model_file, "stride model file (default: the installed model)");
  app.add_option("--params", o.params_file, "planner parameters YAML (default: config/sbmpo.yaml)");
  app.add_option("--out", o.out_file, "write the plan JSON to this file");
  app.add_flag("--json", o.json, "print the plan JSON on stdout");
  *exit_code = -1;
  try {
    app.parse(argc, argv);
  } catch (const CLI::ParseError& e) {
    *exit_code = e.get_exit_code() == 0 ? app.exit(e) : fail(kBadInput, e.what());
  }
  return o;
}

/// Loads the scenario, the params and the model, and plans; the error is what to report.
Status run(const Options& o, Result* out) {
  llama_world::Scenario scenario;
  Status s = llama_world::loadScenario(o.scenario_file, &scenario);
  if (!s.ok()) return s;
  PlannerParams params;
  s = loadPlannerParams(o.params_file, &params);
  if (!s.ok()) return s;
  s = parseCostKind(o.cost, &params.cost);  // CLI11 checked it
  if (!s.ok()) return s;
  std::shared_ptr<const StrideModelAdapter> model;
  s = StrideModelAdapter::load(o.model_file, params.propagation, &model);
  if (!s.ok()) return s;
  std::unique_ptr<Planner> planner;
  s = Planner::create(params, model, &planner);
  if (!s.ok()) return s;
  const PlanningProblem problem = problemFromScenario(scenario);
  s = planner->setMap(problem.grid);
  if (!s.ok()) return Status::failure(o.scenario_file + ": " + s.error);

  out->scenario_name = scenario.name;
  out->plan = planner->solve(problem.start, problem.goal);
  out->json = planToJson(out->plan, scenario.name, o.cost, model->describe());
  return Status::success();
}

/// Writes and prints the result; returns the exit code.
int write(const Options& o, const Result& r) {
  const Plan& plan = r.plan;
  // A plan file holds a path: a failed search leaves an existing file as it was.
  if (!o.out_file.empty() && plan.found()) {
    const Status s = writeJsonFile(o.out_file, r.json);
    if (!s.ok()) return fail(kBadInput, s.error);
  }
  if (o.json) {
    std::cout << jsonText(r.json) << std::flush;
  } else {
    std::printf("%s %s: %s, %zu strides, %.2f m, %.1f J, %.2f s, %zu expansions, %.3f ms\n", r.scenario_name.c_str(),
                o.cost.c_str(), toString(plan.status), plan.strides.size(), plan.distance, plan.energy, plan.duration,
                plan.expansions, plan.planning_time_ms);
  }
  if (plan.status == PlanStatus::kInvalidStart || plan.status == PlanStatus::kInvalidGoal) {
    return fail(kBadInput, o.scenario_file + ": " + toString(plan.status) + ": " + plan.message);
  }
  if (!plan.found()) return fail(kNoPlan, o.scenario_file + ": " + toString(plan.status) + ": " + plan.message);
  return 0;
}

}  // namespace

int main(int argc, char** argv) {
  int exit_code;
  const Options options = parse(argc, argv, &exit_code);
  if (exit_code >= 0) return exit_code;
  Result result;
  const Status s = run(options, &result);
  if (!s.ok()) return fail(kBadInput, s.error);
  return write(options, result);
}
