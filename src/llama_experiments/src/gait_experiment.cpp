#include "llama_experiments/gait_experiment.h"

#include <algorithm>
#include <atomic>
#include <chrono>
#include <cmath>
#include <limits>
#include <mutex>
#include <thread>

namespace llama_experiments {

using llama_bullet_sim::createSimulation;
using llama_controller::Controller;
using llama_controller::RobotState;
using llama_world::wrapAngle;

namespace {

bool finite(const GaitCommand& c) {
  return std::isfinite(c.f) && std::isfinite(c.dy) && std::isfinite(c.yaw) && std::isfinite(c.lateral);
}

/// What a sweep of @p gait measures its parameter by: the yaw rate, or for the sidestep the lateral speed.
double response(Gait gait, const GaitMetrics& m) { return gait == Gait::kSidestep ? m.lateral_speed : m.yaw_rate; }

/// Accumulates the window metrics step by step.
class WindowMeter {
 public:
  void start(const Simulator& sim, double yaw) {
    open_ = true;
    t0_ = sim.time();
    e0_ = sim.energy();
    p0_ = last_ = sim.pose();
    yaw0_ = yaw;
  }
  bool open() const { return open_; }

  void update(const Simulator& sim, double yaw, int stride_boundaries) {
    const Pose2D p = sim.pose();
    const RobotState& st = sim.state();
    const Eigen::Vector3d v = st.base_linear_velocity;
    forward_sum_ += v.x() * std::cos(p.yaw) + v.y() * std::sin(p.yaw);
    lateral_sum_ += -v.x() * std::sin(p.yaw) + v.y() * std::cos(p.yaw);
    ++samples_;
    distance_ += std::hypot(p.x - last_.x, p.y - last_.y);
    last_ = p;
    const double dx = p.x - p0_.x, dy = p.y - p0_.y;
    m_.lateral_drift = std::max(m_.lateral_drift, std::abs(-dx * std::sin(p0_.yaw) + dy * std::cos(p0_.yaw)));
    m_.max_displacement = std::max(m_.max_displacement, std::hypot(dx, dy));
    m_.max_yaw_deviation = std::max(m_.max_yaw_deviation, std::abs(yaw - yaw0_));
    const double cos_tilt = (st.base_orientation * Eigen::Vector3d::UnitZ()).z();
    m_.max_tilt = std::max(m_.max_tilt, std::acos(std::clamp(cos_tilt, -1.0, 1.0)));
    m_.strides += stride_boundaries;
    yaw_ = yaw;
  }

  void finish(const Simulator& sim, GaitMetrics* out) const {
    if (!open_) return;
    const double length = sim.time() - t0_;
    out->window_reached = true;
    out->window_start = t0_;
    out->window_end = sim.time();
    out->strides = m_.strides;
    out->lateral_drift = m_.lateral_drift;
    out->max_displacement = m_.max_displacement;
    out->max_yaw_deviation = m_.max_yaw_deviation;
    out->max_tilt = m_.max_tilt;
    out->distance = distance_;
    const Pose2D p = sim.pose();
    out->forward_distance = (p.x - p0_.x) * std::cos(p0_.yaw) + (p.y - p0_.y) * std::sin(p0_.yaw);
    out->energy = sim.energy() - e0_;
    if (samples_ > 0) {
      out->forward_speed = forward_sum_ / samples_;
      out->lateral_speed = lateral_sum_ / samples_;
    }
    if (length > 0.0) {
      out->yaw_rate = (yaw_ - yaw0_) / length;
      out->power = out->energy / length;
    }
    const double weight = sim.world().totalMass() * sim.config().physics.gravity.norm();
    out->cost_of_transport = out->forward_speed > 0.0 ? out->power / (weight * out->forward_speed)
                                                      : std::numeric_limits<double>::quiet_NaN();
  }

 private:
  bool open_ = false;
  double t0_ = 0.0, e0_ = 0.0, yaw0_ = 0.0, yaw_ = 0.0;
  Pose2D p0_, last_;
  double forward_sum_ = 0.0, lateral_sum_ = 0.0, distance_ = 0.0;
  long samples_ = 0;
  GaitMetrics m_;  // running maxima and the stride count
};

}  // namespace

Status GaitExperiment::validate() const {
  if (!(std::isfinite(duration) && duration > 0.0))
    return Status::failure("duration must be a positive number of seconds");
  if (!(std::isfinite(straight_duration) && straight_duration >= 0.0)) {
    return Status::failure("straight_duration must be a non-negative number of seconds");
  }
  if (!(std::isfinite(trace_period) && trace_period >= 0.0)) {
    return Status::failure("trace_period must be a non-negative number of seconds");
  }
  if (initial_command && !finite(*initial_command)) return Status::failure("initial command must be finite");
  if (turn_command && !finite(*turn_command)) return Status::failure("turn command must be finite");
  for (const TimedCommand& c : switches) {
    if (!(std::isfinite(c.time) && c.time >= 0.0) || !finite(c.command)) {
      return Status::failure("switch commands need a finite time >= 0 and finite values");
    }
  }
  return sim.validate();
}

Status runGaitExperiment(const GaitExperiment& e, GaitRunResult* result) {
  Status s = e.validate();
  if (!s.ok()) return s;
  std::unique_ptr<Simulator> sim;
  s = createSimulation(e.sim, e.controller, &sim);
  if (!s.ok()) return s;
  const Controller& controller = *sim->controller();

  GaitRunResult out;
  GaitCommand measured = controller.activeCommand();
  if (e.initial_command) measured = sim->setCommand(*e.initial_command);
  bool turn_sent = !e.turn_command;
  std::vector<TimedCommand> switches = e.switches;
  std::stable_sort(switches.begin(), switches.end(),
                   [](const TimedCommand& a, const TimedCommand& b) { return a.time < b.time; });
  size_t next_switch = 0;
  int first_index = -1;  // first stride run with the measured command
  int last_index = controller.strideIndex();
  double yaw = sim->pose().yaw, last_yaw = yaw;  // unwrapped
  double next_trace = 0.0;
  WindowMeter window;
  auto trace = [&]() {
    if (e.trace_period <= 0.0 || sim->time() < next_trace - 1e-12) return;
    const Pose2D p = sim->pose();
    out.trace.push_back({sim->time(), p.x, p.y, yaw});
    next_trace += e.trace_period;
  };
  trace();

  const long steps = static_cast<long>(std::ceil(e.duration / sim->timeStep() - 1e-9));
  const auto wall0 = std::chrono::steady_clock::now();
  while (sim->stepCount() < steps) {
    if (!turn_sent && sim->firstStrideStart() >= 0.0 &&
        sim->time() >= sim->firstStrideStart() + e.straight_duration - 1e-9) {
      measured = sim->setCommand(*e.turn_command);
      turn_sent = true;
      first_index = -1;
    }
    while (next_switch < switches.size() && sim->firstStrideStart() >= 0.0 &&
           sim->time() >= sim->firstStrideStart() + switches[next_switch].time - 1e-9) {
      measured = sim->setCommand(switches[next_switch++].command);
      first_index = -1;
      window = WindowMeter();
    }
    sim->step();
    const Pose2D p = sim->pose();
    yaw += wrapAngle(p.yaw - last_yaw);
    last_yaw = p.yaw;
    const int index = controller.strideIndex();
    const int boundaries = index - last_index;
    last_index = index;
    if (turn_sent && first_index < 0 && index >= 1 && controller.activeCommand() == measured) first_index = index;
    if (window.open()) {
      window.update(*sim, yaw, boundaries);
    } else if (first_index >= 0 && index >= first_index + 1) {
      window.start(*sim, yaw);
    }
    trace();
    if (e.on_step) e.on_step(*sim);
    if (sim->fallen() && e.stop_on_fall) break;
  }
  GaitMetrics& m = out.metrics;
  window.finish(*sim, &m);
  m.command = measured;
  m.fell = sim->fallen();
  m.fall_time = sim->fall().time;
  m.fall_reason = sim->fall().reason;
  m.sim_time = sim->time();
  m.wall_time = std::chrono::duration<double>(std::chrono::steady_clock::now() - wall0).count();
  *result = std::move(out);
  return Status::success();
}

double gaitCost(const GaitMetrics& m, double duration) {
  if (m.fell || !m.window_reached) {
    const double t = m.fell ? m.fall_time : m.sim_time;
    return 5.0 + 5.0 * (1.0 - std::clamp(t / duration, 0.0, 1.0));
  }
  const double v = std::max(0.0, m.forward_speed);
  const double yaw = std::min(m.max_yaw_deviation, M_PI);
  return (1.0 + yaw) / std::pow(1.0 + v, 3);
}

std::vector<double> rangeOfMotionFrequencies() { return {2.5, 3.0, 3.5, 4.0, 4.5, 4.74}; }

std::vector<double> rangeOfMotionTurnGains() {
  std::vector<double> dy;
  for (int k = -6; k <= 6; ++k) dy.push_back(0.02 * k);
  return dy;
}

std::vector<double> rangeOfMotionValues(Gait gait) {
  if (gait == Gait::kTrot) return rangeOfMotionTurnGains();  // the paper's grid, exactly
  const llama_controller::Bounds b = llama_controller::gaitParameter(gait).bounds;
  std::vector<double> values;
  for (int k = -6; k <= 6; ++k) values.push_back(b.max * k / 6.0);
  return values;
}

Status runGaitSweep(const GaitExperiment& base, Gait gait, const std::vector<double>& frequencies,
                    const std::vector<double>& values, int jobs,
                    const std::function<void(const SweepPoint&, int done, int total)>& progress,
                    std::vector<SweepPoint>* points) {
  if (jobs < 1) return Status::failure("jobs must be at least 1");
  if (!llama_world::isGait(gait)) return Status::failure("the sweep needs one of the gaits");
  if (frequencies.empty() || values.empty()) return Status::failure("the sweep needs frequencies and values");
  std::vector<SweepPoint> grid;
  for (double f : frequencies) {
    for (double value : values) grid.push_back({GaitCommand::of(gait, f, value), {}});
  }
  const int total = static_cast<int>(grid.size());
  std::atomic<int> next{0};
  std::mutex mutex;
  int done = 0;
  Status error;
  auto work = [&]() {
    for (int i = next++; i < total; i = next++) {
      GaitExperiment e = base;
      e.initial_command = GaitCommand{grid[i].command.f, 0.0};
      e.turn_command = grid[i].command;
      const Status s = runGaitExperiment(e, &grid[i].result);
      std::lock_guard<std::mutex> lock(mutex);
      if (!s.ok() && error.ok()) error = s;
      ++done;
      if (progress && s.ok()) progress(grid[i], done, total);
    }
  };
  std::vector<std::thread> threads;
  for (int j = 1; j < std::min(jobs, total); ++j) threads.emplace_back(work);
  work();
  for (std::thread& t : threads) t.join();
  if (!error.ok()) return error;
  *points = std::move(grid);
  return Status::success();
}

SweepTrends checkSweepTrends(const std::vector<SweepPoint>& points) {
  SweepTrends t;
  std::vector<std::pair<Gait, double>> groups;  // (gait, f)
  for (const SweepPoint& p : points) {
    const std::pair<Gait, double> g(p.command.gait, p.command.f);
    if (std::find(groups.begin(), groups.end(), g) == groups.end()) groups.push_back(g);
  }
  for (const auto& [gait, f] : groups) {
    std::vector<const SweepPoint*> up;
    for (const SweepPoint& p : points) {
      if (p.command.gait != gait || p.command.f != f) continue;
      ++t.runs;
      const GaitMetrics& m = p.result.metrics;
      if (m.fell || !m.window_reached) {
        ++t.falls;
        continue;
      }
      up.push_back(&p);
      const double value = p.command.parameter();
      if (value != 0.0 && (response(gait, m) > 0.0) != (value > 0.0)) ++t.sign_violations;
    }
    for (int side : {1, -1}) {
      std::vector<const SweepPoint*> branch;
      for (const SweepPoint* p : up) {
        if (side * p->command.parameter() >= 0.0) branch.push_back(p);
      }
      std::sort(branch.begin(), branch.end(), [](const SweepPoint* a, const SweepPoint* b) {
        return std::abs(a->command.parameter()) < std::abs(b->command.parameter());
      });
      for (size_t i = 1; i < branch.size(); ++i) {
        if (std::abs(response(gait, branch[i]->result.metrics)) <=
            std::abs(response(gait, branch[i - 1]->result.metrics))) {
          ++t.monotony_violations;
        }
      }
    }
    for (size_t i = 0; i < up.size(); ++i) {
      for (size_t j = i + 1; j < up.size(); ++j) {
        const GaitMetrics& a = up[i]->result.metrics;
        const GaitMetrics& b = up[j]->result.metrics;
        if (std::abs(response(gait, a)) == std::abs(response(gait, b))) continue;
        const GaitMetrics& slow = std::abs(response(gait, a)) < std::abs(response(gait, b)) ? a : b;
        const GaitMetrics& fast = &slow == &a ? b : a;
        ++t.pairs;
        // Fig. 5b: turning costs forward speed. Only the trot moves forward.
        if (gait == Gait::kTrot && fast.forward_speed > slow.forward_speed) ++t.speed_violations;
        if (fast.power < slow.power) ++t.power_violations;
      }
    }
  }
  return t;
}

}  // namespace llama_experiments
