#include "stride_model/synthetic_source.h"

#include <cmath>

#include "stride_model/random.h"

namespace stride_model {

Eigen::Vector4d SyntheticRelation::steady(double f, double dy) const {
  const double omega = k_omega * f * dy;
  const double omega_ref = k_omega * f_ref * dy_ref;
  const double vx = k_v * stroke * f * (1.0 - c_turn * (omega / omega_ref) * (omega / omega_ref));
  const double vy = -c_drift * vx * omega;
  const double power = p0 + p_f * (f / f_ref) * (f / f_ref) + p_turn * std::sqrt(omega * omega + eps_omega * eps_omega);
  return {omega, vx, vy, power};
}

Status SyntheticStrideSource::run(const RunSpec& spec, const StrideSink& sink) {
  const SyntheticRelation& rel = relation_;
  Random rng(spec.seed);
  StrideRecord s;
  double time = rel.stand_time;
  Pose2D pose;
  std::uint32_t index = 0;
  Eigen::Vector4d previous = Eigen::Vector4d::Zero();
  bool have_previous = false;
  std::uint32_t since_change = 0;
  bool previous_was_startup = true;  // the first stride counts as the first after a start
  for (const Segment& seg : spec.segments) {
    const Eigen::Vector4d target = rel.steady(seg.command.f, seg.command.parameter());
    for (int k = 0; k < seg.strides; ++k, ++index) {
      Eigen::Vector4d mean = target;
      const bool startup = static_cast<int>(index) < spec.startup_strides;
      if (startup) {
        mean(1) *= static_cast<double>(index + 1) / static_cast<double>(spec.startup_strides + 1);
      } else if (k == 0 && have_previous) {
        mean = 0.5 * (previous + target);
      }
      s.startup = startup;
      since_change = (startup || k == 0 || previous_was_startup) ? 0 : since_change + 1;
      previous_was_startup = startup;
      s.strides_since_change = since_change;
      s.index = index;
      s.f = seg.command.f;
      s.dy = seg.command.dy;
      s.gait = seg.command.gait;
      s.yaw = seg.command.yaw;
      s.lateral = seg.command.lateral;
      s.duration = (1.0 + rel.noise_duration * rng.normal()) / seg.command.f;
      s.omega = mean(0) + rel.noise_omega * rng.normal();
      s.vx = mean(1) * (1.0 + rel.noise_vx * rng.normal());
      s.vy = mean(2) + rel.noise_vy * rng.normal();
      s.mean_power = mean(3) * (1.0 + rel.noise_power * rng.normal());
      s.energy = s.mean_power * s.duration;
      s.start_pose = pose;
      // Body-frame mean velocity of the start pose, integrated at the mid-stride heading.
      const double heading = pose.yaw + 0.5 * s.omega * s.duration;
      const double dx = s.vx * s.duration, dyl = s.vy * s.duration;
      pose.x += std::cos(heading) * dx - std::sin(heading) * dyl;
      pose.y += std::sin(heading) * dx + std::cos(heading) * dyl;
      pose.yaw = std::remainder(pose.yaw + s.omega * s.duration, 2.0 * M_PI);
      s.end_pose = pose;
      s.start_time = time;
      time += s.duration;
      const Status st = sink(s);
      if (!st.ok()) return st;
      previous = mean;
      have_previous = true;
    }
  }
  return Status::success();
}

}  // namespace stride_model
