#pragma once

#include <memory>
#include <string>

#include "llama_bullet_sim/simulator.h"
#include "llama_controller/gait_params.h"

namespace llama_bullet_sim {

enum class ControllerType {
  kTrot,   //!< llama_controller::TrotController with a gait file (Table II by default)
  kStand,  //!< llama_controller::StandController at SimConfig::stand_leg_length
};

/// Which controller the simulator hosts.
struct ControllerChoice {
  ControllerType type = ControllerType::kTrot;
  std::string gait_file = llama_controller::defaultGaitFile();  //!< for kTrot
  /// kTrot: host the trot in a StartStopController (kStandCommand stands, start_stop_controller.h).
  bool start_stop = false;
  /// With start_stop: stand until the first command instead of trotting from the start.
  bool wait_for_command = false;
};

/// "trot" or "stand"; anything else is an error naming the value.
Status parseControllerType(const std::string& name, ControllerType* type);

/// The one place that turns a ControllerChoice into a controller (sim node,
/// llama_sim_run, the stride collector, the tracker). @p initial_pose receives
/// the joint angles the robot should start in for it.
Status makeController(const llama_description::RobotDescription& description, const ControllerChoice& choice,
                      double stand_leg_length, std::unique_ptr<Controller>* controller, JointVector* initial_pose);

/// Simulator::create() for @p config with the chosen controller hosted and the
/// robot starting in that controller's standing pose.
Status createSimulation(SimConfig config, const ControllerChoice& choice, std::unique_ptr<Simulator>* sim);

}  // namespace llama_bullet_sim
