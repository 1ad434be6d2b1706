#pragma once

#include <memory>
#include <string>

#include "sbmpo_planner/model.h"
#include "sbmpo_planner/options.h"
#include "sbmpo_planner/types.h"

namespace sbmpo_planner {

/// Edge cost g of Fig. 2: the cost of one stride.
class CostFunction {
 public:
  virtual ~CostFunction() = default;
  /// Cost of one stride; > 0 for every stride the planner takes.
  virtual double stepCost(const Stride& stride) const = 0;
  /// A lower bound of stepCost / (straight-line displacement of the stride) over every control of
  /// the model's domain [cost unit per metre]; the admissible heuristic multiplies it by distance.
  virtual double costPerMetreLowerBound(const Model& model) const = 0;
  /// "energy" or "distance".
  virtual std::string name() const = 0;
};

/// Eq. 1: the energy of a path is the sum of P t over its strides [J].
class EnergyCost : public CostFunction {
 public:
  double stepCost(const Stride& stride) const override { return stride.energy; }
  /// E / |d| = P t / |d| >= P / |v| because the displacement |d| never exceeds the distance |v| t
  /// travelled; the model bounds P / |v| from below (Model::energyPerMetreLowerBound()).
  double costPerMetreLowerBound(const Model& model) const override { return model.energyPerMetreLowerBound(); }
  std::string name() const override { return "energy"; }
};

/// Path length: the sum of the distances travelled per stride [m].
class DistanceCost : public CostFunction {
 public:
  double stepCost(const Stride& stride) const override { return stride.length; }
  /// A stride never travels less than its displacement.
  double costPerMetreLowerBound(const Model& /*model*/) const override { return 1.0; }
  std::string name() const override { return "distance"; }
};

std::unique_ptr<CostFunction> makeCostFunction(CostKind kind);

/// h of Fig. 2: an optimistic estimate of the cost from a state to the goal region.
class Heuristic {
 public:
  virtual ~Heuristic() = default;
  virtual double costToGo(const Pose2D& s) const = 0;
  /// The same, given the cosine and sine of s.yaw (the planner turns them stride by stride).
  virtual double costToGo(const Pose2D& s, double /*cos_yaw*/, double /*sin_yaw*/) const { return costToGo(s); }
};

/// (Euclidean distance to the goal disc) x (a lower bound of cost per metre): the idea of Eq. 2
/// with the goal region's radius subtracted. Admissible because every path into the disc covers at
/// least that distance and pays at least the bound per metre of displacement; consistent because
/// a stride's cost is at least the bound times its displacement and the distance to the disc
/// changes by at most that displacement (triangle inequality).
class GoalRegionHeuristic : public Heuristic {
 public:
  GoalRegionHeuristic(const GoalRegion& goal, double cost_per_metre) : goal_(goal), w_(cost_per_metre) {}
  double costToGo(const Pose2D& s) const override {
    const double d = std::sqrt((s.x - goal_.x) * (s.x - goal_.x) + (s.y - goal_.y) * (s.y - goal_.y)) - goal_.tolerance;
    return d > 0.0 ? w_ * d : 0.0;
  }
  double costPerMetre() const { return w_; }
  /// costToGo(s) < @p t for @p t > 0, without the square root: the distance to the centre against
  /// radius + t / w, squared. Errs towards true by a relative 1e-12 (callers test the exact value next).
  bool below(const Pose2D& s, double t) const {
    if (!(w_ > 0.0)) return true;
    const double dx = s.x - goal_.x, dy = s.y - goal_.y;
    const double reach = goal_.tolerance + t / w_;
    return dx * dx + dy * dy < reach * reach * (1.0 + 1e-12);
  }

 private:
  GoalRegion goal_;
  double w_;
};

/// h = 0 (Dijkstra); a reference for tests and benchmarks.
class ZeroHeuristic : public Heuristic {
 public:
  double costToGo(const Pose2D& /*s*/) const override { return 0.0; }
};

}  // namespace sbmpo_planner
