// The training run of the profile-guided build of sbmpo_planner_core (CMake option SBMPO_PGO,
// docs/planner.md "A profile-guided build"): plans on problems it generates with a fixed seed,
// cylinder fields and walls with a gap, neither the bundled scenarios nor planner_quality.py's
// held-out ones, with each given config and both costs, ten times each. Repairs (replan()) are left
// out: with them in the mix, solve() gained less (docs/planner.md). Only its profile counts; it
// prints one line per problem.
//
// Usage: pgo_train CONFIG.yaml...
#include <cmath>
#include <cstdio>
#include <random>
#include <string>
#include <vector>

#include "sbmpo_planner/params.h"
#include "sbmpo_planner/plan_io.h"
#include "sbmpo_planner/planner.h"
#include "sbmpo_planner/stride_model_adapter.h"

using namespace sbmpo_planner;
using llama_world::Obstacle;
using llama_world::ObstacleType;
using llama_world::Scenario;

namespace {

Scenario emptyProblem(std::mt19937* rng) {
  Scenario sc;
  sc.bounds = {-2.0, 24.0, -8.0, 8.0};
  sc.resolution = 0.05;
  sc.start = {0.0, 0.0, 0.0};
  sc.goal.x = 21.0;
  sc.goal.y = std::uniform_real_distribution<double>(-2.0, 2.0)(*rng);
  sc.goal.tolerance = 0.5;
  return sc;
}

Obstacle cylinder(double x, double y, double r) {
  Obstacle o;
  o.type = ObstacleType::kCylinder;
  o.x = x;
  o.y = y;
  o.radius = r;
  return o;
}

/// Cylinders of 0.3-0.45 m at least 1.7 m apart, clear of the start and the goal.
Scenario field(std::mt19937* rng) {
  Scenario sc = emptyProblem(rng);
  sc.name = "field";
  std::uniform_real_distribution<double> ux(1.5, 20.5), uy(-6.0, 6.0), ur(0.3, 0.45);
  for (int tries = 0; sc.obstacles.size() < 22 && tries < 5000; ++tries) {
    const Obstacle c = cylinder(ux(*rng), uy(*rng), ur(*rng));
    bool ok =
        std::hypot(c.x - sc.start.x, c.y - sc.start.y) > 2.0 && std::hypot(c.x - sc.goal.x, c.y - sc.goal.y) > 2.0;
    for (const Obstacle& o : sc.obstacles) ok = ok && std::hypot(c.x - o.x, c.y - o.y) > 1.7;
    if (ok) sc.obstacles.push_back(c);
  }
  return sc;
}

/// A wall across the map with a 1.2-1.6 m gap.
Scenario wall(std::mt19937* rng) {
  Scenario sc = emptyProblem(rng);
  sc.name = "wall";
  const double x = std::uniform_real_distribution<double>(6.0, 14.0)(*rng);
  const double gap_y = std::uniform_real_distribution<double>(-4.0, 4.0)(*rng);
  const double gap = std::uniform_real_distribution<double>(1.2, 1.6)(*rng);
  for (int side : {-1, 1}) {
    const double inner = gap_y + side * 0.5 * gap, outer = side * 8.0;
    Obstacle o;
    o.type = ObstacleType::kBox;
    o.x = x;
    o.y = 0.5 * (inner + outer);
    o.size_x = 0.2;
    o.size_y = std::abs(outer - inner);
    sc.obstacles.push_back(o);
  }
  return sc;
}

}  // namespace

int main(int argc, char** argv) {
  if (argc < 2) {
    std::fprintf(stderr, "usage: pgo_train CONFIG.yaml...\n");
    return 2;
  }
  std::shared_ptr<const StrideModelAdapter> model;
  const Status loaded = StrideModelAdapter::load(defaultStrideModelFile(), Propagation::kPaper, &model);
  if (!loaded.ok()) {
    std::fprintf(stderr, "pgo_train: %s\n", loaded.error.c_str());
    return 1;
  }
  std::mt19937 rng(20261222);
  std::vector<Scenario> problems;
  for (int i = 0; i < 4; ++i) problems.push_back(field(&rng));
  for (int i = 0; i < 2; ++i) problems.push_back(wall(&rng));
  for (int a = 1; a < argc; ++a) {
    PlannerParams base;
    const Status read = loadPlannerParams(argv[a], &base);
    if (!read.ok()) {
      std::fprintf(stderr, "pgo_train: %s\n", read.error.c_str());
      return 1;
    }
    for (const Scenario& sc : problems) {
      for (const char* cost : {"energy", "distance"}) {
        PlannerParams p = base;
        parseCostKind(cost, &p.cost);  // "energy" or "distance", given here
        std::unique_ptr<Planner> planner;
        const Status made = Planner::create(p, model, &planner);
        if (!made.ok()) {
          std::fprintf(stderr, "pgo_train: %s\n", made.error.c_str());
          return 1;
        }
        const PlanningProblem pr = problemFromScenario(sc);
        planner->setMap(pr.grid);
        Plan plan;
        for (int rep = 0; rep < 10; ++rep) plan = planner->solve(pr.start, pr.goal);
        std::printf("%s %s %s: %s, %zu expansions\n", argv[a], sc.name.c_str(), cost, toString(plan.status),
                    plan.expansions);
      }
    }
  }
  return 0;
}
