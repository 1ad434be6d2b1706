#include "llama_controller/trot_schedule.h"

#include <algorithm>
#include <cmath>

namespace llama_controller {
namespace {

// Steps of k * dt accumulate rounding; a boundary within this of the step time counts as reached.
constexpr double kTimeTolerance = 1e-9;

}  // namespace

TrotSchedule::TrotSchedule(double startup_duration, const GaitCommand& initial)
    : startup_duration_(startup_duration), initial_(initial), active_(initial) {}

void TrotSchedule::reset(double time) {
  active_ = initial_;
  has_pending_ = false;
  stride_index_ = 0;
  reset_time_ = time;
  stride_start_ = time + startup_duration_;
  phase_ = 0.0;
}

double TrotSchedule::nextBoundaryTime() const {
  return inStartup() ? reset_time_ + startup_duration_ : stride_start_ + 1.0 / active_.f;
}

void TrotSchedule::startStride(double start_time) {
  stride_start_ = start_time;
  ++stride_index_;
  if (has_pending_) {
    active_ = pending_;
    has_pending_ = false;
  }
}

int TrotSchedule::advance(double time) {
  int boundaries = 0;
  for (double next = nextBoundaryTime(); time >= next - kTimeTolerance; next = nextBoundaryTime()) {
    startStride(next);
    ++boundaries;
  }
  // Below 1 by construction; the tolerance can make it slightly negative just after a boundary.
  phase_ = inStartup() ? 0.0 : std::max(0.0, (time - stride_start_) * active_.f);
  return boundaries;
}

Status TrotSchedule::setCommand(const GaitCommand& command) {
  if (!std::isfinite(command.f) || !(command.f > 0.0) || !std::isfinite(command.dy)) {
    return Status::failure("stride command needs a finite f > 0 and a finite dy");
  }
  pending_ = command;
  has_pending_ = true;
  return Status::success();
}

}  // namespace llama_controller
