#include "llama_world/gait_command.h"

namespace llama_world {

const char* gaitName(Gait gait) {
  switch (gait) {
    case Gait::kTrot:
      return "trot";
    case Gait::kTurn:
      return "turn";
    case Gait::kSidestep:
      return "sidestep";
  }
  return "unknown";
}

const char* gaitParameterName(Gait gait) {
  switch (gait) {
    case Gait::kTurn:
      return "yaw";
    case Gait::kSidestep:
      return "lateral";
    case Gait::kTrot:
      break;
  }
  return "dy";
}

const char* strayParameter(const GaitCommand& command) {
  if (command.gait != Gait::kTrot && command.dy != 0.0) return "dy";
  if (command.gait != Gait::kTurn && command.yaw != 0.0) return "yaw";
  if (command.gait != Gait::kSidestep && command.lateral != 0.0) return "lateral";
  return nullptr;
}

bool parseGait(const std::string& name, Gait* gait) {
  for (int i = 0; i < kNumGaits; ++i) {
    if (name == gaitName(static_cast<Gait>(i))) {
      *gait = static_cast<Gait>(i);
      return true;
    }
  }
  return false;
}

}  // namespace llama_world
