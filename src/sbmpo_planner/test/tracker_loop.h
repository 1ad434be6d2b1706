#pragma once

#include <functional>
#include <optional>
#include <vector>

#include "sbmpo_planner/sbmpc_tracker.h"

namespace sbmpo_planner {
namespace test {

/// A model that plays the robot with a known mismatch to another model: its forward and lateral
/// velocities scaled, its yaw rate scaled and offset, its power scaled.
class BiasedModel : public Model {
 public:
  BiasedModel(std::shared_ptr<const Model> base, double speed_scale, double omega_scale, double omega_offset)
      : Model(base->propagation()),
        base_(std::move(base)),
        speed_(speed_scale),
        omega_scale_(omega_scale),
        omega_offset_(omega_offset) {}
  Prediction predict(const GaitCommand& u) const override {
    Prediction p = base_->predict(u);
    p.vx *= speed_;
    p.vy *= speed_;
    p.omega = omega_scale_ * p.omega + omega_offset_;
    return p;
  }
  const ControlDomain& domain() const override { return base_->domain(); }
  std::string describe() const override { return "biased " + base_->describe(); }

 private:
  std::shared_ptr<const Model> base_;
  double speed_, omega_scale_, omega_offset_;
};

/// What a stride-level closed loop did.
struct LoopResult {
  bool reached_goal = false;
  bool collided = false;  //!< the exact footprint touched an obstacle (no inflation)
  int strides = 0;
  std::vector<GaitCommand> executed;  //!< control of every stride, in order
  std::vector<Pose2D> poses;          //!< start and every stride end
  std::vector<TrackerDecision> decisions;
};

/// Decides the command after the running stride from the measured pose and the finished stride's
/// control; nullopt stands.
using Decide = std::function<std::optional<GaitCommand>(const Pose2D& measured, const GaitCommand& executed)>;

/// The simulator's stride timing on a stride-level plant: commands take effect at the next stride
/// boundary, so the decision at the end of stride k is executed as stride k + 2. The plant
/// propagates with its own model; the goal and the (exact, uninflated) footprint are checked at
/// @p samples poses per stride; runs until a stand, the goal, or @p max_strides.
inline LoopResult runStrideLoop(const Model& plant, const Pose2D& start, const std::array<GaitCommand, 2>& first,
                                const Decide& decide, const GoalRegion& goal, const OccupancyGrid* grid,
                                int max_strides, int samples = 20) {
  LoopResult r;
  FootprintParams exact;
  exact.inflation = 0.0;
  std::vector<std::optional<GaitCommand>> queue = {first[0], first[1]};
  Pose2D pose = start;
  r.poses.push_back(pose);
  for (std::size_t k = 0; k < queue.size() && r.strides < max_strides; ++k) {
    if (!queue[k]) break;
    const GaitCommand u = *queue[k];
    const Prediction p = plant.predict(u);
    const double duration = 1.0 / u.f;
    for (int i = 1; i <= samples; ++i) {
      const Eigen::Vector3d o = strideOffset(p, duration, static_cast<double>(i) / samples, plant.propagation());
      const double c = std::cos(pose.yaw), s = std::sin(pose.yaw);
      const Pose2D q{pose.x + c * o.x() - s * o.y(), pose.y + s * o.x() + c * o.y(), wrapAngle(pose.yaw + o.z())};
      if (goal.contains(q.x, q.y)) r.reached_goal = true;
      if (grid && footprintCollidesExact(*grid, exact, q)) r.collided = true;
    }
    pose = plant.propagate(pose, u, p).end;
    r.executed.push_back(u);
    r.poses.push_back(pose);
    ++r.strides;
    if (r.reached_goal) break;
    queue.push_back(decide(pose, u));
  }
  return r;
}

/// runStrideLoop() with the tracker deciding (started on @p plan).
inline LoopResult runTracker(SbmpcTracker* tracker, const Plan& plan, const Model& plant, const OccupancyGrid* grid,
                             int max_strides, const std::function<void(int stride)>& before_decision = nullptr) {
  std::array<GaitCommand, 2> first;
  if (!tracker->start(plan, &first).ok()) return {};
  std::vector<TrackerDecision> decisions;
  int stride = 0;
  LoopResult r = runStrideLoop(
      plant, plan.start, first,
      [&](const Pose2D& measured, const GaitCommand& executed) -> std::optional<GaitCommand> {
        if (before_decision) before_decision(++stride);
        const TrackerDecision d = tracker->next(measured, executed);
        decisions.push_back(d);
        if (d.stand) return std::nullopt;
        return d.control;
      },
      plan.goal, grid, max_strides);
  r.decisions = std::move(decisions);
  return r;
}

/// runStrideLoop() sending the plan's controls one after the other (open loop).
inline LoopResult runOpenLoop(const Plan& plan, const Model& plant, const OccupancyGrid* grid) {
  std::size_t next = 2;
  auto control = [&](std::size_t i) -> std::optional<GaitCommand> {
    if (i >= plan.strides.size()) return std::nullopt;
    return plan.strides[i].control;
  };
  const GaitCommand second = plan.strides.size() > 1 ? plan.strides[1].control : plan.strides[0].control;
  return runStrideLoop(
      plant, plan.start, {plan.strides[0].control, second},
      [&](const Pose2D&, const GaitCommand&) { return control(next++); }, plan.goal, grid,
      static_cast<int>(plan.strides.size()));
}

}  // namespace test
}  // namespace sbmpo_planner
