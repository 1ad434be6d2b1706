#include "sbmpo_planner/cost.h"

namespace sbmpo_planner {

std::unique_ptr<CostFunction> makeCostFunction(CostKind kind) {
  if (kind == CostKind::kDistance) return std::make_unique<DistanceCost>();
  return std::make_unique<EnergyCost>();
}

}  // namespace sbmpo_planner
