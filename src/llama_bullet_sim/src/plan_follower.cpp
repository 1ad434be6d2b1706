#include "llama_bullet_sim/plan_follower.h"

#include <chrono>
#include <cmath>

#include "llama_bullet_sim/start_stop_controller.h"
#include "llama_controller/gait_params.h"

namespace llama_bullet_sim {

Status OpenLoopFollower::initialize(const PlanFile& plan, const Scenario& /*scenario*/,
                                    const FollowerOptions& /*options*/) {
  if (plan.strides.empty()) return Status::failure("the plan has no strides (status " + plan.status + ")");
  // Open loop runs the controls as they are: one the simulator would clamp is not the plan's.
  for (std::size_t i = 0; i < plan.strides.size(); ++i) {
    const Status s = llama_controller::checkInDomain(plan.strides[i].command);
    if (!s.ok()) return Status::failure("plan stride " + std::to_string(i + 1) + ": " + s.error);
  }
  strides_ = plan.strides;
  sent_ = 0;
  status_ = FollowerStatus();
  return Status::success();
}

GaitCommand OpenLoopFollower::command(std::size_t i) const {
  return i < strides_.size() ? strides_[i].command : kStandCommand;
}

std::array<GaitCommand, 2> OpenLoopFollower::begin(const Pose2D& /*pose*/) {
  sent_ = 2;
  return {command(0), command(1)};
}

GaitCommand OpenLoopFollower::next(const Pose2D& /*measured*/, const StrideRecord& /*finished*/) {
  ++status_.decisions;
  return command(sent_++);
}

Status PlanRunOptions::validate() const {
  if (!config.scenario) return Status::failure("a plan run needs a scenario");
  if (controller.type != ControllerType::kTrot) return Status::failure("a plan run needs the trot controller");
  if (!(std::isfinite(stand_before_start) && stand_before_start >= 0.0)) {
    return Status::failure("stand_before_start must be >= 0 s");
  }
  if (!(time_limit >= 0.0 && time_limit <= 86400.0)) return Status::failure("time_limit must be in [0, 86400] s");
  return config.validate();
}

Status runPlan(const PlanRunOptions& options, const PlanFile& plan, PlanFollower* follower,
               const std::function<void(const StrideRecord&)>& on_stride, RunSummary* summary, PlanRunReport* report) {
  Status s = options.validate();
  if (!s.ok()) return s;
  ControllerChoice choice = options.controller;
  choice.start_stop = true;
  choice.wait_for_command = true;
  std::unique_ptr<Simulator> sim;
  s = createSimulation(options.config, choice, &sim);
  if (!s.ok()) return s;
  const auto* gate = dynamic_cast<const StartStopController*>(sim->controller());
  if (!gate) return Status::failure("internal: the plan run's controller is not a StartStopController");

  PlanRunReport out;
  std::optional<StrideRecord> finished;
  sim->setStrideCallback([&](const StrideRecord& r) {
    finished = r;
    if (on_stride) on_stride(r);
  });
  auto send = [&](const GaitCommand& c) {
    out.commands.push_back(c);
    return applyNavigationCommand(sim.get(), c);
  };

  RunMonitor monitor(*sim);
  const auto t0 = std::chrono::steady_clock::now();
  const long stand_steps = static_cast<long>(std::ceil(options.stand_before_start / sim->timeStep() - 1e-9));
  while (sim->stepCount() < stand_steps) {
    sim->step();
    monitor.update(*sim);
  }
  const double limit =
      options.time_limit > 0.0 ? options.time_limit : sim->time() + 2.0 * plan.predicted_duration_s + 20.0;
  for (const GaitCommand& c : follower->begin(sim->pose())) {
    s = send(c);
    if (!s.ok()) return s;
  }
  bool trotted = false;
  while (true) {
    sim->step();
    monitor.update(*sim);
    if (!gate->standing()) trotted = true;
    if (out.executed.empty() && sim->firstStrideStart() >= 0.0) out.executed.push_back(sim->pose());
    if (finished) {
      out.executed.push_back(finished->end_pose);
      s = send(follower->next(finished->end_pose, *finished));
      finished.reset();
      if (!s.ok()) return s;
    }
    if (options.stop_on_fall && sim->fallen()) {
      out.end_reason = "fell";
      break;
    }
    if (options.stop_at_goal && monitor.reachedGoal()) {
      out.end_reason = "goal";
      break;
    }
    if (trotted && gate->standing()) {
      out.end_reason = "stopped";
      break;
    }
    if (sim->time() >= limit) {
      out.end_reason = "time_limit";
      break;
    }
  }
  *summary = monitor.summary(*sim);
  summary->wall_time_s = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  out.follower = follower->status();
  *report = std::move(out);
  return Status::success();
}

}  // namespace llama_bullet_sim
