#include "llama_description/params.h"

#include <yaml-cpp/yaml.h>

#include <cmath>
#include <functional>
#include <map>
#include <sstream>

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

/// Reads a flat YAML map whose keys must all be known and all be present.
using Setter = std::function<Status(const YAML::Node&)>;

Status readMap(const std::string& file, const std::map<std::string, Setter>& setters) {
  YAML::Node root;
  try {
    root = YAML::LoadFile(file);
  } catch (const YAML::Exception& e) {
    return Status::failure(file + ": " + e.what());
  }
  if (!root.IsMap()) return Status::failure(file + ": expected a map of parameters");
  for (const auto& entry : root) {
    const std::string key = entry.first.as<std::string>();
    if (!setters.count(key)) return Status::failure(file + ": unknown key '" + key + "'");
  }
  for (const auto& [key, set] : setters) {
    if (!root[key]) return Status::failure(file + ": missing key '" + key + "'");
    try {
      Status s = set(root[key]);
      if (!s.ok()) return Status::failure(file + ": " + s.error);
    } catch (const YAML::Exception&) {
      return Status::failure(file + ": key '" + key + "' has a value of the wrong type");
    }
  }
  return Status::success();
}

Setter number(double* out) {
  return [out](const YAML::Node& n) {
    *out = n.as<double>();
    return Status::success();
  };
}

}  // namespace

double MotorParams::noLoadSpeed() const { return no_load_speed_rpm * kRpmToRadPerSec; }
double MotorParams::jointEffortLimit() const { return gear_ratio * stall_torque; }
double MotorParams::jointVelocityLimit() const { return noLoadSpeed() / gear_ratio; }

Status MotorParams::validate() const {
  for (const auto& [key, value] :
       {std::pair<const char*, double>{"stall_torque", stall_torque},
        {"no_load_speed_rpm", no_load_speed_rpm}, {"gear_ratio", gear_ratio},
        {"torque_constant", torque_constant}}) {
    Status s = positive(key, value);
    if (!s.ok()) return s;
  }
  // Zero resistance is an ideal motor; negative resistance would create energy.
  return nonNegative("winding_resistance", winding_resistance);
}

Status ContactParams::validate() const {
  for (const auto& [key, value] : {std::pair<const char*, double>{"stiffness", stiffness},
                                   {"stick_velocity", stick_velocity}}) {
    Status s = positive(key, value);
    if (!s.ok()) return s;
  }
  for (const auto& [key, value] :
       {std::pair<const char*, double>{"damping", damping}, {"static_friction", static_friction},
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
  MotorParams p;
  Status s = readMap(yaml_file, {{"stall_torque", number(&p.stall_torque)},
                                 {"no_load_speed_rpm", number(&p.no_load_speed_rpm)},
                                 {"gear_ratio", number(&p.gear_ratio)},
                                 {"torque_constant", number(&p.torque_constant)},
                                 {"winding_resistance", number(&p.winding_resistance)},
                                 {"regeneration", [&p](const YAML::Node& n) {
                                    p.regeneration = n.as<bool>();
                                    return Status::success();
                                  }}});
  if (!s.ok()) return s;
  s = p.validate();
  if (!s.ok()) return Status::failure(yaml_file + ": " + s.error);
  *params = p;
  return s;
}

Status loadContactParams(const std::string& yaml_file, ContactParams* params) {
  ContactParams p;
  Status s = readMap(yaml_file, {{"stiffness", number(&p.stiffness)},
                                 {"damping", number(&p.damping)},
                                 {"static_friction", number(&p.static_friction)},
                                 {"kinetic_friction", number(&p.kinetic_friction)},
                                 {"stick_velocity", number(&p.stick_velocity)}});
  if (!s.ok()) return s;
  s = p.validate();
  if (!s.ok()) return Status::failure(yaml_file + ": " + s.error);
  *params = p;
  return s;
}

}  // namespace llama_description
