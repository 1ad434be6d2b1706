// llama_sim_run: headless batch runs over the simulator core (DESIGN.md
// "Command-line tools"). Needs no roscore; --record writes a rosbag directly.
#include <rosbag/bag.h>
#include <rosbag/exceptions.h>

#include <CLI/CLI.hpp>
#include <iostream>
#include <nlohmann/json.hpp>
#include <sstream>

#include "llama_bullet_sim/ros/conversions.h"
#include "llama_bullet_sim/run.h"

namespace {

using llama_bullet_sim::Status;

int fail(const std::string& message) {
  std::cerr << "llama_sim_run: " << message << "\n";
  return 2;
}

Status parseGait(const std::string& text, llama_bullet_sim::StrideCommand* gait) {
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
  app.add_option("--plan", plan, "not supported yet");
  app.add_option("--tracker", tracker, "not supported yet");
  try {
    app.parse(argc, argv);
  } catch (const CLI::CallForHelp& e) {
    return app.exit(e);
  } catch (const CLI::ParseError& e) {
    return fail(e.what());
  }
  if (!plan.empty() || !tracker.empty()) {
    return fail("--plan/--tracker are not supported yet (plan execution comes with the tracker); use --gait F,DY --duration S");
  }
  if (gait_text.empty()) return fail("--gait F,DY is required");
  if (!(duration > 0.0)) return fail("--duration S (> 0) is required");
  Status s = parseGait(gait_text, &options.gait);
  if (!s.ok()) return fail(s.error);
  s = llama_bullet_sim::parseControllerType(controller, &options.controller.type);
  if (!s.ok()) return fail(s.error);
  options.duration = duration;
  s = llama_bullet_sim::loadTableOneParams(&options.config);
  if (!s.ok()) return fail(s.error);
  if (!scenario_file.empty()) {
    llama_bullet_sim::Scenario scenario;
    s = llama_bullet_sim::loadScenario(scenario_file, &scenario);
    if (!s.ok()) return fail(s.error);
    options.config.scenario = scenario;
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
      const llama_msgs::StrideReport msg = llama_bullet_sim::toStrideReport(r);
      bag.write("/llama/stride", msg.header.stamp, msg);
    } catch (const rosbag::BagException& e) {
      bag_error = e.what();
    }
  };
  llama_bullet_sim::RunSummary summary;
  std::string warning;
  s = llama_bullet_sim::runGait(options, on_stride, &summary, &warning);
  if (bag.isOpen()) bag.close();
  if (!s.ok()) return fail(s.error);
  if (!bag_error.empty()) return fail(record + ": " + bag_error);
  if (!warning.empty()) std::cerr << "llama_sim_run: gait clamped: " << warning << "\n";

  const nlohmann::json out = toJson(summary);
  if (json) {
    std::cout << out.dump(2) << "\n";
  } else {
    for (const auto& [key, value] : out.items()) std::cout << key << ": " << value << "\n";
  }
  return 0;
}
