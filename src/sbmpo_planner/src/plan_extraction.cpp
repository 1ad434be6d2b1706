// The plan of a finished search: the strides on the back-pointer path and how the search ended.
#include <string>
#include <vector>

#include "planner_impl.h"

namespace sbmpo_planner {

Plan Planner::Impl::extract(std::int32_t last, PlanStatus status, std::string message) const {
  Plan plan;
  plan.status = status;
  plan.message = std::move(message);
  plan.start = start;
  plan.goal = goal;
  std::vector<std::int32_t> chain;
  std::int32_t n = last;
  while (n != kStartNode && n >= 0 && chain.size() <= nodes.size()) {
    const std::int32_t e = nodes[n].best_edge;
    if (e < 0) break;
    if (edges[static_cast<size_t>(e)].prim >= 0) chain.push_back(e);
    n = edges[static_cast<size_t>(e)].from;
  }
  double prev_f = -1.0;  // the plan starts from a stand (or an unknown stride): no transition
  for (auto it = chain.rbegin(); it != chain.rend(); ++it) {
    const Edge& ed = edges[static_cast<size_t>(*it)];
    const Primitive& p = prims[static_cast<size_t>(ed.prim)];
    PlannedStride s;
    s.control = p.u;
    s.prediction = p.prediction;
    s.duration = p.duration;
    s.transition_energy = self.transitionEnergy(prev_f, p.u.f);
    s.energy = p.energy + s.transition_energy;
    s.length = p.length;
    s.cost = stepCost(p, ed.near) + self.transitionCost(prev_f, p.u.f);
    prev_f = p.u.f;
    s.end = ed.end;
    plan.cost += s.cost;
    plan.energy += s.energy;
    plan.distance += s.length;
    plan.duration += s.duration;
    plan.strides.push_back(s);
  }
  return plan;
}

Plan Planner::Impl::finish(SearchEnd end, std::size_t expansions) const {
  const Node& gn = nodes[kGoalNode];
  const std::string n = std::to_string(expansions) + " expansions";
  Plan plan;
  if (end == SearchEnd::kConverged && std::isfinite(gn.g)) {
    plan = extract(kGoalNode, PlanStatus::kExact, "goal reached, optimal over the search graph (" + n + ")");
  } else if (end == SearchEnd::kExhausted) {
    plan = extract(-1, PlanStatus::kNoPath, "goal unreachable: search space exhausted after " + n);
  } else {
    const bool deadline = end == SearchEnd::kDeadline;
    const std::string why = deadline ? "deadline passed" : "max_expansions reached";
    if (std::isfinite(gn.rhs)) {
      plan =
          extract(kGoalNode, PlanStatus::kApproximate, why + ": goal reached without proof of optimality (" + n + ")");
    } else if (self.params_.allow_approximate && best_partial >= 0) {
      plan = extract(best_partial, PlanStatus::kApproximate, why + ": path to the node nearest the goal (" + n + ")");
    } else {
      plan = extract(-1, deadline ? PlanStatus::kTimeout : PlanStatus::kNoPath,
                     why + " before reaching the goal (" + n + ")");
    }
  }
  plan.expansions = expansions;
  return plan;
}

}  // namespace sbmpo_planner
