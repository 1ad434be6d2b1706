#include "llama_bullet_sim/controller_factory.h"

#include <stdexcept>

#include "llama_bullet_sim/start_stop_controller.h"
#include "llama_controller/trot_controller.h"

namespace llama_bullet_sim {

Status parseControllerType(const std::string& name, ControllerType* type) {
  if (name == "trot") {
    *type = ControllerType::kTrot;
  } else if (name == "stand") {
    *type = ControllerType::kStand;
  } else {
    return Status::failure("unknown controller '" + name + "' (trot or stand)");
  }
  return Status::success();
}

Status makeController(const llama_description::RobotDescription& description, const ControllerChoice& choice,
                      double stand_leg_length, std::unique_ptr<Controller>* controller, JointVector* initial_pose) {
  if (choice.type == ControllerType::kStand) {
    const JointVector pose = llama_description::standingPose(description, stand_leg_length);
    *controller =
        std::make_unique<llama_controller::StandController>(pose, llama_controller::StandController::Params());
    *initial_pose = pose;
    return Status::success();
  }
  llama_controller::GaitParams gait;
  Status s = llama_controller::loadGaitParams(choice.gait_file, &gait);
  if (!s.ok()) return s;
  s = llama_controller::TrotController::checkWorkspace(description, gait);
  if (!s.ok()) return Status::failure(choice.gait_file + ": " + s.error);
  try {
    if (choice.start_stop) {
      auto gate = std::make_unique<StartStopController>(description, gait, !choice.wait_for_command);
      *initial_pose = gate->standingPose();
      *controller = std::move(gate);
      return Status::success();
    }
    auto trot = std::make_unique<llama_controller::TrotController>(description, gait);
    *initial_pose = trot->standingJointAngles();
    *controller = std::move(trot);
  } catch (const std::invalid_argument& e) {
    return Status::failure(choice.gait_file + ": " + e.what());
  }
  return Status::success();
}

Status createSimulation(SimConfig config, const ControllerChoice& choice, std::unique_ptr<Simulator>* sim) {
  llama_description::RobotDescription description;
  Status s = llama_description::loadRobotDescription(config.urdf_file, &description);
  if (!s.ok()) return s;
  std::unique_ptr<Controller> controller;
  JointVector pose;
  s = makeController(description, choice, config.stand_leg_length, &controller, &pose);
  if (!s.ok()) return s;
  config.initial_joint_positions = pose;
  std::unique_ptr<Simulator> out;
  s = Simulator::create(config, &out);
  if (!s.ok()) return s;
  out->setController(std::move(controller));
  *sim = std::move(out);
  return Status::success();
}

}  // namespace llama_bullet_sim
