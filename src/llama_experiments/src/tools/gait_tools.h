// Shared parts of the gait tools (gait_eval, gait_sweep, gait_optimize): the
// options every one of them takes and the JSON form of the metrics.
#pragma once

#include <CLI/CLI.hpp>
#include <cmath>
#include <iostream>
#include <nlohmann/json.hpp>
#include <string>

#include "llama_experiments/gait_experiment.h"

namespace llama_experiments {
namespace tools {

/// Options of every gait tool.
struct CommonOptions {
  std::string urdf;       //!< empty: the installed URDF
  std::string gait_file;  //!< empty: the installed config/gait.yaml
  double duration = 30.0;
  double start_yaw = 0.0;  //!< heading of the start pose [rad]

  void add(CLI::App* app, double default_duration) {
    duration = default_duration;
    app->add_option("--urdf", urdf, "robot model (default: the installed llama.urdf)");
    app->add_option("--gait-file", gait_file, "gait parameters (default: the installed Table II gait.yaml)");
    app->add_option("--duration", duration, "simulated seconds per run, start-up included")->capture_default_str();
    app->add_option("--start-yaw", start_yaw,
                    "heading of the start pose [rad] (the physics does not care; the rounding does)")
        ->capture_default_str();
  }

  /// An experiment on open ground with Table I, this URDF and gait file.
  Status experiment(GaitExperiment* e) const {
    Status s = loadTableOneParams(&e->sim);
    if (!s.ok()) return s;
    if (!urdf.empty()) e->sim.urdf_file = urdf;
    e->controller.type = ControllerType::kTrot;
    if (!gait_file.empty()) e->controller.gait_file = gait_file;
    e->duration = duration;
    e->sim.start.yaw = start_yaw;
    return Status::success();
  }
};

inline nlohmann::json number(double v) { return std::isfinite(v) ? nlohmann::json(v) : nlohmann::json(nullptr); }

inline nlohmann::json toJson(const GaitMetrics& m) {
  return {{"fell", m.fell},
          {"fall_time_s", m.fall_time},
          {"fall_reason", m.fall_reason},
          {"window_reached", m.window_reached},
          {"window_start_s", m.window_start},
          {"window_end_s", m.window_end},
          {"strides", m.strides},
          {"f", m.command.f},
          {"dy", m.command.dy},
          {"gait", llama_world::gaitName(m.command.gait)},
          {"yaw", m.command.yaw},
          {"lateral", m.command.lateral},
          {"forward_speed_mps", m.forward_speed},
          {"lateral_speed_mps", m.lateral_speed},
          {"yaw_rate_radps", m.yaw_rate},
          {"power_W", m.power},
          {"energy_J", m.energy},
          {"cost_of_transport", number(m.cost_of_transport)},
          {"distance_m", m.distance},
          {"forward_distance_m", m.forward_distance},
          {"lateral_drift_m", m.lateral_drift},
          {"max_displacement_m", m.max_displacement},
          {"max_yaw_deviation_rad", m.max_yaw_deviation},
          {"max_tilt_rad", m.max_tilt},
          {"sim_time_s", m.sim_time},
          {"wall_time_s", m.wall_time}};
}

/// @p out as indented JSON or as one "key: value" line per field.
inline void print(const nlohmann::json& out, bool as_json) {
  if (as_json) {
    std::cout << out.dump(2) << "\n";
  } else {
    for (const auto& [key, value] : out.items()) std::cout << key << ": " << value << "\n";
  }
}

/// One line on stderr, exit code 2.
inline int fail(const std::string& tool, const std::string& message) {
  std::cerr << tool << ": " << message << "\n";
  return 2;
}

/// Parses the command line: -1 to go on, otherwise the exit code (help: 0, error: 2).
inline int parse(CLI::App* app, int argc, char** argv, const std::string& tool) {
  try {
    app->parse(argc, argv);
  } catch (const CLI::CallForHelp& e) {
    return app->exit(e);
  } catch (const CLI::ParseError& e) {
    return fail(tool, e.what());
  }
  return -1;
}

}  // namespace tools
}  // namespace llama_experiments
