// llama_sim_run: headless batch runs over the simulator core (DESIGN.md
// "Command-line tools"). Needs no roscore; --record writes a rosbag directly.

#include <CLI/CLI.hpp>
#include <iostream>
#include <nlohmann/json.hpp>
#include <sstream>

#include "llama_bullet_sim/plan_follower.h"
#include "llama_bullet_sim/ros/conversions.h"
#include "llama_bullet_sim/run.h"
#include "llama_experiments/sbmpc_follower.h"
#include "stride_model/ros/stride_bag.h"

namespace {

using llama_bullet_sim::Status;

int fail(const std::string& message) {
  std::cerr << "llama_sim_run: " << message << "\n";
  return 2;
}

Status parseGait(const std::string& text, llama_bullet_sim::GaitCommand* gait) {
  std::istringstream in(text);
  char comma = 0;
  double f = 0.0, dy = 0.0;
  if (!(in >> f >> comma >> dy) || comma != ',' || !(in >> std::ws).eof()) {
    return Status::failure("--gait expects F,DY (e.g. 4.74,0.0), got '" + text + "'");
  }
  *gait = {f, dy};
  return Status::success();
}

nlohmann::json toJson(const llama_bullet_sim::RunSummary& s) {
  return {{"reached_goal", s.reached_goal},
          {"collisions", s.collisions},
          {"fell", s.fell},
          {"fall_reason", s.fall_reason},
          {"strides", s.strides},
          {"distance_m", s.distance_m},
          {"energy_J", s.energy_J},
          {"duration_s", s.duration_s},
          {"mean_speed_mps", s.mean_speed_mps},
          {"mean_yaw_rate_radps", s.mean_yaw_rate_radps},
          {"mean_power_W", s.mean_power_W},
          {"motion_start_s", s.motion_start_s},
          {"sim_time_s", s.sim_time_s},
          {"wall_time_s", s.wall_time_s},
          {"min_contact_mass_kg", s.min_contact_mass_kg}};
}

nlohmann::json poseList(const std::vector<llama_bullet_sim::Pose2D>& poses) {
  nlohmann::json list = nlohmann::json::array();
  for (const auto& p : poses) list.push_back({p.x, p.y});
  return list;
}

// The plan-run fields besides the RunSummary's.
void addPlanRun(const llama_bullet_sim::PlanFile& plan, const std::string& tracker,
                const llama_bullet_sim::PlanRunReport& report, nlohmann::json* out) {
  nlohmann::json& j = *out;
  j["tracker"] = tracker;
  j["end_reason"] = report.end_reason;
  j["scenario"] = plan.scenario;
  j["cost"] = plan.cost;
  j["planning_time_ms"] = plan.planning_time_ms;
  j["predicted"] = {{"distance_m", plan.predicted_distance_m},
                    {"energy_J", plan.predicted_energy_J},
                    {"duration_s", plan.predicted_duration_s}};
  j["decisions"] = report.follower.decisions;
  j["corrections"] = report.follower.corrections;
  j["replans"] = report.follower.replans;
  j["late_commands"] = report.follower.late_commands;
  j["follower_failed"] = report.follower.failed;
  j["follower_reason"] = report.follower.reason;
  std::vector<llama_bullet_sim::Pose2D> planned;
  if (plan.start) planned.push_back(*plan.start);
  for (const auto& st : plan.strides) planned.push_back(st.end);
  j["planned"] = poseList(planned);
  j["executed"] = poseList(report.executed);
  nlohmann::json commands = nlohmann::json::array();
  for (const auto& c : report.commands) commands.push_back({c.f, c.dy});
  j["commands"] = commands;  // every command sent, in order ([0, 0] = stand)
}

// The follower named by --tracker.
Status makeFollower(const std::string& tracker, std::unique_ptr<llama_bullet_sim::PlanFollower>* follower) {
  if (tracker == "open_loop") {
    *follower = std::make_unique<llama_bullet_sim::OpenLoopFollower>();
  } else if (tracker == "sbmpc") {
    *follower = std::make_unique<llama_experiments::SbmpcFollower>();
  } else {
    return Status::failure("--tracker must be sbmpc or open_loop, got '" + tracker + "'");
  }
  return Status::success();
}

/// The command line.
struct Options {
  std::string scenario_file, gait_text, record, plan_file, tracker, controller_name = "trot";
  double duration = 0.0;
  bool json = false;
  llama_bullet_sim::ControllerChoice controller;  //!< the type from --controller, the gait file from --gait-file
  llama_bullet_sim::FollowerOptions follower;

  bool planRun() const { return !plan_file.empty(); }
};

/// What a run produced.
struct Result {
  llama_bullet_sim::RunSummary summary;
  llama_bullet_sim::PlanFile plan;         //!< with --plan
  llama_bullet_sim::PlanRunReport report;  //!< with --plan
  std::string warning;                     //!< how runGait() clamped the gait, if it did
};

/// The first combination of options that makes no sense; defaults --tracker.
Status validate(Options* o) {
  if (!o->planRun() && !o->tracker.empty()) return Status::failure("--tracker needs --plan");
  if (o->planRun() && (!o->gait_text.empty() || o->duration > 0.0)) {
    return Status::failure("--plan excludes --gait and --duration");
  }
  if (o->planRun() && o->scenario_file.empty()) return Status::failure("--plan needs --scenario");
  if (!o->planRun() && o->gait_text.empty()) return Status::failure("--gait F,DY (or --plan FILE) is required");
  if (!o->planRun() && !(o->duration > 0.0)) return Status::failure("--duration S (> 0) is required");
  if (o->planRun() && o->tracker.empty()) o->tracker = "sbmpc";
  return llama_bullet_sim::parseControllerType(o->controller_name, &o->controller.type);
}

/// Parses the command line; a non-negative @p exit_code means exit with it (help, or bad usage).
Options parse(int argc, char** argv, int* exit_code) {
  CLI::App app{"Runs the LLAMA simulator headless and prints what the run did."};
  Options o;
  app.add_option("--scenario", o.scenario_file, "scenario file (default: open ground)");
  app.add_option("--gait", o.gait_text, "constant command F,DY after the start-up");
  app.add_option("--duration", o.duration, "simulated seconds, start-up included");
  app.add_option("--record", o.record, "write every stride to this rosbag (/llama/stride)");
  app.add_flag("--json", o.json, "print a JSON object");
  app.add_option("--controller", o.controller_name, "trot (default) or stand");
  app.add_option("--gait-file", o.controller.gait_file, "gait parameters of the trot controller");
  app.add_option("--plan", o.plan_file, "plan JSON (sbmpo_plan --out) to execute; needs --scenario");
  app.add_option("--tracker", o.tracker, "with --plan: sbmpc (default) or open_loop");
  app.add_option("--model", o.follower.model_file, "with --tracker sbmpc: stride model file (default: installed)");
  app.add_option("--params", o.follower.params_file, "with --tracker sbmpc: planner parameters YAML");
  app.add_option("--tracker-params", o.follower.tracker_params_file, "with --tracker sbmpc: tracker parameters YAML");
  *exit_code = -1;
  try {
    app.parse(argc, argv);
  } catch (const CLI::CallForHelp& e) {
    *exit_code = app.exit(e);
    return o;
  } catch (const CLI::ParseError& e) {
    *exit_code = fail(e.what());
    return o;
  }
  const Status s = validate(&o);
  if (!s.ok()) *exit_code = fail(s.error);
  return o;
}

/// Loads the scenario and the plan or the gait, and runs, recording strides to --record; the error is what to report.
Status run(const Options& o, Result* out) {
  llama_bullet_sim::SimConfig config;
  Status s = llama_bullet_sim::loadTableOneParams(&config);
  if (!s.ok()) return s;
  llama_bullet_sim::Scenario scenario;
  if (!o.scenario_file.empty()) {
    s = llama_world::loadScenario(o.scenario_file, &scenario);
    if (!s.ok()) return s;
    config.scenario = scenario;
  }
  std::unique_ptr<llama_bullet_sim::PlanFollower> follower;
  llama_bullet_sim::GaitCommand gait;
  if (o.planRun()) {
    s = llama_world::readPlanFile(o.plan_file, &out->plan);
    if (!s.ok()) return s;
    if (!out->plan.found()) {
      return Status::failure(o.plan_file + ": the plan has no path (status " + out->plan.status + ")");
    }
    s = makeFollower(o.tracker, &follower);
    if (!s.ok()) return s;
    s = follower->initialize(out->plan, scenario, o.follower);
    if (!s.ok()) return Status::failure(o.tracker + ": " + s.error);
  } else {
    // Read here rather than in parse() so that a bad scenario is still reported first.
    s = parseGait(o.gait_text, &gait);
    if (!s.ok()) return s;
  }

  // Written to FILE.partial and renamed at the end: a failed run (a full disk) leaves FILE as it was.
  std::unique_ptr<stride_model::StrideBagWriter> bag;
  if (!o.record.empty()) {
    s = stride_model::StrideBagWriter::open(o.record, "llama_sim_run", &bag);
    if (!s.ok()) return s;
  }
  Status bag_status;
  auto on_stride = [&](const llama_bullet_sim::StrideRecord& r) {
    if (bag && bag_status.ok()) bag_status = bag->write(r);
  };
  if (o.planRun()) {
    llama_bullet_sim::PlanRunOptions run;
    run.config = config;
    run.controller = o.controller;
    s = llama_bullet_sim::runPlan(run, out->plan, follower.get(), on_stride, &out->summary, &out->report);
  } else {
    llama_bullet_sim::GaitRunOptions run;
    run.config = config;
    run.controller = o.controller;
    run.gait = gait;
    run.duration = o.duration;
    s = llama_bullet_sim::runGait(run, on_stride, &out->summary, &out->warning);
  }
  if (!s.ok()) return s;  // the bag's destructor leaves FILE alone
  if (!bag_status.ok()) return bag_status;
  return bag ? bag->close() : Status::success();
}

/// Prints the clamping warning on stderr and the run on stdout.
void write(const Options& o, const Result& r) {
  if (!r.warning.empty()) std::cerr << "llama_sim_run: gait clamped: " << r.warning << "\n";
  nlohmann::json out = toJson(r.summary);
  if (o.planRun()) addPlanRun(r.plan, o.tracker, r.report, &out);
  if (o.json) {
    std::cout << out.dump(2) << "\n";
  } else {
    for (const auto& [key, value] : out.items()) std::cout << key << ": " << value << "\n";
  }
}

}  // namespace

int main(int argc, char** argv) {
  int exit_code;
  const Options options = parse(argc, argv, &exit_code);
  if (exit_code >= 0) return exit_code;
  Result result;
  const Status s = run(options, &result);
  if (!s.ok()) return fail(s.error);
  write(options, result);
  return 0;
}
