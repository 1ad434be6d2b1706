#include "llama_bullet_sim/stride_tracker.h"

#include <algorithm>
#include <cmath>

namespace llama_bullet_sim {

double wrapAngle(double a) {
  a = std::remainder(a, 2.0 * M_PI);
  return a <= -M_PI ? a + 2.0 * M_PI : a;
}

std::optional<StrideRecord> StrideTracker::update(double time, const Pose2D& pose, int stride_index,
                                                  const llama_controller::GaitCommand& active, bool startup,
                                                  double power, double dt) {
  std::optional<StrideRecord> finished;
  if (open_) {
    yaw_change_ += wrapAngle(pose.yaw - last_yaw_);
    last_yaw_ = pose.yaw;
  }
  if (!seen_index_) {
    seen_index_ = true;
    last_index_ = stride_index;
  } else if (stride_index != last_index_) {
    last_index_ = stride_index;
    if (open_) {
      StrideRecord r = current_;
      r.duration = time - r.start_time;
      r.end_pose = pose;
      if (r.duration > 0.0) {
        const double dx = pose.x - r.start_pose.x, dy = pose.y - r.start_pose.y;
        const double c = std::cos(r.start_pose.yaw), s = std::sin(r.start_pose.yaw);
        r.vx = (c * dx + s * dy) / r.duration;
        r.vy = (-s * dx + c * dy) / r.duration;
        r.omega = yaw_change_ / r.duration;
        r.mean_power = r.energy / r.duration;
      }
      finished = r;
    }
    // Index 0 means the controller stands (StartStopController): the stride closes, none opens.
    open_ = stride_index != 0;
    if (!open_) {
      has_previous_ = false;  // a stand: the next start is a change
      return finished;
    }
    current_ = StrideRecord();
    current_.index = stride_index;
    current_.startup = startup;
    current_.f = active.f;
    current_.dy = active.dy;
    current_.gait = active.gait;
    current_.yaw = active.yaw;
    current_.lateral = active.lateral;
    const bool same = has_previous_ && active == previous_;
    current_.strides_since_change = startup ? 0 : (same ? previous_since_change_ + 1 : 0);
    has_previous_ = !startup;
    previous_ = active;
    previous_since_change_ = current_.strides_since_change;
    current_.start_time = time;
    current_.start_pose = pose;
    yaw_change_ = 0.0;
    last_yaw_ = pose.yaw;
    if (first_start_ < 0.0) first_start_ = time;
  }
  if (open_) current_.energy += power * dt;
  return finished;
}

}  // namespace llama_bullet_sim
