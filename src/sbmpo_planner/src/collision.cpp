#include "sbmpo_planner/collision.h"

#include <algorithm>
#include <cmath>
#include <limits>

namespace sbmpo_planner {
namespace {

bool cellBlocked(const OccupancyGrid& g, int ix, int iy) { return !g.cellInMap(ix, iy) || g.at(ix, iy) != 0; }

/// Separating-axis test: the rectangle of half extents (a, b) centred at the origin with heading
/// phi against the axis-aligned square of half side h centred at (cx, cy).
bool rectangleMeetsSquare(double a, double b, double phi, double cx, double cy, double h) {
  const double c = std::abs(std::cos(phi)), s = std::abs(std::sin(phi));
  if (std::abs(cx) > h + a * c + b * s) return false;
  if (std::abs(cy) > h + a * s + b * c) return false;
  const double cp = std::cos(phi), sp = std::sin(phi);
  if (std::abs(cx * cp + cy * sp) > a + h * (c + s)) return false;
  if (std::abs(-cx * sp + cy * cp) > b + h * (c + s)) return false;
  return true;
}

/// Felzenszwalb-Huttenlocher 1-D squared Euclidean distance transform of f (n samples, unit
/// spacing, infinite = no source) into d; v and z are scratch of sizes n and n + 1. @pre f[0] finite.
void distanceTransform1d(const float* f, int n, float* d, int* v, float* z) {
  const float inf = std::numeric_limits<float>::infinity();
  auto meet = [f](int q, int p) {
    return ((f[q] + static_cast<float>(q) * q) - (f[p] + static_cast<float>(p) * p)) /
           (2.0f * static_cast<float>(q - p));
  };
  int k = 0;
  v[0] = 0;
  z[0] = -inf;
  z[1] = inf;
  for (int q = 1; q < n; ++q) {
    if (!std::isfinite(f[q])) continue;
    float s = meet(q, v[k]);
    while (s <= z[k]) s = meet(q, v[--k]);
    ++k;
    v[k] = q;
    z[k] = s;
    z[k + 1] = inf;
  }
  k = 0;
  for (int q = 0; q < n; ++q) {
    while (z[k + 1] < static_cast<float>(q)) ++k;
    const float dq = static_cast<float>(q - v[k]);
    d[q] = dq * dq + f[v[k]];
  }
}

}  // namespace

Status FootprintParams::validate() const {
  // Bounded so that the footprint's cell offsets stay small integers (LLAMA is about 1 m long).
  if (!(length > 0.0 && length <= 50.0)) return Status::failure("footprint: length must be in (0, 50] m");
  if (!(width > 0.0 && width <= 50.0)) return Status::failure("footprint: width must be in (0, 50] m");
  if (!(inflation >= 0.0 && inflation <= 10.0)) return Status::failure("footprint: inflation must be in [0, 10] m");
  return Status::success();
}

void Box2::extend(double x, double y) {
  if (empty()) {
    x_min = x_max = x;
    y_min = y_max = y;
    return;
  }
  x_min = std::min(x_min, x);
  x_max = std::max(x_max, x);
  y_min = std::min(y_min, y);
  y_max = std::max(y_max, y);
}

void Box2::extend(const Box2& o) {
  if (o.empty()) return;
  extend(o.x_min, o.y_min);
  extend(o.x_max, o.y_max);
}

Box2 Box2::grown(double margin) const {
  if (empty()) return *this;
  return {x_min - margin, y_min - margin, x_max + margin, y_max + margin};
}

CollisionChecker::CollisionChecker(const FootprintParams& footprint) : footprint_(footprint) {}

void CollisionChecker::buildOffsets(double resolution) {
  offsets_.clear();
  const double a0 = footprint_.halfLength(), b0 = footprint_.halfWidth();
  const double radius = std::hypot(a0, b0);
  // Headings of bin b are covered over [b w - m, (b + 1) w + m] with m = headingStep() / 2,
  // tested at kSub evenly spaced angles; rotating by at most half their spacing moves any point of
  // the footprint by at most radius * spacing / 2, which pads the rectangle.
  constexpr int kSub = 9;
  const double margin_angle = 0.25 * kBinWidth;
  const double span = kBinWidth + 2.0 * margin_angle;
  const double spacing = span / (kSub - 1);
  const double pad = radius * 0.5 * spacing;
  const double a = a0 + pad, b = b0 + pad;
  // A robot cell grown by positionStep()/2 = res/2 against an obstacle cell: squares of half side
  // res/2 + res/2 and res/2, i.e. centre offsets against one square of half side 1.5 res.
  const double h = 1.5 * resolution;
  reach_ = std::hypot(a, b) + 0.5 * resolution;
  // A robot cell's mask takes obstacle cells whose centre lies within hypot(a, b) + h sqrt(2) of
  // the robot cell's centre; a pose lies within resolution / sqrt(2) of that centre.
  mask_reach_ = std::hypot(a, b) + (h + 0.5 * resolution) * std::sqrt(2.0);
  const int range = static_cast<int>(std::ceil((std::hypot(a, b) + h) / resolution)) + 1;
  for (int dy = -range; dy <= range; ++dy) {
    for (int dx = -range; dx <= range; ++dx) {
      std::uint64_t mask = 0;
      for (int bin = 0; bin < kHeadingBins; ++bin) {
        const double lo = bin * kBinWidth - margin_angle;
        for (int k = 0; k < kSub; ++k) {
          if (rectangleMeetsSquare(a, b, lo + k * spacing, dx * resolution, dy * resolution, h)) {
            mask |= std::uint64_t{1} << bin;
            break;
          }
        }
      }
      if (mask != 0) offsets_.push_back({dx, dy, mask});
    }
  }
  offsets_resolution_ = resolution;
}

Status CollisionChecker::setMap(const OccupancyGrid& grid) {
  if (grid.width <= 0 || grid.height <= 0 || !(grid.resolution > 0.0) ||
      grid.data.size() != static_cast<size_t>(grid.width) * grid.height) {
    return Status::failure("occupancy grid is empty or inconsistent (width, height, data size, resolution)");
  }
  const Status fp = footprint_.validate();
  if (!fp.ok()) return fp;
  if (offsets_.empty() || offsets_resolution_ != grid.resolution) buildOffsets(grid.resolution);
  grid_ = grid;
  width_ = grid.width;
  height_ = grid.height;
  origin_x_ = grid.origin_x;
  origin_y_ = grid.origin_y;
  inv_res_ = 1.0 / grid.resolution;
  mask_.assign(static_cast<size_t>(width_) * height_, 0);
  // Only boundary cells of the blocked set (including the ring outside the map) need stamping: the
  // footprint is connected and covers its centre, so it cannot reach an obstacle's interior from a
  // free cell without crossing the obstacle's boundary. Blocked cells themselves are all-blocked.
  for (int iy = -1; iy <= height_; ++iy) {
    for (int ix = -1; ix <= width_; ++ix) {
      if (!cellBlocked(grid_, ix, iy)) continue;
      const bool in_map = grid_.cellInMap(ix, iy);
      if (in_map) mask_[static_cast<size_t>(iy) * width_ + ix] = ~std::uint64_t{0};
      const bool boundary = (grid_.cellInMap(ix - 1, iy) && !cellBlocked(grid_, ix - 1, iy)) ||
                            (grid_.cellInMap(ix + 1, iy) && !cellBlocked(grid_, ix + 1, iy)) ||
                            (grid_.cellInMap(ix, iy - 1) && !cellBlocked(grid_, ix, iy - 1)) ||
                            (grid_.cellInMap(ix, iy + 1) && !cellBlocked(grid_, ix, iy + 1));
      if (!boundary) continue;
      for (const Offset& o : offsets_) {
        const int cx = ix - o.dx, cy = iy - o.dy;
        if (cx >= 0 && cy >= 0 && cx < width_ && cy < height_) mask_[static_cast<size_t>(cy) * width_ + cx] |= o.mask;
      }
    }
  }
  buildClearance();
  return Status::success();
}

void CollisionChecker::buildClearance() {
  // Exact Euclidean distance (in cells) to the nearest cell with a non-zero mask; the map border
  // counts as such a cell just outside the map.
  const float inf = std::numeric_limits<float>::infinity();
  const int n = std::max(width_, height_) + 2;
  std::vector<float> f(static_cast<size_t>(n)), d(static_cast<size_t>(n)), z(static_cast<size_t>(n) + 1);
  std::vector<int> v(static_cast<size_t>(n));
  std::vector<float> cols(static_cast<size_t>(width_) * height_);
  for (int ix = 0; ix < width_; ++ix) {
    // Column with one border sample at each end.
    f[0] = 0.0f;
    for (int iy = 0; iy < height_; ++iy)
      f[static_cast<size_t>(iy) + 1] = mask_[static_cast<size_t>(iy) * width_ + ix] != 0 ? 0.0f : inf;
    f[static_cast<size_t>(height_) + 1] = 0.0f;
    distanceTransform1d(f.data(), height_ + 2, d.data(), v.data(), z.data());
    for (int iy = 0; iy < height_; ++iy) cols[static_cast<size_t>(iy) * width_ + ix] = d[static_cast<size_t>(iy) + 1];
  }
  clearance_.assign(static_cast<size_t>(width_) * height_, 0.0f);
  for (int iy = 0; iy < height_; ++iy) {
    f[0] = 0.0f;
    for (int ix = 0; ix < width_; ++ix) f[static_cast<size_t>(ix) + 1] = cols[static_cast<size_t>(iy) * width_ + ix];
    f[static_cast<size_t>(width_) + 1] = 0.0f;
    distanceTransform1d(f.data(), width_ + 2, d.data(), v.data(), z.data());
    for (int ix = 0; ix < width_; ++ix) {
      clearance_[static_cast<size_t>(iy) * width_ + ix] =
          static_cast<float>(std::sqrt(static_cast<double>(d[static_cast<size_t>(ix) + 1])) * grid_.resolution);
    }
  }
  // Float rounding of the stored distance is far below this margin.
  diagonal_ = grid_.resolution * M_SQRT2 + 1e-6;
}

double CollisionChecker::clearance(double x, double y) const {
  const int ix = static_cast<int>(std::floor((x - origin_x_) * inv_res_));
  const int iy = static_cast<int>(std::floor((y - origin_y_) * inv_res_));
  if (ix < 0 || iy < 0 || ix >= width_ || iy >= height_) return 0.0;
  return clearance_[static_cast<size_t>(iy) * width_ + ix];
}

bool CollisionChecker::blockedForAllHeadings(double x, double y) const {
  const int ix = static_cast<int>(std::floor((x - origin_x_) * inv_res_));
  const int iy = static_cast<int>(std::floor((y - origin_y_) * inv_res_));
  return cellMask(ix, iy) == ~std::uint64_t{0};
}

std::uint64_t CollisionChecker::cellMask(int ix, int iy) const {
  if (ix < 0 || iy < 0 || ix >= width_ || iy >= height_) return ~std::uint64_t{0};
  return mask_[static_cast<size_t>(iy) * width_ + ix];
}

bool footprintCollidesExact(const OccupancyGrid& grid, const FootprintParams& footprint, const Pose2D& pose) {
  const double a = footprint.halfLength(), b = footprint.halfWidth();
  const double reach = std::hypot(a, b);
  int ix0, iy0, ix1, iy1;
  grid.worldToCell(pose.x - reach, pose.y - reach, &ix0, &iy0);
  grid.worldToCell(pose.x + reach, pose.y + reach, &ix1, &iy1);
  const double h = 0.5 * grid.resolution;
  for (int iy = iy0; iy <= iy1; ++iy) {
    for (int ix = ix0; ix <= ix1; ++ix) {
      if (!cellBlocked(grid, ix, iy)) continue;
      const double cx = grid.origin_x + (ix + 0.5) * grid.resolution - pose.x;
      const double cy = grid.origin_y + (iy + 0.5) * grid.resolution - pose.y;
      if (rectangleMeetsSquare(a, b, pose.yaw, cx, cy, h)) return true;
    }
  }
  return false;
}

bool sameGeometry(const OccupancyGrid& a, const OccupancyGrid& b) {
  return a.width == b.width && a.height == b.height && a.resolution == b.resolution && a.origin_x == b.origin_x &&
         a.origin_y == b.origin_y;
}

Box2 changedRegion(const OccupancyGrid& before, const OccupancyGrid& after) {
  Box2 box;
  for (int iy = 0; iy < after.height; ++iy) {
    for (int ix = 0; ix < after.width; ++ix) {
      if ((before.at(ix, iy) != 0) == (after.at(ix, iy) != 0)) continue;
      box.extend(after.origin_x + ix * after.resolution, after.origin_y + iy * after.resolution);
      box.extend(after.origin_x + (ix + 1) * after.resolution, after.origin_y + (iy + 1) * after.resolution);
    }
  }
  return box;
}

Box2 gridBounds(const OccupancyGrid& grid) {
  return {grid.origin_x, grid.origin_y, grid.origin_x + grid.width * grid.resolution,
          grid.origin_y + grid.height * grid.resolution};
}

}  // namespace sbmpo_planner
