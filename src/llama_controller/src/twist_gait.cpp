#include "llama_controller/twist_gait.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <stdexcept>
#include <string>

namespace llama_controller {
namespace {

const TwistGaitParams& validated(const TwistGaitParams& params) {
  const Status s = params.validate();
  if (!s.ok()) throw std::invalid_argument("TwistGait: " + s.error);
  return params;
}

std::string number(double value) {
  char buffer[32];
  std::snprintf(buffer, sizeof(buffer), "%.2f", value);
  return buffer;
}

void note(const std::string& what, std::string* report) {
  if (report) *report += (report->empty() ? "" : "; ") + what;
}

// 0 inside the dead band, so that a joystick's rest noise stands the robot.
double deadBand(double value, double band) { return std::abs(value) < band ? 0.0 : value; }

// The command (f, parameter) of a gait that moves at gain · parameter · f: the slowest f that reaches
// |speed| with the largest parameter, as slow strides ask the least joint speed (docs/controller.md,
// gait_check). Notes "<component> <speed> <unit> beyond the <gait>'s +-max" when it cannot.
struct SweepCommand {
  double f, parameter;
};
SweepCommand sweepCommand(double speed, double gain, const Bounds& parameter, const std::string& component, Gait gait,
                          std::string* clamped) {
  const Bounds& fb = kControlDomain.frequency;
  const double f = std::clamp(std::abs(speed) / (gain * parameter.max), fb.min, fb.max);
  const double p = speed / (gain * f);
  if (std::abs(p) > parameter.max) {
    const bool angular = gait == Gait::kTurn;
    note(component + " " + number(speed) + (angular ? " rad/s" : " m/s") + " beyond the " +
             llama_world::gaitName(gait) + "'s +-" + number(gain * parameter.max * f) + (angular ? " rad/s" : " m/s"),
         clamped);
  }
  return {f, std::clamp(p, parameter.min, parameter.max)};
}

}  // namespace

TwistGait::TwistGait(const TwistGaitParams& params) : params_(validated(params)) {}

GaitCommand TwistGait::trot(const Twist2D& twist, std::string* clamped) const {
  const Bounds& fb = kControlDomain.frequency;
  const double asked_f = twist.vx / params_.trot_speed_per_hz;
  const double f = std::clamp(asked_f, fb.min, fb.max);
  if (f != asked_f) {
    const bool slow = f == fb.min;
    note("vx " + number(twist.vx) + " m/s " + (slow ? "below the slowest" : "above the fastest") + " trot (" +
             number(f * params_.trot_speed_per_hz) + " m/s at " + number(f) + " Hz)",
         clamped);
  }
  const double dy_max = kControlDomain.dy.max;
  const double dy = twist.wz / (params_.trot_yaw_per_dy * f);
  if (std::abs(dy) > dy_max) {
    note("wz " + number(twist.wz) + " rad/s beyond the trot's +-" + number(params_.trot_yaw_per_dy * dy_max * f) +
             " rad/s at " + number(f) + " Hz",
         clamped);
  }
  return GaitCommand::trot(f, std::clamp(dy, -dy_max, dy_max));
}

GaitCommand TwistGait::sidestep(const Twist2D& twist, std::string* clamped) const {
  const SweepCommand c =
      sweepCommand(twist.vy, params_.sidestep_speed_gain, kControlDomain.lateral, "vy", Gait::kSidestep, clamped);
  return GaitCommand::sidestep(c.f, c.parameter);
}

GaitCommand TwistGait::turn(const Twist2D& twist, std::string* clamped) const {
  const SweepCommand c =
      sweepCommand(twist.wz, params_.turn_yaw_rate_gain, kControlDomain.yaw, "wz", Gait::kTurn, clamped);
  return GaitCommand::turn(c.f, c.parameter);
}

Twist2D TwistGait::expectedTwist(const GaitCommand& c) const {
  if (c.f == 0.0) return {};
  switch (c.gait) {
    case Gait::kTrot:
      return {params_.trot_speed_per_hz * c.f, 0.0, params_.trot_yaw_per_dy * c.dy * c.f};
    case Gait::kTurn:
      return {0.0, 0.0, params_.turn_yaw_rate_gain * c.yaw * c.f};
    case Gait::kSidestep:
      return {0.0, params_.sidestep_speed_gain * c.lateral * c.f, 0.0};
  }
  return {};
}

double TwistGait::distance(const Twist2D& a, const Twist2D& b) const {
  const double w = params_.yaw_rate_weight * (a.wz - b.wz);
  return std::hypot(a.vx - b.vx, a.vy - b.vy, w);
}

GaitCommand TwistGait::command(const Twist2D& asked, std::string* clamped) const {
  if (clamped) clamped->clear();
  if (!(std::isfinite(asked.vx) && std::isfinite(asked.vy) && std::isfinite(asked.wz))) {
    note("twist not finite (vx " + number(asked.vx) + ", vy " + number(asked.vy) + ", wz " + number(asked.wz) +
             "): standing",
         clamped);
    return llama_world::kStandCommand;
  }
  Twist2D twist{deadBand(asked.vx, params_.dead_band_speed), deadBand(asked.vy, params_.dead_band_speed),
                deadBand(asked.wz, params_.dead_band_yaw_rate)};
  if (twist.vx < 0.0) {
    note("vx " + number(twist.vx) + " m/s: no backward gait, taken as 0", clamped);
    twist.vx = 0.0;
  }
  // Each gait with a share in the twist, in the order that wins a tie.
  struct Candidate {
    bool applies;
    GaitCommand (TwistGait::*map)(const Twist2D&, std::string*) const;
  };
  const Candidate candidates[] = {
      {twist.vx > 0.0, &TwistGait::trot}, {twist.vy != 0.0, &TwistGait::sidestep}, {twist.wz != 0.0, &TwistGait::turn}};
  GaitCommand best = llama_world::kStandCommand;
  std::string best_note;
  double best_distance = INFINITY;
  for (const Candidate& c : candidates) {
    if (!c.applies) continue;
    std::string why;
    const GaitCommand command = (this->*c.map)(twist, &why);
    const double d = distance(twist, expectedTwist(command));
    if (d < best_distance) {
      best = command;
      best_note = why;
      best_distance = d;
    }
  }
  if (best.f == 0.0) return best;
  if (!best_note.empty()) note(best_note, clamped);
  // What the chosen gait cannot give at all.
  const Twist2D given = expectedTwist(best);
  std::string dropped;
  auto drop = [&](const std::string& what) { dropped += (dropped.empty() ? "" : ", ") + what; };
  if (twist.vx != 0.0 && given.vx == 0.0) drop("vx " + number(twist.vx) + " m/s");
  if (twist.vy != 0.0 && best.gait != Gait::kSidestep) drop("vy " + number(twist.vy) + " m/s");
  if (twist.wz != 0.0 && best.gait == Gait::kSidestep) drop("wz " + number(twist.wz) + " rad/s");
  if (!dropped.empty()) note(dropped + " dropped (" + llama_world::gaitName(best.gait) + ")", clamped);
  return best;
}

}  // namespace llama_controller
