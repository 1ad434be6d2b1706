#include "llama_description/params.h"

#include <cmath>
#include <sstream>

#include "llama_description/yaml_reader.h"

namespace llama_description {
namespace {

constexpr double kRpmToRadPerSec = 2.0 * M_PI / 60.0;

Status positive(const char* key, double value) {
  if (!std::isfinite(value)) return Status::failure(std::string(key) + " is not a finite number");
  if (value <= 0.0) {
    std::ostringstream os;
    os << key << " must be positive, got " << value;
    return Status::failure(os.str());
  }
  return Status::success();
}

Status nonNegative(const char* key, double value) {
  if (!std::isfinite(value)) return Status::failure(std::string(key) + " is not a finite number");
  if (value < 0.0) {
    std::ostringstream os;
    os << key << " must not be negative, got " << value;
    return Status::failure(os.str());
  }
  return Status::success();
}

}  // namespace

double MotorParams::noLoadSpeed() const { return no_load_speed_rpm * kRpmToRadPerSec; }
double MotorParams::jointEffortLimit() const { return gear_ratio * stall_torque; }
double MotorParams::jointVelocityLimit() const { return noLoadSpeed() / gear_ratio; }

Status MotorParams::validate() const {
  for (const auto& [key, value] : {std::pair<const char*, double>{"stall_torque", stall_torque},
                                   {"no_load_speed_rpm", no_load_speed_rpm},
                                   {"gear_ratio", gear_ratio},
                                   {"torque_constant", torque_constant}}) {
    Status s = positive(key, value);
    if (!s.ok()) return s;
  }
  // Zero resistance is an ideal motor; negative resistance would create energy.
  return nonNegative("winding_resistance", winding_resistance);
}

Status ContactParams::validate() const {
  for (const auto& [key, value] :
       {std::pair<const char*, double>{"stiffness", stiffness}, {"stick_velocity", stick_velocity}}) {
    Status s = positive(key, value);
    if (!s.ok()) return s;
  }
  for (const auto& [key, value] : {std::pair<const char*, double>{"damping", damping},
                                   {"static_friction", static_friction},
                                   {"kinetic_friction", kinetic_friction}}) {
    Status s = nonNegative(key, value);
    if (!s.ok()) return s;
  }
  if (kinetic_friction > static_friction) {
    return Status::failure("kinetic_friction must not exceed static_friction");
  }
  return Status::success();
}

Status loadMotorParams(const std::string& yaml_file, MotorParams* params) {
  YamlReader r;
  LLAMA_RETURN_IF_ERROR(YamlReader::open(yaml_file, &r));
  MotorParams p;
  LLAMA_RETURN_IF_ERROR(r.required("stall_torque", &p.stall_torque));
  LLAMA_RETURN_IF_ERROR(r.required("no_load_speed_rpm", &p.no_load_speed_rpm));
  LLAMA_RETURN_IF_ERROR(r.required("gear_ratio", &p.gear_ratio));
  LLAMA_RETURN_IF_ERROR(r.required("torque_constant", &p.torque_constant));
  LLAMA_RETURN_IF_ERROR(r.required("winding_resistance", &p.winding_resistance));
  LLAMA_RETURN_IF_ERROR(r.required("regeneration", &p.regeneration));
  LLAMA_RETURN_IF_ERROR(r.finish());
  const Status s = p.validate();
  if (!s.ok()) return Status::failure(yaml_file + ": " + s.error);
  *params = p;
  return s;
}

Status loadContactParams(const std::string& yaml_file, ContactParams* params) {
  YamlReader r;
  LLAMA_RETURN_IF_ERROR(YamlReader::open(yaml_file, &r));
  ContactParams p;
  LLAMA_RETURN_IF_ERROR(r.required("stiffness", &p.stiffness));
  LLAMA_RETURN_IF_ERROR(r.required("damping", &p.damping));
  LLAMA_RETURN_IF_ERROR(r.required("static_friction", &p.static_friction));
  LLAMA_RETURN_IF_ERROR(r.required("kinetic_friction", &p.kinetic_friction));
  LLAMA_RETURN_IF_ERROR(r.required("stick_velocity", &p.stick_velocity));
  LLAMA_RETURN_IF_ERROR(r.finish());
  const Status s = p.validate();
  if (!s.ok()) return Status::failure(yaml_file + ": " + s.error);
  *params = p;
  return s;
}

}  // namespace llama_description
