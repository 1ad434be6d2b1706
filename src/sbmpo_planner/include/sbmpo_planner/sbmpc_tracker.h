#pragma once

#include <array>
#include <cstdint>
#include <deque>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "sbmpo_planner/planner.h"

namespace sbmpo_planner {

/// Settings of the SBMPC tracker (config/sbmpc_tracker.yaml holds the same defaults).
struct TrackerParams {
  double position_tolerance = 0.05;  //!< [m] cross-track error up to which the plan's control is sent unchanged
  double heading_tolerance = 0.05;   //!< [rad] heading error up to which the plan's control is sent unchanged
  double heading_weight = 0.25;      //!< [m/rad] converts heading errors into the tracking cost's metres
  /// Weight of the along-track error relative to the cross-track error in the tracking cost: a
  /// stride's length hardly depends on its control, so being a little ahead or behind is cheap.
  double along_track_weight = 0.3;
  int horizon = 2;          //!< strides the receding-horizon search looks ahead (1..4)
  int samples = 32;         //!< controls sampled for the first stride (planner's sampler kind)
  int deep_samples = 12;    //!< controls sampled for each later stride
  int refine_samples = 16;  //!< second round around the best first control (0: none)
  /// Weight of the planner's step cost (energy or distance) in the tracking cost, per stride, as
  /// m^2 per the nominal stride's cost: among equally good corrections, prefer the cheaper one.
  double cost_weight = 0.002;
  /// [m^2] cost of changing DY across its whole range from one stride to the next (scaled by the
  /// squared fraction of the range): sudden turn reversals are the transients the stride model
  /// captures worst (Section III-B), so corrections prefer gradual changes.
  double turn_change_weight = 0.01;
  /// [m^2 per Hz] cost of changing f from one stride to the next, whatever the plan's cost function:
  /// each change spends transition energy the plan did not count (Planner::transitionEnergy()),
  /// and the distance cost prices none, so without it corrections change f freely.
  double frequency_change_weight = 0.0;
  double rejoin_distance = 0.75;  //!< [m] farther from the plan than this: plan again from the robot
  double rejoin_heading = 1.2;    //!< [rad] heading error beyond which the robot plans again
  int lookahead_strides = 4;      //!< plan strides ahead of the last position searched for the robot
  /// The robot counts as stuck (pushing against an obstacle, say) after this many strides in a
  /// row that each moved it less than stall_distance; the tracker then gives up (kFailed).
  int stall_strides = 4;
  double stall_distance = 0.05;  //!< [m]
  /// [m] the robot stands when its predicted pose lies this far inside the goal region (at most
  /// half the region's radius), or once it is inside: a plan ends at the region's edge, and a robot
  /// stood on a prediction at the edge stops beside the region as often as in it (the odometry
  /// ends the goal the moment the trunk enters, so running on costs nothing then).
  double stand_margin = 0.15;
  /// [m] the plans the tracker makes, and the first one the navigation node asks for, end this far
  /// inside the goal region (its radius shrunk by this, to no less than half; planningRegion()). A
  /// plan ends at its first stride inside, and one that only grazed the region's edge let a robot
  /// running 0.1-0.2 m beside it pass the region by; planning again from beside the goal then
  /// had to loop back (docs/navigation.md, "Plans that end deep inside the goal region").
  double goal_margin = 0.2;
  /// Keep an LPA* search of the followed plan, so that a map change that blocks it is repaired with
  /// Planner::replan() (costs one extra solve() at start()); false: re-solve from the robot instead.
  bool repair = true;

  /// Readable error naming the first bad field, or success.
  Status validate() const;
};

/// The region the tracker's plans end in: @p goal with its radius less @p margin, at least half of
/// it (TrackerParams::goal_margin). The tracker still succeeds and stands by @p goal itself.
GoalRegion planningRegion(const GoalRegion& goal, double margin);

/// Reads a YAML map with the keys of TrackerParams; unknown keys and bad values are errors naming
/// the key. @p params is unchanged on failure.
Status loadTrackerParams(const std::string& yaml_file, TrackerParams* params);
/// The installed config/sbmpc_tracker.yaml.
std::string defaultTrackerParamsFile();

/// What the tracker did for one stride.
enum class TrackerAction {
  kFollow,    //!< the predicted pose is on the plan: the plan's control, unchanged
  kCorrect,   //!< SBMPC: the control that brings the robot back onto the plan one stride ahead
  kRepaired,  //!< the map changed under the plan: LPA* replan() repaired it, the robot rejoins it
  kResolved,  //!< the robot could not rejoin the plan: a new plan from its predicted pose
  kStand,     //!< the robot will be in the goal region: stand
  kFailed,    //!< no plan reaches the goal any more: stand
};
/// "follow", "correct", "repaired", "resolved", "stand", "failed".
const char* toString(TrackerAction action);

/// One decision: the command for the stride after the one that is running.
struct TrackerDecision {
  TrackerAction action = TrackerAction::kFollow;
  GaitCommand control;             //!< the command (meaningless when stand is true)
  bool stand = false;              //!< stand instead (kStand, kFailed)
  Pose2D predicted;                //!< pose predicted where the command's stride begins
  double progress = 0.0;           //!< arc length of the plan at the predicted pose [m]
  int stride = 0;                  //!< index of the plan stride the command stands for
  double cross_track_error = 0.0;  //!< predicted pose to the plan [m]
  double heading_error = 0.0;      //!< predicted heading minus the plan's there [rad]
  std::string message;             //!< why, for repairs and failures
};

/// Counters over a run.
struct TrackerStats {
  int decisions = 0;
  int follows = 0;
  int corrections = 0;
  int repairs = 0;              //!< successful LPA* replan() repairs
  int resolves = 0;             //!< new plans from the robot's pose
  int late_commands = 0;        //!< finished strides that ran another control than the one chosen for them
  int blocked_corrections = 0;  //!< corrections where every candidate collided (the best was sent anyway)
  double last_replan_ms = 0.0;  //!< wall time of the last repair or re-solve [ms]
};

/// SBMPC (Section III-B): a receding-horizon SBMPO that keeps the robot on its SBMPO plan.
///
/// Timing: a command takes effect at the next stride boundary, so at the end of a stride the
/// next one has already begun with the command chosen before. next() therefore predicts, with the
/// model, where the running stride will end, and chooses the command of the stride after it.
///
/// Each decision: the predicted pose is located on the plan, taken as a path (the stride ends
/// joined by the straight chords along which Eq. 6-8 move the trunk, headings turning linearly),
/// near the last position. If its cross-track and heading errors are within the tolerances the
/// plan's control for that stretch is sent unchanged. Otherwise a short-horizon SBMPO search runs
/// from the predicted pose: the planner's Sampler draws controls, the planner's Model propagates
/// them stride by stride over `horizon` strides (the plan's own control is always a candidate),
/// and the sequence minimising the pose error to the plan one, two, ... strides ahead plus a small
/// multiple of the planner's CostFunction is chosen; its strides must pass the planner's collision
/// check; its first control is sent.
///
/// Repairs: when updateMap() makes the remaining plan collide, the tracker's own Planner (same
/// parameters and model) repairs its LPA* search with replan() and the robot rejoins the repaired
/// plan where it passes near it; replan() keeps the search's start, so when the repaired plan no
/// longer passes near the robot, or the robot strays farther than rejoin_distance, a new plan is
/// solved from the predicted pose (and later repairs work from that search).
///
/// Not thread-safe.
class SbmpcTracker {
 public:
  /// @pre planner_params and params valid; the model is shared with the caller.
  static Status create(const PlannerParams& planner_params, const TrackerParams& params,
                       std::shared_ptr<const Model> model, std::unique_ptr<SbmpcTracker>* out);
  ~SbmpcTracker();
  SbmpcTracker(const SbmpcTracker&) = delete;
  SbmpcTracker& operator=(const SbmpcTracker&) = delete;

  /// The map to check corrections against (before start()).
  Status setMap(const OccupancyGrid& grid);
  /// The obstacles changed (same geometry): the next decision checks the remaining plan and
  /// repairs it when it collides.
  Status updateMap(const OccupancyGrid& grid);

  /// Starts following @p plan (found, with strides) from its start pose, to plan.goal. Writes the
  /// commands of the first and the second stride (the second repeats the first for a one-stride
  /// plan).
  Status start(const Plan& plan, std::array<GaitCommand, 2>* first);
  /// At the end of a stride: the robot's measured pose and the control that stride ran. Returns
  /// the command of the stride after the one now running. @pre start() succeeded.
  TrackerDecision next(const Pose2D& measured, const GaitCommand& executed);
  /// The command the running stride executes (what the last decision predicted with).
  const GaitCommand& running() const { return queue_.back(); }
  /// True once a decision stood the robot (goal region predicted, or failed).
  bool stopped() const { return stopped_; }

  /// The plan being followed (the original, or the last repaired / re-solved one).
  const Plan& plan() const { return plan_; }
  const TrackerStats& stats() const { return stats_; }
  const TrackerParams& params() const { return params_; }
  const Planner& planner() const { return *planner_; }

 private:
  struct Candidate;
  SbmpcTracker(std::unique_ptr<Planner> planner, std::unique_ptr<Sampler> sampler, const TrackerParams& params);
  /// Adopts @p plan (from its start) as the path to follow.
  void setPlan(const Plan& plan);
  /// Arc length of the point of the plan's path closest to @p q: near progress_, or anywhere on
  /// the plan when @p whole_plan.
  double locate(const Pose2D& q, bool whole_plan, double* cross_track, double* heading_error) const;
  /// The plan's pose at arc length @p s (clamped to the path).
  Pose2D poseAt(double s) const;
  /// Index of the plan stride whose chord holds arc length @p s.
  int strideAt(double s) const;
  /// Tracking cost of reaching @p end when the plan's pose @p target was wanted.
  double poseCost(const Pose2D& end, const Pose2D& target) const;
  /// The short-horizon SBMPO from @p from toward the plan from arc length @p s; @p previous is
  /// the control of the stride before (the running one).
  TrackerDecision correct(const Pose2D& from, double s, int stride, const GaitCommand& previous);
  /// Best cost of the strides after the first (depth-first over the deeper levels).
  double searchDeeper(const Pose2D& from, double s, int stride, int level, const GaitCommand& previous) const;
  /// Poses of the stride from @p from with @p u that touch the inflated obstacles.
  int blockedPoses(const Pose2D& from, const GaitCommand& u) const;
  /// Smoothness cost of going from DY @p from to @p to.
  double turnChangeCost(double from, double to) const;
  /// Cost of going from control @p from to @p to: turnChangeCost() of DY plus what the change of f
  /// adds to the planner's cost (Planner::transitionCost(): the transition energy, or for the
  /// distance cost PlannerParams::transition_distance_per_hz), weighted like stepCost() of @p stride.
  double changeCost(const GaitCommand& from, const GaitCommand& to, int stride) const;
  double stepCost(const Stride& st, int stride) const;
  /// True when the remaining plan (from the stride at progress_) collides with the map.
  bool remainingPlanBlocked() const;
  /// New plan from @p from; kResolved or kFailed.
  TrackerDecision resolve(const Pose2D& from, const std::string& why);
  /// LPA* repair after a map change; falls back to resolve().
  TrackerDecision repair(const Pose2D& from);
  /// Follow or correct from @p predicted at arc length s.
  TrackerDecision track(const Pose2D& predicted, double s, double cross_track, double heading_error);
  TrackerDecision finish(TrackerDecision d);

  std::unique_ptr<Planner> planner_;
  std::unique_ptr<Sampler> sampler_;
  TrackerParams params_;
  GoalRegion goal_;
  Plan plan_;
  std::vector<Pose2D> nodes_;                 //!< plan start and stride ends
  std::vector<double> arc_;                   //!< arc length at each node [m]
  std::vector<Prediction> plan_predictions_;  //!< of each plan stride's control
  std::vector<double> plan_costs_;            //!< each plan stride's cost from its node (> 0)
  std::vector<GaitCommand> set_;              //!< the sampler's first-level controls
  std::vector<Prediction> set_predictions_;
  std::vector<GaitCommand> deep_set_;  //!< deeper levels (a subset of set_)
  std::vector<Prediction> deep_predictions_;
  std::deque<GaitCommand> queue_;  //!< commands of the finished-next and running strides
  double progress_ = 0.0;          //!< arc length at the last decision [m]
  bool map_changed_ = false;
  bool has_map_ = false;
  bool stopped_ = false;                 //!< a stand was decided
  std::optional<Pose2D> last_measured_;  //!< the measured pose of the previous decision
  int stalled_ = 0;                      //!< strides in a row that hardly moved
  int failed_resolves_ = 0;              //!< strides in a row whose re-plan from the robot failed
  TrackerStats stats_;
};

}  // namespace sbmpo_planner
