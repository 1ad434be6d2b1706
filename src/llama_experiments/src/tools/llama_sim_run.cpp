// llama_sim_run: headless batch runs over the simulator core (DESIGN.md
// "Command-line tools"). Needs no roscore; --record writes a rosbag directly.
#include <rosbag/bag.h>
#include <rosbag/exceptions.h>

#include <CLI/CLI.hpp>
#include <iostream>
#include <nlohmann/json.hpp>
#include <sstream>

#include "llama_bullet_sim/plan_follower.h"
#include "llama_bullet_sim/ros/conversions.h"
#include "llama_bullet_sim/run.h"
#include "llama_experiments/sbmpc_follower.h"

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
  return {{"reached_goal", s.reached_goal},   {"collisions", s.collisions},
          {"fell", s.fell},                   {"fall_reason", s.fall_reason},
          {"strides", s.strides},             {"distance_m", s.distance_m},
          {"energy_J", s.energy_J},           {"duration_s", s.duration_s},
          {"mean_speed_mps", s.mean_speed_mps}, {"mean_yaw_rate_radps", s.mean_yaw_rate_radps},
          {"mean_power_W", s.mean_power_W},   {"motion_start_s", s.motion_start_s},
          {"sim_time_s", s.sim_time_s},       {"wall_time_s", s.wall_time_s},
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

}  // namespace

int main(int argc, char** argv) {
  CLI::App app{"Runs the LLAMA simulator headless and prints what the run did."};
  std::string scenario_file, gait_text, record, plan, tracker, controller = "trot";
  llama_bullet_sim::GaitRunOptions options;
  double duration = 0.0;
  bool json = false;
  app.add_option("--scenario", scenario_file, "scenario file (default: open ground)");
  app.add_option("--gait", gait_text, "constant command F,DY after the start-up");
  app.add_option("--duration", duration, "simulated seconds, start-up included");
  app.add_option("--record", record, "write every stride to this rosbag (/llama/stride)");
  app.add_flag("--json", json, "print a JSON object");
  app.add_option("--controller", controller, "trot (default) or stand");
  app.add_option("--gait-file", options.controller.gait_file, "gait parameters of the trot controller");
  app.add_option("--plan", plan, "plan JSON (sbmpo_plan --out) to execute; needs --scenario");
  app.add_option("--tracker", tracker, "with --plan: sbmpc (default) or open_loop");
  llama_bullet_sim::FollowerOptions follower_options;
  app.add_option("--model", follower_options.model_file, "with --tracker sbmpc: stride model file (default: installed)");
  app.add_option("--params", follower_options.params_file, "with --tracker sbmpc: planner parameters YAML");
  app.add_option("--tracker-params", follower_options.tracker_params_file, "with --tracker sbmpc: tracker parameters YAML");
  try {
    app.parse(argc, argv);
  } catch (const CLI::CallForHelp& e) {
    return app.exit(e);
  } catch (const CLI::ParseError& e) {
    return fail(e.what());
  }
  const bool plan_run = !plan.empty();
  if (!plan_run && !tracker.empty()) return fail("--tracker needs --plan");
  if (plan_run && (!gait_text.empty() || duration > 0.0)) return fail("--plan excludes --gait and --duration");
  if (plan_run && scenario_file.empty()) return fail("--plan needs --scenario");
  if (!plan_run && gait_text.empty()) return fail("--gait F,DY (or --plan FILE) is required");
  if (!plan_run && !(duration > 0.0)) return fail("--duration S (> 0) is required");
  Status s = llama_bullet_sim::parseControllerType(controller, &options.controller.type);
  if (!s.ok()) return fail(s.error);
  s = llama_bullet_sim::loadTableOneParams(&options.config);
  if (!s.ok()) return fail(s.error);
  llama_bullet_sim::Scenario scenario;
  if (!scenario_file.empty()) {
    s = llama_world::loadScenario(scenario_file, &scenario);
    if (!s.ok()) return fail(s.error);
    options.config.scenario = scenario;
  }
  llama_bullet_sim::PlanFile plan_file;
  std::unique_ptr<llama_bullet_sim::PlanFollower> follower;
  if (plan_run) {
    if (tracker.empty()) tracker = "sbmpc";
    s = llama_world::readPlanFile(plan, &plan_file);
    if (!s.ok()) return fail(s.error);
    if (!plan_file.found()) return fail(plan + ": the plan has no path (status " + plan_file.status + ")");
    s = makeFollower(tracker, &follower);
    if (!s.ok()) return fail(s.error);
    s = follower->initialize(plan_file, scenario, follower_options);
    if (!s.ok()) return fail(tracker + ": " + s.error);
  } else {
    s = parseGait(gait_text, &options.gait);
    if (!s.ok()) return fail(s.error);
    options.duration = duration;
  }

  rosbag::Bag bag;
  if (!record.empty()) {
    try {
      bag.open(record, rosbag::bagmode::Write);
    } catch (const rosbag::BagException& e) {
      return fail(record + ": " + e.what());
    }
  }
  std::string bag_error;
  auto on_stride = [&](const llama_bullet_sim::StrideRecord& r) {
    if (!bag.isOpen() || !bag_error.empty()) return;
    try {
      const llama_msgs::StrideReport msg = llama_world::toMsg(r);
      bag.write("/llama/stride", msg.header.stamp, msg);
    } catch (const rosbag::BagException& e) {
      bag_error = e.what();
    }
  };
  llama_bullet_sim::RunSummary summary;
  llama_bullet_sim::PlanRunReport report;
  std::string warning;
  if (plan_run) {
    llama_bullet_sim::PlanRunOptions run;
    run.config = options.config;
    run.controller = options.controller;
    s = llama_bullet_sim::runPlan(run, plan_file, follower.get(), on_stride, &summary, &report);
  } else {
    s = llama_bullet_sim::runGait(options, on_stride, &summary, &warning);
  }
  if (bag.isOpen()) bag.close();
  if (!s.ok()) return fail(s.error);
  if (!bag_error.empty()) return fail(record + ": " + bag_error);
  if (!warning.empty()) std::cerr << "llama_sim_run: gait clamped: " << warning << "\n";

  nlohmann::json out = toJson(summary);
  if (plan_run) addPlanRun(plan_file, tracker, report, &out);
  if (json) {
    std::cout << out.dump(2) << "\n";
  } else {
    for (const auto& [key, value] : out.items()) std::cout << key << ": " << value << "\n";
  }
  return 0;
}
