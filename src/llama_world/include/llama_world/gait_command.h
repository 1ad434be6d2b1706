#pragma once

#include <cstdint>
#include <string>

namespace llama_world {

/// The robot's gaits (llama_msgs/GaitCommand.gait). Each is a flying trot of the same diagonal pairs and
/// toe trajectory; they differ in the line each planted toe sweeps (docs/controller.md "Gaits").
enum class Gait : std::uint8_t {
  kTrot = 0,      //!< the paper's trot: forward stroke turned by DY (f, dy)
  kTurn = 1,      //!< turn in place: every toe sweeps the arc of a rotation about the trunk centre (f, yaw)
  kSidestep = 2,  //!< sideways: every toe sweeps a lateral line (f, lateral)
};
constexpr int kNumGaits = 3;

/// "trot", "turn", "sidestep".
const char* gaitName(Gait gait);
/// The gait named @p name (gaitName()'s), false when there is none.
bool parseGait(const std::string& name, Gait* gait);
/// The name of @p gait's parameter besides f: "dy", "yaw" or "lateral" ("dy" for an unknown gait).
const char* gaitParameterName(Gait gait);
/// True when @p gait is one of the gaits (a number read from a message may not be).
inline bool isGait(Gait gait) { return static_cast<int>(gait) < kNumGaits; }

/// One stride's command (paper Section III-A, extended by the gaits; llama_msgs/GaitCommand): what a
/// planner or a teleoperator sends and the trot controller applies at the next stride boundary. Only
/// the parameter of `gait` is used; the others are 0.
struct GaitCommand {
  double f = 4.74;          //!< stride frequency [Hz]; 0 asks the robot to stand (kStandCommand)
  double dy = 0.0;          //!< trot: turn gain DY [-], lateral toe motion per metre of stroke, + turns left
  Gait gait = Gait::kTrot;  //!< which gait the stride runs
  double yaw = 0.0;         //!< turn: rotation each planted toe sweeps about the trunk centre [rad], + left
  double lateral = 0.0;     //!< sidestep: lateral sweep of every planted toe [m], + moves the trunk left

  static GaitCommand trot(double f, double dy) { return {f, dy, Gait::kTrot, 0.0, 0.0}; }
  static GaitCommand turn(double f, double yaw) { return {f, 0.0, Gait::kTurn, yaw, 0.0}; }
  static GaitCommand sidestep(double f, double lateral) { return {f, 0.0, Gait::kSidestep, 0.0, lateral}; }
  /// @p gait at (f, its parameter).
  static GaitCommand of(Gait gait, double f, double parameter) {
    return gait == Gait::kTurn       ? turn(f, parameter)
           : gait == Gait::kSidestep ? sidestep(f, parameter)
                                     : trot(f, parameter);
  }
  /// The gait's own parameter: yaw, lateral or (the trot, and an unknown gait) dy.
  double parameter() const { return gait == Gait::kTurn ? yaw : gait == Gait::kSidestep ? lateral : dy; }
  bool operator==(const GaitCommand& o) const {
    return f == o.f && dy == o.dy && gait == o.gait && yaw == o.yaw && lateral == o.lateral;
  }
  bool operator!=(const GaitCommand& o) const { return !(*this == o); }
};

/// The name of a parameter of another gait that @p command sets (not 0), nullptr when there is none:
/// only the gait's own parameter is used.
const char* strayParameter(const GaitCommand& command);

/// f = 0: one slowest straight stride, then stand (docs/navigation.md).
constexpr GaitCommand kStandCommand{0.0, 0.0};

}  // namespace llama_world
