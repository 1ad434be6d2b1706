// gait_check [--gait-file FILE] [--urdf FILE] [--f HZ] [--gait G] [--dy D | --yaw RAD | --lateral M] [--json]
// Workspace and joint-speed demand of a gait (see gait_analysis.h).
#include <CLI/CLI.hpp>
#include <iostream>
#include <nlohmann/json.hpp>

#include "llama_controller/gait_analysis.h"

int main(int argc, char** argv) {
  CLI::App app{"Workspace and joint-speed demand of a gait"};
  std::string gait_file = llama_controller::defaultGaitFile();
  std::string urdf_file = llama_description::defaultUrdfFile();
  double f = -1.0, dy = 0.0, yaw = 0.0, lateral = 0.0;
  std::string gait_name = "trot";
  bool json = false;
  app.add_option("--gait-file", gait_file, "gait YAML (default: installed config/gait.yaml)");
  app.add_option("--urdf", urdf_file, "robot URDF (default: installed llama.urdf)");
  app.add_option("--f", f, "stride frequency [Hz] (default: the file's frequency)");
  app.add_option("--gait", gait_name, "trot, turn or sidestep")->capture_default_str();
  app.add_option("--dy", dy, "trot: turn gain DY [-] (lateral toe displacement per unit of stroke)");
  app.add_option("--yaw", yaw, "turn: rotation each planted toe sweeps [rad]");
  app.add_option("--lateral", lateral, "sidestep: lateral sweep of every planted toe [m]");
  app.add_flag("--json", json, "print JSON on stdout");
  CLI11_PARSE(app, argc, argv);

  llama_controller::GaitParams params;
  llama_description::RobotDescription description;
  for (const auto& s : {llama_controller::loadGaitParams(gait_file, &params),
                        llama_description::loadRobotDescription(urdf_file, &description)}) {
    if (!s.ok()) {
      std::cerr << "gait_check: " << s.error << "\n";
      return 1;
    }
  }
  llama_world::Gait gait;
  if (!llama_world::parseGait(gait_name, &gait)) {
    std::cerr << "gait_check: --gait " << gait_name << " is not one of trot, turn, sidestep\n";
    return 1;
  }
  const llama_controller::GaitCommand command{f > 0.0 ? f : params.frequency, dy, gait, yaw, lateral};
  const auto a = llama_controller::analyseGait(description, params, command);
  nlohmann::json out = {
      {"f", command.f},
      {"gait", llama_world::gaitName(command.gait)},
      {"dy", command.dy},
      {"yaw", command.yaw},
      {"lateral", command.lateral},
      {"workspace_ok", a.workspace.ok()},
      {"workspace_error", a.workspace.error},
      {"min_leg_length_m", a.min_leg_length},
      {"max_leg_length_m", a.max_leg_length},
      {"min_u", a.min_u},
      {"max_u", a.max_u},
      {"stance_toe_speed_mps", a.stance_toe_speed},
      {"peak_joint_speed_radps", {a.peak_joint_speed(0), a.peak_joint_speed(1), a.peak_joint_speed(2)}},
      {"joint_velocity_limit_radps", a.joint_velocity_limit}};
  if (json) {
    std::cout << out.dump(2) << "\n";
  } else {
    for (const auto& [key, value] : out.items()) std::cout << key << ": " << value << "\n";
  }
  return a.workspace.ok() ? 0 : 2;
}
