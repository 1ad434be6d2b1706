#include "llama_bullet_sim/start_stop_controller.h"

#include <stdexcept>

namespace llama_bullet_sim {
namespace {

const llama_controller::GaitParams& validated(const llama_controller::GaitParams& gait) {
  const Status s = gait.validate();
  if (!s.ok()) throw std::invalid_argument("StartStopController: " + s.error);
  return gait;
}

// The trot's own start-up pose, so that standing and the start-up hold the same joint angles.
JointVector trotStandingPose(const llama_description::RobotDescription& description,
                             const llama_controller::GaitParams& gait) {
  return llama_controller::TrotController(description, gait).standingJointAngles();
}

}  // namespace

StartStopController::StartStopController(const llama_description::RobotDescription& description,
                                         const llama_controller::GaitParams& gait, bool start_trotting)
    : description_(description),
      gait_(validated(gait)),
      stand_(trotStandingPose(description, gait), llama_controller::StandController::Params()),
      start_trotting_(start_trotting) {}

void StartStopController::reset(const RobotState& state) {
  last_state_ = state;
  trot_.reset();
  queued_ = false;
  stop_ = Stop::kNone;
  if (start_trotting_) {
    trot_ = std::make_unique<llama_controller::TrotController>(description_, gait_);
    trot_->reset(state);
    started_by_command_ = false;
  }
}

JointVector StartStopController::update(const RobotState& state, double dt) {
  last_state_ = state;
  if (!trot_) return stand_.update(state, dt);
  JointVector torques = trot_->update(state, dt);
  const int index = trot_->strideIndex();
  if (queued_ && !trot_->inStartup()) {
    trot_->setCommand(second_);  // stride 1 has begun: this one is for stride 2
    queued_ = false;
  }
  if (stop_ == Stop::kSlowing && index != stop_index_) {
    stop_ = Stop::kLastStride;
    stop_index_ = index;
  } else if (stop_ == Stop::kNow || (stop_ == Stop::kLastStride && index != stop_index_)) {
    trot_.reset();
    stop_ = Stop::kNone;
    return stand_.update(state, dt);
  }
  return torques;
}

void StartStopController::setCommand(const GaitCommand& command) {
  stop_ = Stop::kNone;
  if (trot_) {
    if (queued_ || (started_by_command_ && trot_->inStartup())) {
      // Started by a command: stride 1 is that command's, so this one waits for stride 2.
      second_ = command;
      queued_ = true;
    } else {
      trot_->setCommand(command);
    }
    return;
  }
  // Reset now, at the last state seen, so that the start-up begins with this command.
  trot_ = std::make_unique<llama_controller::TrotController>(description_, gait_,
                                                             llama_controller::clampToDomain(command, nullptr));
  trot_->reset(last_state_);
  started_by_command_ = true;
}

void StartStopController::requestStand() {
  if (!trot_ || stop_ != Stop::kNone) return;
  queued_ = false;
  if (trot_->inStartup()) {
    stop_ = Stop::kNow;
    return;
  }
  trot_->setCommand({llama_controller::kControlDomain.frequency.min, 0.0});
  stop_ = Stop::kSlowing;
  stop_index_ = trot_->strideIndex();
}

GaitCommand StartStopController::activeCommand() const { return trot_ ? trot_->activeCommand() : kStandCommand; }

int StartStopController::strideIndex() const { return trot_ ? trot_->strideIndex() : 0; }

bool StartStopController::inStartup() const { return !trot_ || trot_->inStartup(); }

Status applyNavigationCommand(Simulator* sim, const GaitCommand& command, std::string* warning) {
  if (warning) warning->clear();
  if (!isStandCommand(command)) {
    sim->setCommand(command, warning);
    return Status::success();
  }
  auto* gate = dynamic_cast<StartStopController*>(sim->controller());
  if (!gate) return Status::failure("a stand command (f = 0) needs the start/stop trot controller");
  gate->requestStand();
  return Status::success();
}

}  // namespace llama_bullet_sim
