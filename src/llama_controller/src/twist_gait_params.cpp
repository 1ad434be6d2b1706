#include <cmath>
#include <string>

#include "llama_controller/twist_gait.h"
#include "llama_description/yaml_reader.h"

namespace llama_controller {
namespace {

struct TwistGaitKey {
  const char* key;
  double TwistGaitParams::*member;
  bool positive;  //!< a gain (> 0) rather than a dead band (>= 0)
};

// In config/teleop.yaml's order.
constexpr TwistGaitKey kKeys[] = {
    {"trot_speed_per_hz", &TwistGaitParams::trot_speed_per_hz, true},
    {"trot_yaw_per_dy", &TwistGaitParams::trot_yaw_per_dy, true},
    {"turn_yaw_rate_gain", &TwistGaitParams::turn_yaw_rate_gain, true},
    {"sidestep_speed_gain", &TwistGaitParams::sidestep_speed_gain, true},
    {"dead_band_speed", &TwistGaitParams::dead_band_speed, false},
    {"dead_band_yaw_rate", &TwistGaitParams::dead_band_yaw_rate, false},
    {"yaw_rate_weight", &TwistGaitParams::yaw_rate_weight, true},
};

}  // namespace

Status TwistGaitParams::validate() const {
  for (const TwistGaitKey& k : kKeys) {
    const double value = this->*k.member;
    if (!std::isfinite(value)) return Status::failure(std::string(k.key) + " must be a finite number");
    if (k.positive && !(value > 0.0)) return Status::failure(std::string(k.key) + " must be > 0");
    if (!k.positive && value < 0.0) return Status::failure(std::string(k.key) + " must be >= 0");
  }
  return Status::success();
}

Status loadTwistGaitParams(const std::string& yaml_file, TwistGaitParams* params) {
  llama_description::YamlReader r;
  LLAMA_RETURN_IF_ERROR(llama_description::YamlReader::open(yaml_file, &r, "a map of teleop coefficients"));
  TwistGaitParams p;
  for (const TwistGaitKey& k : kKeys) LLAMA_RETURN_IF_ERROR(r.required(k.key, &(p.*k.member)));
  LLAMA_RETURN_IF_ERROR(r.finish());
  const Status s = p.validate();
  if (!s.ok()) return r.fail(s.error);
  *params = p;
  return Status::success();
}

std::string defaultTeleopFile() { return std::string(LLAMA_CONTROLLER_SHARE_DIR) + "/config/teleop.yaml"; }

}  // namespace llama_controller
