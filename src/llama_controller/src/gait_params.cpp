#include "llama_controller/gait_params.h"

#include <charconv>
#include <cmath>
#include <fstream>
#include <sstream>

#include "llama_description/yaml_reader.h"

#ifndef LLAMA_CONTROLLER_SHARE_DIR
#error "LLAMA_CONTROLLER_SHARE_DIR must be defined by the build"
#endif

namespace llama_controller {
namespace {

using llama_description::YamlReader;

std::string describe(const Bounds& b) {
  std::ostringstream os;
  os << "[" << b.min << ", " << b.max << "]";
  return os.str();
}

Status checkValue(const char* key, double value, const Bounds& bounds) {
  if (!std::isfinite(value)) return Status::failure(std::string(key) + " is not a finite number");
  if (!bounds.contains(value)) {
    std::ostringstream os;
    os << key << " = " << value << " outside its bounds " << describe(bounds);
    return Status::failure(os.str());
  }
  return Status::success();
}

double clampReport(const char* key, double value, const Bounds& bounds, double fallback, std::string* report) {
  double result = value;
  if (std::isnan(value)) {
    result = fallback;
  } else if (value < bounds.min) {
    result = bounds.min;
  } else if (value > bounds.max) {
    result = bounds.max;
  }
  if (result != value || std::isnan(value)) {
    std::ostringstream os;
    os << (report->empty() ? "" : "; ") << key << " " << value << " outside the control domain " << describe(bounds)
       << ", using " << result;
    *report += os.str();
  }
  return result;
}

/// Reads `{value, min, max}` of one key; all three sub-keys, nothing else.
Status readEntry(YamlReader& r, const std::string& key, double* value, Bounds* bounds) {
  if (!r.node(key).IsMap()) return r.fail(key + ": expected {value: V, min: A, max: B}");
  YamlReader entry;
  bool present;
  LLAMA_RETURN_IF_ERROR(r.child(key, &entry, &present));
  LLAMA_RETURN_IF_ERROR(entry.required("value", value));
  LLAMA_RETURN_IF_ERROR(entry.required("min", &bounds->min));
  LLAMA_RETURN_IF_ERROR(entry.required("max", &bounds->max));
  return entry.finish();
}

}  // namespace

const std::array<GaitParamInfo, kNumGaitParams>& gaitParamTable() {
  static const std::array<GaitParamInfo, kNumGaitParams> kTable = {{
      {"stroke_length", &GaitParams::stroke_length, {0.05, 0.25}, true},
      {"nominal_leg_length", &GaitParams::nominal_leg_length, {0.25, 0.45}, true},
      {"flight_offset", &GaitParams::flight_offset, {0.0, 0.3}, true},
      {"frequency", &GaitParams::frequency, {1.0, 10.0}, true},
      {"duty_cycle", &GaitParams::duty_cycle, {0.30, 0.70}, true},
      {"k_r", &GaitParams::k_r, {10000.0, 20000.0}, true},
      {"k_phi", &GaitParams::k_phi, {100.0, 1000.0}, true},
      {"k_psi", &GaitParams::k_psi, {100.0, 1000.0}, true},
      {"b_r", &GaitParams::b_r, {500.0, 1000.0}, true},
      {"b_phi", &GaitParams::b_phi, {1.0, 50.0}, true},
      {"b_psi", &GaitParams::b_psi, {1.0, 50.0}, true},
      {"dy", &GaitParams::dy, kControlDomain.dy, false},
      {"startup_duration", &GaitParams::startup_duration, {0.0, 10.0}, false},
      {"lateral_velocity_gain", &GaitParams::lateral_velocity_gain, {0.0, 0.5}, false},
      {"attitude_gain", &GaitParams::attitude_gain, {0.0, 1.0}, false},
      {"attitude_damping", &GaitParams::attitude_damping, {0.0, 0.1}, false},
      {"inner_stroke_gain", &GaitParams::inner_stroke_gain, {0.0, 1.0}, false},
  }};
  return kTable;
}

Status GaitParams::validate() const {
  for (const GaitParamInfo& info : gaitParamTable()) {
    Status s = checkValue(info.key, this->*info.member, info.bounds);
    if (!s.ok()) return s;
  }
  return Status::success();
}

VirtualGains GaitParams::gains() const {
  VirtualGains g;
  g.stiffness = VirtualVector(k_r, k_phi, k_psi);
  g.damping = VirtualVector(b_r, b_phi, b_psi);
  return g;
}

TrajectoryShape GaitParams::shape() const { return {stroke_length, nominal_leg_length, flight_offset, duty_cycle}; }

GaitParameter gaitParameter(Gait gait) {
  const char* key = llama_world::gaitParameterName(gait);
  switch (gait) {
    case Gait::kTurn:
      return {key, &GaitCommand::yaw, kControlDomain.yaw};
    case Gait::kSidestep:
      return {key, &GaitCommand::lateral, kControlDomain.lateral};
    case Gait::kTrot:
      break;
  }
  return {key, &GaitCommand::dy, kControlDomain.dy};
}

Status checkInDomain(const GaitCommand& command) {
  if (!isGait(command.gait)) {
    return Status::failure("command gait " + std::to_string(static_cast<int>(command.gait)) + " is not a gait");
  }
  Status s = checkValue("f", command.f, kControlDomain.frequency);
  if (!s.ok()) return Status::failure("command " + s.error);
  const GaitParameter p = gaitParameter(command.gait);
  s = checkValue(p.key, command.parameter(), p.bounds);
  if (!s.ok()) return Status::failure("command " + s.error);
  if (const char* stray = llama_world::strayParameter(command)) {
    return Status::failure(std::string("command ") + stray + " is not a parameter of the " +
                           llama_world::gaitName(command.gait));
  }
  return Status::success();
}

GaitCommand clampToDomain(const GaitCommand& command, std::string* warning) {
  const GaitCommand fallback;
  std::string report;
  GaitCommand result;
  result.gait = command.gait;
  if (!isGait(command.gait)) {
    report = "gait " + std::to_string(static_cast<int>(command.gait)) + " is not a gait, using the trot";
    result.gait = Gait::kTrot;
  }
  result.f = clampReport("f", command.f, kControlDomain.frequency, fallback.f, &report);
  for (int i = 0; i < llama_world::kNumGaits; ++i) {
    const GaitParameter p = gaitParameter(static_cast<Gait>(i));
    const double value = command.*p.member;
    if (static_cast<Gait>(i) == result.gait) {
      result.*p.member = clampReport(p.key, value, p.bounds, 0.0, &report);
    } else if (value != 0.0) {
      report += (report.empty() ? "" : "; ") + std::string(p.key) + " is not a parameter of the " +
                llama_world::gaitName(result.gait) + ", using 0";
    }
  }
  if (warning) *warning = report.empty() ? report : "command clamped: " + report;
  return result;
}

Status loadGaitParams(const std::string& yaml_file, GaitParams* params) {
  GaitBounds bounds;
  return loadGaitParams(yaml_file, params, &bounds);
}

Status loadGaitParams(const std::string& yaml_file, GaitParams* params, GaitBounds* bounds) {
  YamlReader r;
  LLAMA_RETURN_IF_ERROR(YamlReader::open(yaml_file, &r, "a map of gait parameters"));
  GaitParams p;
  GaitBounds b;
  for (int i = 0; i < kNumGaitParams; ++i) {
    const GaitParamInfo& info = gaitParamTable()[i];
    if (!r.has(info.key)) return r.fail(std::string("missing key '") + info.key + "'");
    LLAMA_RETURN_IF_ERROR(readEntry(r, info.key, &(p.*info.member), &b[i]));
    if (b[i].min > b[i].max) {
      return Status::failure(yaml_file + ": " + info.key + " has min > max " + describe(b[i]));
    }
    if (!info.bounds.contains(b[i].min) || !info.bounds.contains(b[i].max)) {
      return Status::failure(yaml_file + ": " + info.key + " bounds " + describe(b[i]) + " exceed the allowed " +
                             describe(info.bounds));
    }
    const Status s = checkValue(info.key, p.*info.member, b[i]);
    if (!s.ok()) return Status::failure(yaml_file + ": " + s.error);
  }
  LLAMA_RETURN_IF_ERROR(r.finish());
  *params = p;
  *bounds = b;
  return Status::success();
}

GaitBounds defaultGaitBounds() {
  GaitBounds b;
  for (int i = 0; i < kNumGaitParams; ++i) b[i] = gaitParamTable()[i].bounds;
  return b;
}

Status saveGaitParams(const std::string& yaml_file, const GaitParams& params, const GaitBounds& bounds,
                      const std::string& header) {
  // Shortest text that reads back as the same double (0.05, not 0.050000000000000003).
  auto number = [](double v) {
    char buffer[32];
    const auto end = std::to_chars(buffer, buffer + sizeof(buffer), v).ptr;
    return std::string(buffer, end);
  };
  std::ostringstream out;
  std::istringstream lines(header);
  for (std::string line; std::getline(lines, line);) out << "# " << line << "\n";
  for (int i = 0; i < kNumGaitParams; ++i) {
    const GaitParamInfo& info = gaitParamTable()[i];
    const double value = params.*info.member;
    Status s = checkValue(info.key, value, bounds[i]);
    if (!s.ok()) return Status::failure(yaml_file + ": " + s.error);
    out << info.key << ": {value: " << number(value) << ", min: " << number(bounds[i].min)
        << ", max: " << number(bounds[i].max) << "}\n";
  }
  std::ofstream file(yaml_file);
  if (!(file << out.str())) return Status::failure(yaml_file + ": cannot write the file");
  return Status::success();
}

std::string defaultGaitFile() { return std::string(LLAMA_CONTROLLER_SHARE_DIR) + "/config/gait.yaml"; }

}  // namespace llama_controller
