#pragma once

#include <functional>
#include <optional>
#include <string>
#include <vector>

#include "llama_bullet_sim/controller_factory.h"
#include "llama_bullet_sim/simulator.h"

namespace llama_experiments {

using llama_bullet_sim::ControllerChoice;
using llama_bullet_sim::ControllerType;
using llama_bullet_sim::GaitCommand;
using llama_bullet_sim::Pose2D;
using llama_bullet_sim::SimConfig;
using llama_bullet_sim::Simulator;
using llama_bullet_sim::Status;
using llama_world::Gait;

/// A command sent a fixed time after the first stride boundary.
struct TimedCommand {
  double time = 0.0;  //!< [s] after the first stride boundary
  GaitCommand command;
};

/// One headless trot run with a fixed command schedule, measured the way the
/// calibration, the range-of-motion sweep and the gait optimiser need it
/// (docs/gait_calibration.md).
///
/// Schedule: the controller's standing start-up, then `initial_command` (none:
/// the gait file's own first command, which may lie outside the control domain,
/// as the optimiser's frequencies do), and, `straight_duration` seconds after the
/// first stride boundary, `turn_command` (Fig. 4: 1 s standing, 3 s forward,
/// then turning). Commands go through Simulator::setCommand() and so take effect
/// at the next stride boundary. `switches` are sent at their times as well (e.g. random gait switches);
/// the last command sent is the measured one.
struct GaitExperiment {
  SimConfig sim;                               //!< open ground by default
  ControllerChoice controller;                 //!< the trot controller with its gait file
  std::optional<GaitCommand> initial_command;  //!< applied from stride 1 (sent during the start-up)
  std::optional<GaitCommand> turn_command;     //!< sent straight_duration after the first stride boundary
  double straight_duration = 3.0;              //!< [s] only used with turn_command
  std::vector<TimedCommand> switches;          //!< further commands, in any order
  double duration = 30.0;                      //!< simulated time, start-up included [s]
  double trace_period = 0.0;                   //!< base_link trace sampling [s]; 0: no trace
  bool stop_on_fall = true;
  /// Called after every physics step (e.g. to log joints); may be empty.
  std::function<void(const Simulator&)> on_step;

  Status validate() const;
};

/// One sample of the base_link trajectory.
struct TracePoint {
  double t = 0.0;    //!< [s]
  double x = 0.0;    //!< world [m]
  double y = 0.0;    //!< world [m]
  double yaw = 0.0;  //!< unwrapped [rad]
};

/// What a GaitExperiment measured.
///
/// The measurement window starts at the beginning of the second stride run
/// with the measured command (the last one sent; without any, the gait file's):
/// the first stride with a command is a transient (stride 1 is the amplitude
/// ramp; a stride after a command change still carries the old motion), and is
/// left out. The window ends with the run (at the fall, if the run stops there).
struct GaitMetrics {
  bool fell = false;
  double fall_time = 0.0;  //!< [s]
  std::string fall_reason;
  bool window_reached = false;     //!< false: the run ended before the window began
  double window_start = 0.0;       //!< [s]
  double window_end = 0.0;         //!< [s]
  int strides = 0;                 //!< stride boundaries inside the window
  GaitCommand command;             //!< the measured command (as the controller applied it)
  double forward_speed = 0.0;      //!< mean of the base_link velocity along its heading [m/s]
  double lateral_speed = 0.0;      //!< mean of the base_link velocity to its left [m/s]
  double yaw_rate = 0.0;           //!< unwrapped yaw change / window length [rad/s]
  double power = 0.0;              //!< electrical energy / window length (Eq. 4, regeneration rule) [W]
  double energy = 0.0;             //!< [J]
  double cost_of_transport = 0.0;  //!< power / (m g forward_speed) [-]; NaN when forward_speed <= 0
  double distance = 0.0;           //!< path length of base_link in the ground plane [m]
  double forward_distance = 0.0;   //!< displacement along the heading at the window start [m]
  double lateral_drift = 0.0;  //!< largest distance from the line through the window-start pose along its heading [m]
  double max_displacement = 0.0;   //!< largest distance from the window-start position [m] (a turn in place's drift)
  double max_yaw_deviation = 0.0;  //!< largest |yaw - yaw at the window start| [rad] (Eq. 5's max(yaw))
  double max_tilt = 0.0;           //!< largest angle of the trunk's z axis from the vertical [rad]
  double sim_time = 0.0;           //!< simulated time of the run [s]
  double wall_time = 0.0;          //!< [s]
};

struct GaitRunResult {
  GaitMetrics metrics;
  std::vector<TracePoint> trace;  //!< every trace_period from t = 0 (empty when trace_period is 0)
};

/// Runs @p experiment. Fails (naming the problem) on bad input, not on a fall.
Status runGaitExperiment(const GaitExperiment& experiment, GaitRunResult* result);

/// Eq. 5 of the paper, cost = (1 + max(yaw)) / (1 + V)^3, with V = forward_speed
/// (negative speeds count as 0) and max(yaw) = min(max_yaw_deviation, pi) (a heading
/// lost by more than half a turn is lost). A run that fell, or never reached its
/// window, costs 5 + 5 (1 - t_fall / duration), more than any upright run (at most
/// 1 + pi) and less the later it fell.
double gaitCost(const GaitMetrics& metrics, double duration);

/// The paper's range-of-motion grid (Section III-A): f in {2.5, 3.0, 3.5, 4.0,
/// 4.5, 4.74} Hz, DY in {-0.12, -0.10, ..., 0.12} m.
std::vector<double> rangeOfMotionFrequencies();
std::vector<double> rangeOfMotionTurnGains();

/// The range-of-motion values of @p gait's parameter: the paper's DY grid for the trot, and 13 values
/// evenly over the control domain (0 in the middle) for the other gaits.
std::vector<double> rangeOfMotionValues(Gait gait);

/// One run of a sweep.
struct SweepPoint {
  GaitCommand command;  //!< the swept command (after the straight trot)
  GaitRunResult result;
};

/// Runs @p base once per (f, value) of the grid with initial_command = the trot (f, 0) and
/// turn_command = @p gait at (f, value) (its parameter: gaitParameter()), on @p jobs threads (results
/// in grid order, f major). @p progress (may be empty) is called after each run (from the worker
/// threads, serialised).
Status runGaitSweep(const GaitExperiment& base, Gait gait, const std::vector<double>& frequencies,
                    const std::vector<double>& values, int jobs,
                    const std::function<void(const SweepPoint&, int done, int total)>& progress,
                    std::vector<SweepPoint>* points);

/// The Fig. 4/5 trends of issue 4 checked on a sweep, per gait and frequency over the upright runs,
/// with the response the yaw rate (trot, turn) or the lateral speed (sidestep): the sign of the
/// response is that of the gait's parameter; |response| grows with |parameter| on each side; and
/// over all pairs of runs at one f with different |response|, the faster one draws more power and,
/// for the trot, is slower (forward speed).
struct SweepTrends {
  int runs = 0;
  int falls = 0;
  int sign_violations = 0;      //!< runs with parameter != 0 whose response has the other sign
  int monotony_violations = 0;  //!< neighbouring parameters on one side with |response| not growing
  int pairs = 0;                //!< run pairs compared for speed and power
  int speed_violations = 0;     //!< trot pairs where the faster-turning run is faster
  int power_violations = 0;     //!< pairs where the faster-responding run draws less power
};
SweepTrends checkSweepTrends(const std::vector<SweepPoint>& points);

}  // namespace llama_experiments
