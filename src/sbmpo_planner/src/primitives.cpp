// Primitive generation: a control's stride in the frame of its start pose, with the poses the
// collision checks test, and the bound on cost per metre the heuristics use.
#include <algorithm>
#include <cmath>

#include "planner_impl.h"

namespace sbmpo_planner {

bool Planner::Impl::buildPrimitive(const GaitCommand& u, Primitive* p) {
  p->u = u;
  p->valid = false;
  p->samples_begin = static_cast<std::int32_t>(samples.size());
  p->samples_count = 0;
  if (!self.model_->domain().contains(u)) return false;
  p->prediction = self.model_->predict(u);
  const Stride st = self.model_->propagate(Pose2D{}, u, p->prediction);
  p->duration = st.duration;
  p->energy = st.energy;
  p->length = st.length;
  p->cost = self.cost_->stepCost(st);
  if (!(std::isfinite(p->cost) && p->cost > 0.0 && std::isfinite(st.length) && st.length > 0.0)) return false;
  const Eigen::Vector3d end = strideOffset(p->prediction, st.duration, 1.0, mode);
  p->ex = end.x();
  p->ey = end.y();
  p->dtheta = end.z();
  p->cos_dtheta = std::cos(p->dtheta);
  p->sin_dtheta = std::sin(p->dtheta);
  // Spacing of at most positionStep() along the path (length >= chord) and headingStep() in yaw.
  const int n = std::max(1, static_cast<int>(std::ceil(std::max(st.length / checker.positionStep(),
                                                                std::abs(p->dtheta) / checker.headingStep()))));
  p->reach = 0.0;
  // The end pose first: most colliding strides are caught there.
  for (int k = n; k >= 1; --k) {
    const Eigen::Vector3d o = k == n ? end : strideOffset(p->prediction, st.duration, static_cast<double>(k) / n, mode);
    samples.push_back({o.x(), o.y(), o.z()});
    p->reach = std::max(p->reach, std::hypot(o.x(), o.y()));
  }
  p->samples_count = n;
  p->valid = true;
  return true;
}

void Planner::Impl::buildFixedPrimitives() {
  const double res = checker.grid().resolution;
  if (fixed_count > 0 && prims_resolution == res) {
    prims.resize(fixed_count);
    return;
  }
  prims.clear();
  samples.clear();
  self.sampler_->sample(0, &controls);
  for (const GaitCommand& u : controls) {
    Primitive p;
    buildPrimitive(u, &p);
    prims.push_back(p);
  }
  fixed_count = prims.size();
  prims_resolution = res;
}

std::size_t Planner::Impl::fixedSampleCount() const {
  return fixed_count == 0
             ? 0
             : static_cast<std::size_t>(prims[fixed_count - 1].samples_begin + prims[fixed_count - 1].samples_count);
}

TurnBound Planner::Impl::turnBound() const {
  TurnBound b;
  if (!self.sampler_->fixedSet()) return b;
  b.offset = 0.0;
  for (std::size_t i = 0; i < fixed_count; ++i) {
    const Primitive& p = prims[i];
    const double chord = std::hypot(p.ex, p.ey);
    if (!p.valid || !(chord > 0.0)) continue;
    b.curvature = std::max(b.curvature, std::abs(p.dtheta) / chord);
    b.offset = std::max(b.offset, std::abs(std::atan2(p.ey, p.ex)));
  }
  return b;
}

double Planner::Impl::costPerMetre() {
  if (self.sampler_->fixedSet()) {
    // Exact for the search graph: every stride it contains is one of these.
    double w = kInf;
    for (std::size_t i = 0; i < fixed_count; ++i) {
      const Primitive& p = prims[i];
      const double chord = std::hypot(p.ex, p.ey);
      if (p.valid && chord > 0.0) w = std::min(w, p.cost / chord);
    }
    return std::isfinite(w) ? w : 0.0;
  }
  if (model_bound < 0.0) model_bound = self.cost_->costPerMetreLowerBound(*self.model_);
  return model_bound;
}

}  // namespace sbmpo_planner
