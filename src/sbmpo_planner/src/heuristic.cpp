#include "sbmpo_planner/heuristic.h"

#include <algorithm>
#include <array>
#include <cstdint>
#include <cmath>
#include <limits>

namespace sbmpo_planner {
namespace {

/// Largest-area all-true rectangle of a row-major binary matrix (histogram method), in cells.
struct CellRect {
  int x0 = 0, y0 = 0, x1 = -1, y1 = -1;  // inclusive
  long area() const { return x1 < x0 ? 0 : static_cast<long>(x1 - x0 + 1) * (y1 - y0 + 1); }
};

CellRect largestRectangle(const std::vector<char>& m, int w, int h) {
  CellRect best;
  std::vector<int> heights(static_cast<size_t>(w), 0), stack;
  stack.reserve(static_cast<size_t>(w) + 1);
  for (int y = 0; y < h; ++y) {
    for (int x = 0; x < w; ++x) heights[static_cast<size_t>(x)] = m[static_cast<size_t>(y) * w + x] ? heights[static_cast<size_t>(x)] + 1 : 0;
    stack.clear();
    for (int x = 0; x <= w; ++x) {
      const int hx = x < w ? heights[static_cast<size_t>(x)] : 0;
      while (!stack.empty() && heights[static_cast<size_t>(stack.back())] >= hx) {
        const int top = heights[static_cast<size_t>(stack.back())];
        stack.pop_back();
        const int left = stack.empty() ? 0 : stack.back() + 1;
        const long area = static_cast<long>(top) * (x - left);
        if (top > 0 && area > best.area()) best = {left, y - top + 1, x - 1, y};
      }
      stack.push_back(x);
    }
  }
  return best;
}

bool allTrue(const std::vector<char>& m, int w, int x0, int y0, int x1, int y1) {
  for (int y = y0; y <= y1; ++y)
    for (int x = x0; x <= x1; ++x)
      if (!m[static_cast<size_t>(y) * w + x]) return false;
  return true;
}

}  // namespace

std::vector<Box2> extractWalls(const CollisionChecker& checker, double min_length, int max_count) {
  std::vector<Box2> walls;
  if (!checker.hasMap() || max_count <= 0) return walls;
  const OccupancyGrid& g = checker.grid();
  const int w = g.width, h = g.height;
  std::vector<char> region(static_cast<size_t>(w) * h), remaining;
  for (int y = 0; y < h; ++y)
    for (int x = 0; x < w; ++x) region[static_cast<size_t>(y) * w + x] = checker.cellMask(x, y) == ~std::uint64_t{0};
  remaining = region;
  const int min_cells = static_cast<int>(std::ceil(min_length / g.resolution));
  // A wall must also be thick enough to matter; thinner pieces only cost query time.
  const int min_thick = std::max(1, static_cast<int>(std::ceil(0.25 * min_length / g.resolution)));
  // The band along the map edge is blocked because the footprint would leave the map; pieces lying
  // only in it add nothing (paths cannot go there anyway) and are skipped.
  const int band = static_cast<int>(std::ceil(checker.reach() / g.resolution));
  // Seeds never lie in the band (they may grow into it).
  for (int y = 0; y < h; ++y)
    for (int x = 0; x < w; ++x)
      if (x < band || y < band || x >= w - band || y >= h - band) remaining[static_cast<size_t>(y) * w + x] = 0;
  std::vector<CellRect> kept;
  for (int iter = 0; iter < 4 * max_count + 8 && static_cast<int>(kept.size()) < max_count; ++iter) {
    CellRect r = largestRectangle(remaining, w, h);
    if (r.area() == 0) break;
    for (int y = r.y0; y <= r.y1; ++y)
      for (int x = r.x0; x <= r.x1; ++x) remaining[static_cast<size_t>(y) * w + x] = 0;
    // Grow back over the whole region (covered cells included) so that touching pieces overlap.
    for (bool grown = true; grown;) {
      grown = false;
      if (r.x0 > 0 && allTrue(region, w, r.x0 - 1, r.y0, r.x0 - 1, r.y1)) { --r.x0; grown = true; }
      if (r.x1 + 1 < w && allTrue(region, w, r.x1 + 1, r.y0, r.x1 + 1, r.y1)) { ++r.x1; grown = true; }
      if (r.y0 > 0 && allTrue(region, w, r.x0, r.y0 - 1, r.x1, r.y0 - 1)) { --r.y0; grown = true; }
      if (r.y1 + 1 < h && allTrue(region, w, r.x0, r.y1 + 1, r.x1, r.y1 + 1)) { ++r.y1; grown = true; }
    }
    const int sx = r.x1 - r.x0 + 1, sy = r.y1 - r.y0 + 1;
    bool duplicate = false;
    for (const CellRect& k : kept) duplicate |= r.x0 >= k.x0 && r.x1 <= k.x1 && r.y0 >= k.y0 && r.y1 <= k.y1;
    if (duplicate || std::max(sx, sy) < min_cells || std::min(sx, sy) < min_thick) continue;
    kept.push_back(r);
    const double shrink = 0.5 * g.resolution + 1e-9;  // positionStep() / 2
    walls.push_back({g.origin_x + r.x0 * g.resolution + shrink, g.origin_y + r.y0 * g.resolution + shrink,
                     g.origin_x + (r.x1 + 1) * g.resolution - shrink, g.origin_y + (r.y1 + 1) * g.resolution - shrink});
  }
  return walls;
}

GeodesicHeuristic::GeodesicHeuristic(const GoalRegion& goal, double cost_per_metre, const std::vector<Box2>& walls)
    : goal_(goal), w_(cost_per_metre) {
  // Walls that meet the goal disc would block the last straight piece into its centre.
  for (const Box2& b : walls) {
    const double dx = std::max({b.x_min - goal.x, 0.0, goal.x - b.x_max});
    const double dy = std::max({b.y_min - goal.y, 0.0, goal.y - b.y_max});
    if (std::hypot(dx, dy) > goal.tolerance) walls_.push_back(b);
  }
  auto inside_other = [this](double x, double y) {
    for (const Box2& b : walls_)
      if (x > b.x_min && x < b.x_max && y > b.y_min && y < b.y_max) return true;
    return false;
  };
  for (const Box2& b : walls_) {
    for (const Eigen::Vector2d& c : {Eigen::Vector2d(b.x_min, b.y_min), Eigen::Vector2d(b.x_max, b.y_min),
                                    Eigen::Vector2d(b.x_min, b.y_max), Eigen::Vector2d(b.x_max, b.y_max)}) {
      if (!inside_other(c.x(), c.y())) corners_.push_back(c);
    }
  }
  // Dijkstra from the goal centre over the visibility graph of the corners (dense, it is small).
  const size_t n = corners_.size();
  const double inf = std::numeric_limits<double>::infinity();
  corner_distance_.assign(n, inf);
  for (size_t i = 0; i < n; ++i) {
    if (visible(goal.x, goal.y, corners_[i].x(), corners_[i].y())) {
      corner_distance_[i] = std::hypot(goal.x - corners_[i].x(), goal.y - corners_[i].y());
    }
  }
  std::vector<char> done(n, 0);
  for (size_t iter = 0; iter < n; ++iter) {  // dense Dijkstra: n is a few dozen
    size_t u = n;
    for (size_t i = 0; i < n; ++i)
      if (!done[i] && (u == n || corner_distance_[i] < corner_distance_[u])) u = i;
    if (u == n || !std::isfinite(corner_distance_[u])) break;
    done[u] = 1;
    for (size_t v = 0; v < n; ++v) {
      if (done[v]) continue;
      const double d = corner_distance_[u] + (corners_[u] - corners_[v]).norm();
      if (d < corner_distance_[v] && visible(corners_[u].x(), corners_[u].y(), corners_[v].x(), corners_[v].y())) {
        corner_distance_[v] = d;
      }
    }
  }
  // Queries scan corners nearest the goal first and stop once no corner can do better.
  std::vector<size_t> order(n);
  for (size_t i = 0; i < n; ++i) order[i] = i;
  std::sort(order.begin(), order.end(), [this](size_t a, size_t b) { return corner_distance_[a] < corner_distance_[b]; });
  std::vector<Eigen::Vector2d> corners;
  std::vector<double> distance;
  for (size_t i : order) {
    if (!std::isfinite(corner_distance_[i])) continue;  // not reachable from the goal
    corners.push_back(corners_[i]);
    distance.push_back(corner_distance_[i]);
  }
  corners_ = std::move(corners);
  corner_distance_ = std::move(distance);
}

bool GeodesicHeuristic::visible(double ax, double ay, double bx, double by) const {
  // Liang-Barsky clip against each open rectangle: blocked when a piece of positive length of the
  // segment lies strictly inside one.
  const double dx = bx - ax, dy = by - ay;
  const double sx0 = std::min(ax, bx), sx1 = std::max(ax, bx), sy0 = std::min(ay, by), sy1 = std::max(ay, by);
  for (const Box2& b : walls_) {
    if (sx1 <= b.x_min || sx0 >= b.x_max || sy1 <= b.y_min || sy0 >= b.y_max) continue;  // boxes apart
    double t0 = 0.0, t1 = 1.0;
    bool outside = false;
    const double p[4] = {-dx, dx, -dy, dy};
    const double q[4] = {ax - b.x_min, b.x_max - ax, ay - b.y_min, b.y_max - ay};
    for (int k = 0; k < 4 && !outside; ++k) {
      if (p[k] == 0.0) {
        if (q[k] <= 0.0) outside = true;  // parallel and on or beyond the boundary line
      } else {
        const double t = q[k] / p[k];
        if (p[k] < 0.0) t0 = std::max(t0, t); else t1 = std::min(t1, t);
      }
    }
    if (outside || t1 - t0 <= 1e-12) continue;
    // The clipped piece may still run along the boundary: test its midpoint against the interior.
    const double tm = 0.5 * (t0 + t1), mx = ax + tm * dx, my = ay + tm * dy;
    if (mx > b.x_min && mx < b.x_max && my > b.y_min && my < b.y_max) return false;
  }
  return true;
}

double GeodesicHeuristic::distanceToGoal(double x, double y) const {
  const double direct = std::sqrt((x - goal_.x) * (x - goal_.x) + (y - goal_.y) * (y - goal_.y));
  if (walls_.empty() || visible(x, y, goal_.x, goal_.y)) return direct;
  // Corners in order of d(corner) + |p - corner|, a lower bound of the path through them: the first
  // visible one is the answer. The order is produced lazily (selection of the next smallest, ties
  // by index): the first or second corner is usually visible, so a full sort is wasted work.
  constexpr size_t kMaxCorners = 256;
  std::array<double, kMaxCorners> bound;
  const size_t n = std::min(corners_.size(), kMaxCorners);
  for (size_t i = 0; i < n; ++i) {
    const double dx = x - corners_[i].x(), dy = y - corners_[i].y();
    bound[i] = corner_distance_[i] + std::sqrt(dx * dx + dy * dy);
  }
  const double inf = std::numeric_limits<double>::infinity();
  double best = inf;
  for (size_t k = 0; k < n; ++k) {
    size_t i = 0;
    double bi = bound[0];
    for (size_t j = 1; j < n; ++j) {
      const bool less = bound[j] < bi;  // strict: ties keep the lower index
      i = less ? j : i;
      bi = less ? bound[j] : bi;
    }
    if (bi == inf) break;  // every corner tested
    if (visible(x, y, corners_[i].x(), corners_[i].y())) {
      best = bound[i];
      break;
    }
    bound[i] = inf;
  }
  // Unreachable around the walls (or a point inside one): the Euclidean bound still holds.
  return std::isfinite(best) ? best : direct;
}

double GeodesicHeuristic::costToGo(const State& s) const {
  const double d = distanceToGoal(s.x, s.y) - goal_.tolerance;
  return d > 0.0 ? w_ * d : 0.0;
}

}  // namespace sbmpo_planner
