#pragma once

#include <gtest/gtest.h>

#include <memory>
#include <string>
#include <vector>

#include "llama_world/scenario.h"
#include "sbmpo_planner/planner.h"

namespace sbmpo_planner {
namespace test {

/// A typed option from its name (e.g. parsed(cost, parseCostKind)); a bad name fails the test.
template <class E>
E parsed(const std::string& text, Status (*parse)(const std::string&, E*)) {
  E e{};
  const Status s = parse(text, &e);
  EXPECT_TRUE(s.ok()) << s.error;
  return e;
}

/// A scenario of the given bounds and obstacles, rasterised like the simulator does.
inline OccupancyGrid makeGrid(double x_min, double x_max, double y_min, double y_max, double res,
                              const std::vector<llama_world::Obstacle>& obstacles = {}) {
  llama_world::Scenario s;
  s.bounds = {x_min, x_max, y_min, y_max};
  s.resolution = res;
  s.obstacles = obstacles;
  return llama_world::rasterize(s);
}

inline llama_world::Obstacle box(double x, double y, double sx, double sy, double yaw = 0.0) {
  llama_world::Obstacle o;
  o.type = llama_world::ObstacleType::kBox;
  o.x = x;
  o.y = y;
  o.size_x = sx;
  o.size_y = sy;
  o.yaw = yaw;
  return o;
}

inline llama_world::Obstacle cylinder(double x, double y, double r) {
  llama_world::Obstacle o;
  o.type = llama_world::ObstacleType::kCylinder;
  o.x = x;
  o.y = y;
  o.radius = r;
  return o;
}

/// A sampler returning a fixed list (for brute-force comparisons).
class ListSampler : public Sampler {
 public:
  explicit ListSampler(std::vector<GaitCommand> controls) : controls_(std::move(controls)) {}
  void sample(std::uint64_t /*key*/, std::vector<GaitCommand>* out) override { *out = controls_; }
  bool fixedSet() const override { return true; }
  int samplesPerExpansion() const override { return static_cast<int>(controls_.size()); }
  std::string name() const override { return "list"; }

 private:
  std::vector<GaitCommand> controls_;
};

inline std::shared_ptr<const Model> analyticModel() { return std::make_shared<AnalyticModel>(); }

inline std::unique_ptr<Planner> makePlanner(const PlannerParams& params,
                                            std::shared_ptr<const Model> model = analyticModel()) {
  std::unique_ptr<Planner> planner;
  const Status s = Planner::create(params, std::move(model), &planner);
  if (!s.ok()) return nullptr;
  return planner;
}

/// True when the inflated footprint touches an occupied cell at any of @p per_stride poses
/// along every stride of @p plan (exact rectangle test, far denser than the planner's checks).
inline bool planCollides(const Plan& plan, const Model& model, const OccupancyGrid& grid, const FootprintParams& fp,
                         int per_stride = 200) {
  Pose2D from = plan.start;
  for (const PlannedStride& s : plan.strides) {
    for (int k = 0; k <= per_stride; ++k) {
      const Eigen::Vector3d o =
          strideOffset(s.prediction, s.duration, static_cast<double>(k) / per_stride, model.propagation());
      const double c = std::cos(from.yaw), sn = std::sin(from.yaw);
      const Pose2D pose{from.x + c * o.x() - sn * o.y(), from.y + sn * o.x() + c * o.y(), from.yaw + o.z()};
      if (footprintCollidesExact(grid, fp, pose)) return true;
    }
    from = s.end;
  }
  return false;
}

/// Largest pose error between the plan's stride ends and the model re-propagated from the start.
inline double repropagationError(const Plan& plan, const Model& model) {
  Pose2D s = plan.start;
  double worst = 0.0;
  for (const PlannedStride& p : plan.strides) {
    s = model.propagate(s, p.control).end;
    worst = std::max({worst, std::abs(s.x - p.end.x), std::abs(s.y - p.end.y), std::abs(wrapAngle(s.yaw - p.end.yaw))});
  }
  return worst;
}

}  // namespace test
}  // namespace sbmpo_planner
