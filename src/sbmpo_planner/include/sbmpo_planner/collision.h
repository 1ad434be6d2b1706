#pragma once

#include <cmath>
#include <cstddef>
#include <cstdint>
#include <vector>

#include "llama_world/scenario.h"
#include "sbmpo_planner/types.h"

namespace sbmpo_planner {

using llama_world::OccupancyGrid;

/// The robot's footprint: a rectangle centred on the trunk, long side along the heading.
struct FootprintParams {
  double length = 0.7;     //!< along the heading [m] (Section II-B-1: 0.7 m x 0.4 m)
  double width = 0.4;      //!< across the heading [m]
  double inflation = 0.1;  //!< added on every side [m], a margin for tracking errors
  Status validate() const;
  double halfLength() const { return 0.5 * length + inflation; }
  double halfWidth() const { return 0.5 * width + inflation; }
};

/// World-axis box [m].
struct Box2 {
  double x_min = 0.0, y_min = 0.0, x_max = -1.0, y_max = -1.0;  //!< empty by default
  bool empty() const { return x_max < x_min || y_max < y_min; }
  bool intersects(const Box2& o) const {
    return !empty() && !o.empty() && x_min <= o.x_max && o.x_min <= x_max && y_min <= o.y_max && o.y_min <= y_max;
  }
  void extend(double x, double y);
  void extend(const Box2& o);
  Box2 grown(double margin) const;
};

/// Configuration-space collision checker over an occupancy grid.
///
/// For every grid cell it keeps a 64-bit mask, bit b set when the inflated footprint can touch an
/// occupied or unknown cell (or leave the map) for SOME position within the cell grown by
/// positionStep()/2 and SOME heading within heading bin b grown by headingStep()/2 on each side.
/// The masks are built once per map by stamping, around every obstacle boundary cell, the set of
/// cell offsets that the rotated footprint reaches (the Minkowski sum of obstacles and footprint,
/// one per heading bin, all bins at once through the masks).
///
/// Guarantee: if every pose of a continuous motion lies within positionStep()/2 and
/// headingStep()/2 of a pose for which blocked() is false, the footprint never touches an occupied
/// cell along the motion. Poses sampled at spacings of at most positionStep() and headingStep()
/// satisfy this, so checking them covers the whole stride.
class CollisionChecker {
 public:
  static constexpr int kHeadingBins = 64;

  explicit CollisionChecker(const FootprintParams& footprint = {});

  /// Builds the masks; the grid must be non-empty with a positive resolution.
  Status setMap(const OccupancyGrid& grid);
  bool hasMap() const { return width_ > 0; }
  const OccupancyGrid& grid() const { return grid_; }
  const FootprintParams& footprint() const { return footprint_; }

  /// Conservative pose test (see the class comment); outside the map is blocked.
  bool blocked(double x, double y, double theta) const {
    const std::ptrdiff_t i = cellIndex(x, y);
    return i < 0 || ((mask_[static_cast<size_t>(i)] >> headingBin(theta)) & 1u);
  }
  /// Row-major index (iy * width + ix) of the cell holding (x, y); -1 outside the map.
  std::ptrdiff_t cellIndex(double x, double y) const {
    // The bounds test on the scaled coordinates equals the one on floor()ed cells (the bounds are
    // integers), and truncation equals floor() once they are known non-negative: the same cell as
    // floor(), without its cost in the innermost loop of the planner (NaN counts as outside).
    const double fx = (x - origin_x_) * inv_res_, fy = (y - origin_y_) * inv_res_;
    if (!(fx >= 0.0 && fy >= 0.0 && fx < width_ && fy < height_)) return -1;
    return static_cast<std::ptrdiff_t>(static_cast<int>(fy)) * width_ + static_cast<int>(fx);
  }
  /// True when the pose (x, y) is blocked whatever the heading.
  bool blockedForAllHeadings(double x, double y) const;
  /// The c-space mask of a cell (for visualisation and tests); all ones outside the map.
  std::uint64_t cellMask(int ix, int iy) const;
  /// Every cell's mask and clearance, row by row (cell (ix, iy) at iy * width + ix).
  const std::vector<std::uint64_t>& masks() const { return mask_; }
  const std::vector<float>& clearances() const { return clearance_; }
  /// True when every pose whose position lies within @p radius of (x, y) is free whatever its
  /// heading: the distance from (x, y)'s cell centre to the nearest cell with a non-zero mask
  /// exceeds radius plus a cell diagonal. One lookup; lets strides in open space skip their poses.
  bool discFree(double x, double y, double radius) const {
    const int ix = static_cast<int>(std::floor((x - origin_x_) * inv_res_));
    const int iy = static_cast<int>(std::floor((y - origin_y_) * inv_res_));
    if (ix < 0 || iy < 0 || ix >= width_ || iy >= height_) return false;
    return clearance_[static_cast<size_t>(iy) * width_ + ix] > radius + diagonal_;
  }
  /// Distance from the cell centre of (x, y) to the nearest cell centre with a non-zero mask [m]
  /// (0 outside the map).
  double clearance(double x, double y) const;
  /// The margin discFree() adds: a cell diagonal [m].
  double cellDiagonal() const { return diagonal_; }

  /// Largest spacing between checked positions along a motion [m] (one grid cell).
  double positionStep() const { return grid_.resolution; }
  /// Largest heading change between checked poses [rad] (half a heading bin).
  double headingStep() const { return 0.5 * kBinWidth; }
  /// Distance from the trunk centre beyond which the footprint (with its margins) reaches no cell.
  double reach() const { return reach_; }
  /// Distance from a pose beyond which a changed map cell leaves blocked() at the pose unchanged:
  /// a cell's mask covers obstacle cells out to reach() plus the grown squares of the mask
  /// construction, and the pose may lie anywhere in its cell (more than reach()).
  double maskReach() const { return mask_reach_; }

  static int headingBin(double theta) {
    // +192 keeps the argument positive for |theta| < 3 pi so that truncation is floor().
    return static_cast<int>(theta * (kHeadingBins / (2.0 * M_PI)) + 3.0 * kHeadingBins) & (kHeadingBins - 1);
  }
  static constexpr double kBinWidth = 2.0 * M_PI / kHeadingBins;

 private:
  struct Offset {
    int dx, dy;
    std::uint64_t mask;
  };
  void buildOffsets(double resolution);
  void buildClearance();

  FootprintParams footprint_;
  OccupancyGrid grid_;
  std::vector<std::uint64_t> mask_;
  std::vector<float> clearance_;
  std::vector<Offset> offsets_;
  double offsets_resolution_ = 0.0;
  double origin_x_ = 0.0, origin_y_ = 0.0, inv_res_ = 1.0, reach_ = 0.0, mask_reach_ = 0.0, diagonal_ = 0.0;
  int width_ = 0, height_ = 0;
};

/// Exact test (for verification, not speed): does the inflated footprint at @p pose overlap an
/// occupied or unknown cell, or leave the map? Cells are closed squares.
bool footprintCollidesExact(const OccupancyGrid& grid, const FootprintParams& footprint, const Pose2D& pose);

/// True when @p a and @p b have the same size, origin and resolution.
bool sameGeometry(const OccupancyGrid& a, const OccupancyGrid& b);

/// World box of the cells whose traversability differs between two grids of the same geometry.
Box2 changedRegion(const OccupancyGrid& before, const OccupancyGrid& after);
/// The area the grid covers [m].
Box2 gridBounds(const OccupancyGrid& grid);

}  // namespace sbmpo_planner
