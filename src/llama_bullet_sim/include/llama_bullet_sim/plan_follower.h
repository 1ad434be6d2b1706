#pragma once

#include <array>
#include <cstddef>
#include <functional>
#include <nlohmann/json_fwd.hpp>
#include <optional>
#include <string>
#include <vector>

#include "llama_bullet_sim/controller_factory.h"
#include "llama_bullet_sim/run.h"
#include "llama_bullet_sim/stride_tracker.h"
#include "llama_world/plan_file.h"
#include "llama_world/scenario.h"

namespace llama_bullet_sim {

/// Configuration a follower may need besides the plan and the scenario.
struct FollowerOptions {
  std::string model_file;           //!< stride model (empty: the installed default)
  std::string params_file;          //!< planner parameters YAML (empty: the follower's default)
  std::string tracker_params_file;  //!< tracker parameters YAML (empty: the follower's default)
};

/// What a follower did so far.
struct FollowerStatus {
  bool failed = false;    //!< it gave up and asked the robot to stand
  std::string reason;     //!< why, one line
  int decisions = 0;      //!< next() calls
  int corrections = 0;    //!< commands that differ from the plan's control for that stride
  int replans = 0;        //!< plan repairs and re-solves
  int late_commands = 0;  //!< strides that ran another command than the follower chose for them
};

/// Executes a plan stride by stride: the loop of `llama_sim_run --plan` and of the tracker node.
///
/// Timing (the simulator's rule: a command takes effect at the next stride boundary): when a
/// stride ends, the next stride has already begun with the command latched before, so next()
/// chooses the command of the stride after that one. The robot starts standing (a
/// StartStopController); begin() gives the first two commands, sent together.
/// Implementations: OpenLoopFollower here, llama_experiments::SbmpcFollower (the SBMPC tracker).
class PlanFollower {
 public:
  virtual ~PlanFollower() = default;
  /// Prepares to follow @p plan in @p scenario; fails on a plan without strides or bad options.
  virtual Status initialize(const PlanFile& plan, const Scenario& scenario, const FollowerOptions& options) = 0;
  /// While the robot stands at @p pose: the commands of the first and of the second stride
  /// (kStandCommand when the plan ends before).
  virtual std::array<GaitCommand, 2> begin(const Pose2D& pose) = 0;
  /// At the end of @p finished, with the robot measured at @p measured: the command of the stride
  /// after the one now beginning; kStandCommand to stop.
  virtual GaitCommand next(const Pose2D& measured, const StrideRecord& finished) = 0;
  virtual const FollowerStatus& status() const = 0;
  /// "open_loop", "sbmpc".
  virtual std::string name() const = 0;
};

/// Sends the plan's controls one after the other, then stands; never corrects.
class OpenLoopFollower : public PlanFollower {
 public:
  Status initialize(const PlanFile& plan, const Scenario& scenario, const FollowerOptions& options) override;
  std::array<GaitCommand, 2> begin(const Pose2D& pose) override;
  GaitCommand next(const Pose2D& measured, const StrideRecord& finished) override;
  const FollowerStatus& status() const override { return status_; }
  std::string name() const override { return "open_loop"; }

 private:
  GaitCommand command(std::size_t i) const;
  std::vector<PlanStride> strides_;
  std::size_t sent_ = 0;
  FollowerStatus status_;
};

/// A plan run (`llama_sim_run --plan`).
struct PlanRunOptions {
  SimConfig config;                 //!< needs a scenario (its goal ends the run)
  ControllerChoice controller;      //!< a trot; hosted in a StartStopController that waits for begin()
  double stand_before_start = 0.5;  //!< [s] standing before begin()
  /// [s] of simulated time; 0: start-up + 2 x the predicted duration + 20 s.
  double time_limit = 0.0;
  bool stop_at_goal = true;  //!< end when base_link enters the goal region
  bool stop_on_fall = true;
  Status validate() const;
};

/// What a plan run did besides the RunSummary.
struct PlanRunReport {
  FollowerStatus follower;
  /// "goal", "fell", "stopped" (the follower stood the robot), "time_limit".
  std::string end_reason;
  std::vector<Pose2D> executed;       //!< base_link at the start of the first stride and every stride end
  std::vector<GaitCommand> commands;  //!< every command sent, in order (begin()'s two first)
};

/// Runs @p plan with @p follower (already initialized with it). @p on_stride sees every finished
/// stride.
Status runPlan(const PlanRunOptions& options, const PlanFile& plan, PlanFollower* follower,
               const std::function<void(const StrideRecord&)>& on_stride, RunSummary* summary, PlanRunReport* report);

}  // namespace llama_bullet_sim
