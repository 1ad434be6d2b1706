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
