#pragma once

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <memory>
#include <vector>

#include "sbmpo_planner/collision.h"
#include "sbmpo_planner/cost.h"
#include "sbmpo_planner/heuristic.h"
#include "sbmpo_planner/turn_bound.h"

namespace sbmpo_planner {

/// A lower bound of the distance a trunk centre travels from a point to the goal region around the
/// obstacles: a wavefront (Dijkstra) from the goal over the corners of square cells, with the 16
/// axis, diagonal and knight steps of a grid, the cells where no trunk centre can ever be counting
/// as walls (the obstacle heuristic of grid planners, made admissible).
///
/// Why it is a lower bound. Let F be the plane minus the blocked cells (closed squares). A shortest
/// path in F bends only at corners of blocked cells, which are grid corners. A straight piece from a
/// corner u to a point q crosses cells whose corners hold a chain of steps from u (axis steps beside
/// a crossed cell, diagonal and knight steps across crossed cells; one step per row crossed where
/// the piece climbs more than half a row per column, knight and axis steps otherwise) ending at a
/// corner c between u and q in both coordinates, within sqrt(10) cells of q (q itself when q is a
/// corner). The chain is no longer than kStepRatio x |u - c| <= kStepRatio x |u - q|, and a step's
/// weight is at most its length. The wavefront starts at 0 from every corner within the goal radius
/// plus sqrt(10) cells, so at a corner v, bound(v) = wavefront(v) / kStepRatio <= shortest(v); a
/// point p of a free cell sees the cell's corners along straight lines inside it, so
/// lowerBound(p) = max over the cell's corners v of bound(v) - |p - v| <= shortest(p).
///
/// Inside a cell lowerBound() changes by at most the distance moved (a max of distances); between
/// cells it can step by a fraction of a cell (measured: docs/planner.md).
class DistanceField {
 public:
  /// The longest a shortest chain of steps is per metre of straight line: sqrt(1 + (sqrt 5 - 2)^2),
  /// between the axis and the knight directions.
  static constexpr double kStepRatio = 1.0274862967460157;
  static constexpr double kUnreachable = 1e9;  //!< [m] lowerBound() where the goal cannot be reached

  /// Cells of @p cell metres (rounded to a whole number of the map's cells, at least one) over the
  /// checker's map. A cell is blocked when no trunk centre can be anywhere in it: every map cell
  /// within one map cell of it is blocked for every heading (the one-cell margin covers the
  /// checker's positionStep() / 2 between checked poses). Outside the map counts as blocked.
  void setMap(const CollisionChecker& checker, double cell);
  /// The same from explicit cells (row-major, nx * ny, non-zero: blocked) with corner (x0, y0).
  void setCells(double x0, double y0, double cell, int nx, int ny, std::vector<std::uint8_t> cells);
  /// The wavefront from @p goal; lowerBound() answers for it.
  void compute(const GoalRegion& goal);

  /// <= the length of every path from (x, y) into the goal disc that stays out of the blocked
  /// cells [m]; kUnreachable where none exists; 0 outside the cells (no information).
  double lowerBound(double x, double y) const {
    Corner c;
    return locate(x, y, &c) ? boundIn(c) : 0.0;
  }

  /// max(@p floor, lowerBound(x, y)), without the square roots where the cell's corners cannot
  /// exceed @p floor (in open space, where the straight line is the better bound).
  double atLeast(double x, double y, double floor) const {
    Corner c;
    if (!locate(x, y, &c)) return floor;
    const std::size_t v = c.v, up = v + static_cast<std::size_t>(nx_ + 1);
    if (std::max(std::max(bound_[v], bound_[v + 1]), std::max(bound_[up], bound_[up + 1])) <= floor) return floor;
    return std::max(floor, boundIn(c));
  }

  double cellSize() const { return cell_; }
  int width() const { return nx_; }
  int height() const { return ny_; }
  bool blocked(int ix, int iy) const {
    return ix < 0 || iy < 0 || ix >= nx_ || iy >= ny_ || blocked_[static_cast<std::size_t>(iy) * nx_ + ix] != 0;
  }
  /// The same cells (geometry and blocked ones) as @p other.
  bool sameCells(const DistanceField& other) const;
  /// The same geometry as @p other, and every cell blocked there is blocked here: a wavefront over
  /// @p other's cells is a lower bound here too.
  bool blocksAllOf(const DistanceField& other) const;
  /// Corners the last compute() reached.
  std::size_t reached() const { return reached_; }

 private:
  /// A point's cell: its lower-left corner's index and the point's offsets in it [cells].
  struct Corner {
    std::size_t v;
    double u, w;
  };
  bool locate(double x, double y, Corner* c) const {
    const double fx = (x - x0_) * inv_cell_, fy = (y - y0_) * inv_cell_;
    if (!(fx >= 0.0 && fy >= 0.0 && fx < nx_ && fy < ny_)) return false;
    const int i = static_cast<int>(fx), j = static_cast<int>(fy);
    *c = {static_cast<std::size_t>(j) * (nx_ + 1) + i, fx - i, fy - j};
    return true;
  }
  /// lowerBound() in the cell of @p c: the best of its corners less the distance to each.
  double boundIn(const Corner& c) const {
    const std::size_t v = c.v, up = v + static_cast<std::size_t>(nx_ + 1);
    const double u = c.u, w = c.w;
    const double b =
        std::max(std::max(bound_[v] - cell_ * std::sqrt(u * u + w * w),
                          bound_[v + 1] - cell_ * std::sqrt((1.0 - u) * (1.0 - u) + w * w)),
                 std::max(bound_[up] - cell_ * std::sqrt(u * u + (1.0 - w) * (1.0 - w)),
                          bound_[up + 1] - cell_ * std::sqrt((1.0 - u) * (1.0 - u) + (1.0 - w) * (1.0 - w))));
    if (b >= 0.5 * kUnreachable) return kUnreachable;
    return b > 0.0 ? b : 0.0;
  }
  bool sameGrid(const DistanceField& other) const {
    return x0_ == other.x0_ && y0_ == other.y0_ && cell_ == other.cell_ && nx_ == other.nx_ && ny_ == other.ny_;
  }

  double x0_ = 0.0, y0_ = 0.0, cell_ = 1.0, inv_cell_ = 1.0;
  int nx_ = 0, ny_ = 0;
  std::vector<std::uint8_t> blocked_;
  /// Per corner, bit k set when step k (kSteps in distance_field.cpp) runs beside a free cell (axis
  /// steps) or across free cells only (diagonal and knight steps).
  std::vector<std::uint16_t> steps_;
  std::vector<double> bound_;  //!< per corner (row-major, (nx + 1) x (ny + 1)) [m]
  std::vector<std::uint32_t> wave_;
  std::vector<std::vector<std::uint32_t>> buckets_;
  std::size_t reached_ = 0;
};

/// max(distance to the goal disc around the geodesic heuristic's walls (the straight one without
/// walls), DistanceField::lowerBound()) x cost_per_metre: the exact distance around a few large
/// walls, raised where other obstacles stand between a state and the goal. Admissible: both are
/// lower bounds of the distance a trunk centre travels, and every stride the planner accepts keeps
/// the centre out of the field's blocked cells and costs at least cost_per_metre per metre.
class ObstacleHeuristic : public Heuristic {
 public:
  ObstacleHeuristic(const GoalRegion& goal, double cost_per_metre, const DistanceField* field,
                    std::unique_ptr<GeodesicHeuristic> geodesic = nullptr, const TurnBound& turn = TurnBound())
      : goal_(goal), w_(cost_per_metre), field_(field), geodesic_(std::move(geodesic)), turn_(turn) {}
  double costToGo(const Pose2D& s) const override { return costToGo(s, std::cos(s.yaw), std::sin(s.yaw)); }
  double costToGo(const Pose2D& s, double cos_yaw, double sin_yaw) const override {
    const double dx = goal_.x - s.x, dy = goal_.y - s.y;
    const double d = (geodesic_ ? geodesic_->distanceToGoal(s.x, s.y) : std::sqrt(dx * dx + dy * dy)) - goal_.tolerance;
    const double b = std::max(field_->atLeast(s.x, s.y, d), turn_.length(dx, dy, cos_yaw, sin_yaw, goal_.tolerance));
    return b > 0.0 ? w_ * b : 0.0;
  }

 private:
  GoalRegion goal_;
  double w_;
  const DistanceField* field_;
  std::unique_ptr<GeodesicHeuristic> geodesic_;
  TurnBound turn_;
};

}  // namespace sbmpo_planner
