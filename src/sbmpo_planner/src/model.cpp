#include "sbmpo_planner/model.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <vector>

namespace sbmpo_planner {

Status ControlDomain::validate() const {
  if (!std::isfinite(f_min) || !std::isfinite(f_max) || !std::isfinite(dy_min) || !std::isfinite(dy_max)) {
    return Status::failure("control domain: bounds must be finite");
  }
  if (!(f_min > 0.0)) return Status::failure("control domain: f_min must be positive");
  if (!(f_min < f_max) || !(dy_min < dy_max)) return Status::failure("control domain: need min < max");
  return Status::success();
}

Eigen::Vector3d strideOffset(const Prediction& p, double duration, double s, Propagation mode) {
  const double t = s * duration;
  if (mode == Propagation::kPaper) {
    // The chord to the Eq. 6-8 end point, reached at s = 1; heading turns linearly.
    const double th_end = p.omega * duration;
    const double c = std::cos(th_end), sn = std::sin(th_end);
    return {s * (p.vx * c - p.vy * sn) * duration, s * (p.vx * sn + p.vy * c) * duration, p.omega * t};
  }
  // Integral over [0, t] of R(omega tau) (vx, vy): sin(w t)/w and (1 - cos(w t))/w, with their
  // series below |w t| = 1e-4 where the quotients lose precision.
  const double wt = p.omega * t;
  double sin_w, one_minus_cos_w;
  if (std::abs(wt) < 1e-4) {
    sin_w = t * (1.0 - wt * wt / 6.0);
    one_minus_cos_w = t * wt * (0.5 - wt * wt / 24.0);
  } else {
    sin_w = std::sin(wt) / p.omega;
    one_minus_cos_w = (1.0 - std::cos(wt)) / p.omega;
  }
  return {sin_w * p.vx - one_minus_cos_w * p.vy, one_minus_cos_w * p.vx + sin_w * p.vy, wt};
}

Stride Model::propagate(const Pose2D& s, const GaitCommand& u) const { return propagate(s, u, predict(u)); }

Stride Model::propagate(const Pose2D& s, const GaitCommand& u, const Prediction& p) const {
  Stride out;
  out.control = u;
  out.prediction = p;
  out.duration = 1.0 / u.f;
  out.energy = p.power * out.duration;
  out.length = p.speed() * out.duration;
  const Eigen::Vector3d d = strideOffset(p, out.duration, 1.0, propagation_);
  const double c = std::cos(s.yaw), sn = std::sin(s.yaw);
  out.end.x = s.x + c * d.x() - sn * d.y();
  out.end.y = s.y + sn * d.x() + c * d.y();
  out.end.yaw = wrapAngle(s.yaw + d.z());
  return out;
}

double Model::energyPerMetreLowerBound() const {
  constexpr int kN = 401;
  const ControlDomain& dom = domain();
  const double hf = (dom.f_max - dom.f_min) / (kN - 1), hd = (dom.dy_max - dom.dy_min) / (kN - 1);
  std::vector<double> e(static_cast<size_t>(kN) * kN);
  double lo = std::numeric_limits<double>::infinity();
  for (int i = 0; i < kN; ++i) {
    for (int j = 0; j < kN; ++j) {
      const Prediction p = predict({dom.f_min + i * hf, dom.dy_min + j * hd});
      const double v = p.speed();
      // A stride that does not move costs nothing per metre only if it also spends nothing;
      // treat zero speed as "no bound" (energy per metre unbounded above, never below).
      const double value = v > 0.0 ? p.power / v : std::numeric_limits<double>::infinity();
      e[static_cast<size_t>(i) * kN + j] = value;
      lo = std::min(lo, value);
    }
  }
  double slope_f = 0.0, slope_d = 0.0;
  for (int i = 0; i < kN; ++i) {
    for (int j = 0; j < kN; ++j) {
      const double v = e[static_cast<size_t>(i) * kN + j];
      if (!std::isfinite(v)) continue;
      if (i + 1 < kN && std::isfinite(e[static_cast<size_t>(i + 1) * kN + j]))
        slope_f = std::max(slope_f, std::abs(e[static_cast<size_t>(i + 1) * kN + j] - v) / hf);
      if (j + 1 < kN && std::isfinite(e[static_cast<size_t>(i) * kN + j + 1]))
        slope_d = std::max(slope_d, std::abs(e[static_cast<size_t>(i) * kN + j + 1] - v) / hd);
    }
  }
  // Every control lies within half a spacing of a grid node along each axis.
  const double margin = 2.0 * (slope_f * 0.5 * hf + slope_d * 0.5 * hd);
  if (!std::isfinite(lo)) return 0.0;
  return std::max(0.0, lo - margin);
}

Prediction AnalyticModel::predict(const GaitCommand& u) const {
  const AnalyticModelParams& m = params_;
  Prediction p;
  p.vx = m.a * u.f * (1.0 - m.b * u.dy * u.dy);
  p.vy = m.c * u.dy;
  p.omega = m.k * u.f * u.dy;
  p.power = m.p0 + m.p1 * u.f * u.f + m.p2 * u.f * u.dy * u.dy;
  return p;
}

}  // namespace sbmpo_planner
