#include "llama_bullet_sim/run.h"

#include <chrono>
#include <cmath>

namespace llama_bullet_sim {

RunMonitor::RunMonitor(const Simulator& sim) : last_(sim.pose()) {}

void RunMonitor::update(const Simulator& sim) {
  const Pose2D pose = sim.pose();
  const double step = std::hypot(pose.x - last_.x, pose.y - last_.y);
  const double turn = wrapAngle(pose.yaw - last_.yaw);
  distance_ += step;
  yaw_change_ += turn;
  if (!striding_ && sim.firstStrideStart() >= 0.0) {
    // The boundary was at the start of this step: last_ and last_energy_ are its state.
    striding_ = true;
    stride_energy_start_ = last_energy_;
  }
  if (striding_) {
    stride_distance_ += step;
    stride_yaw_change_ += turn;
  }
  last_ = pose;
  last_energy_ = sim.energy();
  if (sim.config().scenario) {
    const GoalRegion& g = sim.config().scenario->goal;
    if (std::hypot(pose.x - g.x, pose.y - g.y) <= g.tolerance) reached_goal_ = true;
  }
}

RunSummary RunMonitor::summary(const Simulator& sim) const {
  RunSummary s;
  s.reached_goal = reached_goal_;
  s.collisions = static_cast<int>(sim.collisions().size());
  s.fell = sim.fallen();
  s.fall_reason = sim.fall().reason;
  s.strides = static_cast<int>(sim.strides().size());
  s.sim_time_s = sim.time();
  s.min_contact_mass_kg = sim.world().minContactEffectiveMass();
  s.motion_start_s = striding_ ? sim.firstStrideStart() : 0.0;
  s.duration_s = sim.time() - s.motion_start_s;
  s.distance_m = striding_ ? stride_distance_ : distance_;
  s.energy_J = sim.energy() - (striding_ ? stride_energy_start_ : 0.0);
  const double yaw = striding_ ? stride_yaw_change_ : yaw_change_;
  if (s.duration_s > 0.0) {
    s.mean_speed_mps = s.distance_m / s.duration_s;
    s.mean_yaw_rate_radps = yaw / s.duration_s;
    s.mean_power_W = s.energy_J / s.duration_s;
  }
  return s;
}

Status GaitRunOptions::validate() const {
  // More than a simulated day overflowed the step count (the run then lasted 0 s).
  if (!(duration > 0.0 && duration <= 86400.0)) return Status::failure("duration must be in (0, 86400] s");
  if (!std::isfinite(gait.f) || !std::isfinite(gait.dy)) return Status::failure("gait must be two finite numbers F,DY");
  return config.validate();
}

Status runGait(const GaitRunOptions& options, const std::function<void(const StrideRecord&)>& on_stride,
               RunSummary* summary, std::string* warning) {
  Status s = options.validate();
  if (!s.ok()) return s;
  std::unique_ptr<Simulator> sim;
  s = createSimulation(options.config, options.controller, &sim);
  if (!s.ok()) return s;
  sim->setCommand(options.gait, warning);
  if (on_stride) sim->setStrideCallback(on_stride);
  RunMonitor monitor(*sim);
  const long steps = static_cast<long>(std::ceil(options.duration / sim->timeStep() - 1e-9));
  const auto t0 = std::chrono::steady_clock::now();
  while (sim->stepCount() < steps) {
    sim->step();
    monitor.update(*sim);
    if (options.stop_on_fall && sim->fallen()) break;
    if (options.stop_at_goal && monitor.reachedGoal()) break;
  }
  *summary = monitor.summary(*sim);
  summary->wall_time_s = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  return Status::success();
}

}  // namespace llama_bullet_sim
