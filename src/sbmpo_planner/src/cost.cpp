#include "sbmpo_planner/cost.h"

namespace sbmpo_planner {

Status makeCostFunction(const std::string& name, std::unique_ptr<CostFunction>* out) {
  if (name == "energy") {
    *out = std::make_unique<EnergyCost>();
  } else if (name == "distance") {
    *out = std::make_unique<DistanceCost>();
  } else {
    return Status::failure("cost must be 'energy' or 'distance', got '" + name + "'");
  }
  return Status::success();
}

}  // namespace sbmpo_planner
