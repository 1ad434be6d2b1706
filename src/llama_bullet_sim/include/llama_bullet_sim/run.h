#pragma once

#include <functional>
#include <string>

#include "llama_bullet_sim/controller_factory.h"
#include "llama_bullet_sim/simulator.h"

namespace llama_bullet_sim {

/// What a finished run reports (the fields of `llama_sim_run --json`).
///
/// The motion window starts at the first stride boundary (when the controller
/// leaves its standing start-up; t = 0 for a controller that never strides) and
/// ends with the run; distance, energy, duration and the means cover it.
struct RunSummary {
  bool reached_goal = false;  //!< base_link came within the goal tolerance (scenario runs)
  int collisions = 0;         //!< robot-obstacle contact starts
  bool fell = false;
  std::string fall_reason;
  int strides = 0;                   //!< finished strides
  double motion_start_s = 0.0;       //!< start of the motion window [s]
  double distance_m = 0.0;           //!< path length of base_link (x, y), summed per step [m]
  double energy_J = 0.0;             //!< electrical energy in the window [J]
  double duration_s = 0.0;           //!< window length [s]
  double mean_speed_mps = 0.0;       //!< distance / duration (ground speed) [m/s]
  double mean_yaw_rate_radps = 0.0;  //!< unwrapped yaw change / duration [rad/s]
  double mean_power_W = 0.0;         //!< energy / duration [W]
  double sim_time_s = 0.0;           //!< simulated time of the whole run [s]
  double wall_time_s = 0.0;          //!< wall-clock time of the stepping [s]
  /// Smallest effective mass seen at a ground contact [kg]; the contact springs
  /// are stable while K dt^2 / m < 4 (docs/simulator.md).
  double min_contact_mass_kg = 0.0;
};

/// Accumulates a RunSummary while a Simulator steps: call update() after every step.
class RunMonitor {
 public:
  explicit RunMonitor(const Simulator& sim);
  void update(const Simulator& sim);
  RunSummary summary(const Simulator& sim) const;
  bool reachedGoal() const { return reached_goal_; }

 private:
  bool striding_ = false;  //!< the first stride has begun
  bool reached_goal_ = false;
  Pose2D last_;
  double last_energy_ = 0.0;
  double distance_ = 0.0, yaw_change_ = 0.0;                //!< since t = 0
  double stride_distance_ = 0.0, stride_yaw_change_ = 0.0;  //!< since the first stride
  double stride_energy_start_ = 0.0;
};

/// A constant-command run (`llama_sim_run --gait F,DY --duration S`).
struct GaitRunOptions {
  SimConfig config;
  ControllerChoice controller;
  GaitCommand gait;          //!< applied at the first stride boundary after the start-up
  double duration = 10.0;    //!< simulated time of the run, start-up included [s]
  bool stop_at_goal = true;  //!< end when base_link reaches the scenario's goal
  bool stop_on_fall = true;

  Status validate() const;
};

/// Runs @p options; @p on_stride sees every finished stride. @p warning gets the
/// clamping note if the gait was outside the control domain.
Status runGait(const GaitRunOptions& options, const std::function<void(const StrideRecord&)>& on_stride,
               RunSummary* summary, std::string* warning = nullptr);

}  // namespace llama_bullet_sim
