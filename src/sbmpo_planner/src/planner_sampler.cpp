// The planner's sampler, made from its params (the turns sampler's frequency found here).
#include <cmath>
#include <limits>

#include "sbmpo_planner/planner.h"
#include "search_graph.h"

namespace sbmpo_planner {

double cheapestStraightFrequency(const Model& model, const CostFunction& cost, const ControlDomain& domain) {
  constexpr int kSteps = 1000;
  const double dy = 0.5 * (domain.dy_min + domain.dy_max);
  double best_f = domain.f_max, best_cost = kInf, best_energy = kInf;
  for (int i = 0; i <= kSteps; ++i) {
    const GaitCommand u{domain.f_min + (domain.f_max - domain.f_min) * i / kSteps, dy};
    if (!model.domain().contains(u)) continue;
    const Stride st = model.propagate(Pose2D{}, u);
    const double chord = std::hypot(st.end.x, st.end.y);
    if (!(chord > 0.0)) continue;
    const double c = cost.stepCost(st) / chord, e = st.energy / chord;
    if (!(std::isfinite(c) && c > 0.0)) continue;
    // Equal within rounding (the distance cost is 1 per metre for every f): the cheaper in energy.
    const bool tie = best_cost < kInf && std::abs(c - best_cost) <= 1e-9 * best_cost;
    if ((c < best_cost && !tie) || (tie && e < best_energy)) {
      best_f = u.f;
      best_cost = std::min(c, best_cost);
      best_energy = e;
    }
  }
  return best_f;
}

Status makePlannerSampler(const PlannerParams& params, const Model& model, const CostFunction& cost,
                          const ControlDomain& domain, int n, std::unique_ptr<Sampler>* out) {
  double f = 0.0;
  if (params.sampler == SamplerKind::kTurns) {
    f = params.turn_frequency > 0.0 ? params.turn_frequency : cheapestStraightFrequency(model, cost, domain);
  }
  return makeSampler(params.sampler, domain, n, params.seed, out, f);
}

}  // namespace sbmpo_planner
