#include "sbmpo_planner/heuristic.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdint>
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
    for (int x = 0; x < w; ++x)
      heights[static_cast<size_t>(x)] = m[static_cast<size_t>(y) * w + x] ? heights[static_cast<size_t>(x)] + 1 : 0;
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
      if (r.x0 > 0 && allTrue(region, w, r.x0 - 1, r.y0, r.x0 - 1, r.y1)) {
        --r.x0;
        grown = true;
      }
      if (r.x1 + 1 < w && allTrue(region, w, r.x1 + 1, r.y0, r.x1 + 1, r.y1)) {
        ++r.x1;
        grown = true;
      }
      if (r.y0 > 0 && allTrue(region, w, r.x0, r.y0 - 1, r.x1, r.y0 - 1)) {
        --r.y0;
        grown = true;
      }
      if (r.y1 + 1 < h && allTrue(region, w, r.x0, r.y1 + 1, r.x1, r.y1 + 1)) {
        ++r.y1;
        grown = true;
      }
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

namespace {

/// A monotone stand-in for the angle of (dx, dy), in [0, 4): the point of |x| + |y| = 1 in that
/// direction walked counter-clockwise from +x (0) through +y (1), -x (2) and -y (3).
double pseudoAngle(double dx, double dy) {
  const double s = std::abs(dx) + std::abs(dy);
  if (s == 0.0) return 0.0;
  const double r = dy / s;
  if (dx >= 0.0) return dy >= 0.0 ? r : 4.0 + r;
  return 2.0 - r;
}

/// The direction of pseudo-angle @p p in [0, 4) (|dx| + |dy| = 1).
Eigen::Vector2d pseudoDirection(double p) {
  if (p < 1.0) return {1.0 - p, p};
  if (p < 3.0) return {-(1.0 - std::abs(2.0 - p)), 2.0 - p};
  return {1.0 - std::abs(p - 4.0), p - 4.0};
}

}  // namespace

VisibilityFan::VisibilityFan(double tx, double ty, const std::vector<Box2>& walls) : tx_(tx), ty_(ty) {
  std::vector<double> cuts;
  auto cut = [&](double x, double y) {
    if (x != tx || y != ty) cuts.push_back(pseudoAngle(x - tx, y - ty));
  };
  for (const Box2& b : walls)
    for (const double x : {b.x_min, b.x_max})
      for (const double y : {b.y_min, b.y_max}) cut(x, y);
  for (const Box2& a : walls)  // a's vertical sides across b's horizontal ones
    for (const Box2& b : walls)
      for (const double x : {a.x_min, a.x_max})
        for (const double y : {b.y_min, b.y_max})
          if (x >= b.x_min && x <= b.x_max && y >= a.y_min && y <= a.y_max) cut(x, y);
  std::sort(cuts.begin(), cuts.end());
  cuts.erase(std::unique(cuts.begin(), cuts.end()), cuts.end());
  if (cuts.empty()) cuts.push_back(0.0);
  const double inf = std::numeric_limits<double>::infinity();
  for (std::size_t k = 0; k < cuts.size(); ++k) {
    // The ray through the middle of the sector (the last one runs on past 4 to the first cut).
    const double next = k + 1 < cuts.size() ? cuts[k + 1] : cuts[0] + 4.0;
    double mid = 0.5 * (cuts[k] + next);
    if (mid >= 4.0) mid -= 4.0;
    const Eigen::Vector2d d = pseudoDirection(mid);
    Sector sec{cuts[k], 0.0, -1};
    double nearest = inf;
    for (const Box2& w : walls) {
      // Liang-Barsky on t >= 0: the wall's interior holds the ray over (t_in, t_out).
      double t_in = -inf, t_out = inf, at = 0.0;
      int axis = -1;
      bool misses = false;
      for (int a = 0; a < 2; ++a) {
        const double o = a == 0 ? tx : ty, v = a == 0 ? d.x() : d.y();
        const double lo = a == 0 ? w.x_min : w.y_min, hi = a == 0 ? w.x_max : w.y_max;
        if (v == 0.0) {
          misses |= !(o > lo && o < hi);
          continue;
        }
        const double enter = v > 0.0 ? lo : hi;
        const double t0 = (enter - o) / v, t1 = ((v > 0.0 ? hi : lo) - o) / v;
        if (t0 > t_in) {
          t_in = t0;
          axis = a;
          at = enter;
        }
        t_out = std::min(t_out, t1);
      }
      if (misses || !(t_out > std::max(t_in, 0.0))) continue;
      if (t_in <= 0.0) {  // the target is on this wall's boundary and the ray goes inside
        nearest = 0.0;
        sec.axis = 2;
      } else if (t_in < nearest) {
        nearest = t_in;
        sec.axis = axis;
        sec.at = at;
      }
    }
    sectors_.push_back(sec);
  }
}

std::size_t VisibilityFan::sectorOf(double p) const {
  const auto it =
      std::upper_bound(sectors_.begin(), sectors_.end(), p, [](double v, const Sector& s) { return v < s.start; });
  return it == sectors_.begin() ? sectors_.size() - 1 : static_cast<std::size_t>(it - sectors_.begin()) - 1;
}

bool VisibilityFan::seesIn(const Sector& k, double x, double y) const {
  switch (k.axis) {
    case 0:
      return (x - k.at) * (tx_ - k.at) >= 0.0;
    case 1:
      return (y - k.at) * (ty_ - k.at) >= 0.0;
    case 2:
      return false;
    default:
      return true;
  }
}

bool VisibilityFan::sees(double x, double y) const {
  const double dx = x - tx_, dy = y - ty_;
  if (dx == 0.0 && dy == 0.0) return true;
  return seesIn(sectors_[sectorOf(pseudoAngle(dx, dy))], x, y);
}

int VisibilityFan::squareVisibility(double x0, double y0, double x1, double y1) const {
  if (tx_ >= x0 && tx_ <= x1 && ty_ >= y0 && ty_ <= y1) return -1;
  // The square's directions: an interval of pseudo-angle between its corners' (convex, the target
  // outside), across 0 when the square meets the ray along +x; widened for the rounding of the
  // points' own pseudo-angles.
  const bool wraps = ty_ >= y0 && ty_ <= y1 && x1 > tx_;
  double lo = 8.0, hi = -8.0;
  for (const double x : {x0, x1})
    for (const double y : {y0, y1}) {
      double p = pseudoAngle(x - tx_, y - ty_);
      if (wraps && p < 2.0) p += 4.0;  // the corners above the ray continue past 4
      lo = std::min(lo, p);
      hi = std::max(hi, p);
    }
  lo -= 1e-9;
  hi += 1e-9;
  if (lo < 0.0) {
    lo += 4.0;
    hi += 4.0;
  }
  // The sectors cover [s0, s0 + 4) (the last one runs on to the first cut, 4 later): walk them from
  // the one holding lo until one ends past hi. The square wholly before a sector's side (or a sector
  // without one) counts as seen there, wholly beyond it (or a sector blocked at the target) as hidden.
  const std::size_t n = sectors_.size();
  const double s0 = sectors_[0].start;
  if (lo < s0) {
    lo += 4.0;
    hi += 4.0;
  } else if (lo >= s0 + 4.0) {
    lo -= 4.0;
    hi -= 4.0;
  }
  std::size_t k = sectorOf(lo >= 4.0 ? lo - 4.0 : lo);
  double turn = 0.0;  // 4 once the walk has passed the last sector
  bool seen = false, hidden = false;
  for (std::size_t steps = 0; steps < n; ++steps) {
    const Sector& sec = sectors_[k];
    if (sec.axis == -1) {
      seen = true;
    } else if (sec.axis == 2) {
      hidden = true;
    } else {
      const double side = (sec.axis == 0 ? tx_ : ty_) - sec.at;
      const double a = ((sec.axis == 0 ? x0 : y0) - sec.at) * side, b = ((sec.axis == 0 ? x1 : y1) - sec.at) * side;
      if (a >= 0.0 && b >= 0.0)
        seen = true;
      else if (a < 0.0 && b < 0.0)
        hidden = true;
      else
        return -1;
    }
    if (seen && hidden) return -1;
    const double end = (k + 1 < n ? sectors_[k + 1].start : s0 + 4.0) + turn;
    if (end > hi) break;
    if (k + 1 == n) {
      k = 0;
      turn += 4.0;
    } else {
      ++k;
    }
  }
  return seen ? 1 : 0;
}

GeodesicHeuristic::GeodesicHeuristic(const GoalRegion& goal, double cost_per_metre, const std::vector<Box2>& walls,
                                     const Box2& region)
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
    for (const double y : {b.y_min, b.y_max})
      for (const double x : {b.x_min, b.x_max})
        if (!inside_other(x, y)) corners_.emplace_back(x, y);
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
  std::sort(order.begin(), order.end(),
            [this](size_t a, size_t b) { return corner_distance_[a] < corner_distance_[b]; });
  std::vector<Eigen::Vector2d> corners;
  std::vector<double> distance;
  for (size_t i : order) {
    if (!std::isfinite(corner_distance_[i])) continue;  // not reachable from the goal
    corners.push_back(corners_[i]);
    distance.push_back(corner_distance_[i]);
  }
  corners_ = std::move(corners);
  corner_distance_ = std::move(distance);
  fans_.emplace_back(goal.x, goal.y, walls_);
  for (const Eigen::Vector2d& c : corners_) fans_.emplace_back(c.x(), c.y(), walls_);
  // The cell cache (see the header); at most 16 corners fit its masks.
  if (!walls_.empty() && !region.empty() && corners_.size() <= 16) {
    cache_x0_ = region.x_min;
    cache_y0_ = region.y_min;
    cache_nx_ = static_cast<int>(std::ceil((region.x_max - region.x_min) / kCacheCell));
    cache_ny_ = static_cast<int>(std::ceil((region.y_max - region.y_min) / kCacheCell));
    if (cache_nx_ > 0 && cache_ny_ > 0 && static_cast<long>(cache_nx_) * cache_ny_ <= (1L << 22)) {
      cells_.assign(static_cast<size_t>(cache_nx_) * cache_ny_, CellClass());
    } else {
      cache_nx_ = cache_ny_ = 0;
    }
  }
}

namespace {

/// Liang-Barsky: the part [*lo, *hi] of t in [0, 1] where a + t (b - a) lies in box @p b (empty
/// when *lo > *hi). False when the segment runs parallel to a side on or beyond its line (the open
/// box: a segment along a side is outside it).
bool clipSegment(double ax, double ay, double bx, double by, const Box2& b, double* lo, double* hi) {
  double t0 = 0.0, t1 = 1.0;
  const double p[4] = {-(bx - ax), bx - ax, -(by - ay), by - ay};
  const double q[4] = {ax - b.x_min, b.x_max - ax, ay - b.y_min, b.y_max - ay};
  for (int k = 0; k < 4; ++k) {
    if (p[k] == 0.0) {
      if (q[k] <= 0.0) return false;
    } else {
      const double t = q[k] / p[k];
      if (p[k] < 0.0)
        t0 = std::max(t0, t);
      else
        t1 = std::min(t1, t);
    }
  }
  *lo = t0;
  *hi = t1;
  return true;
}

/// Straight distance from (x, y) to the goal's centre [m].
double centreDistance(const GoalRegion& goal, double x, double y) {
  return std::sqrt((x - goal.x) * (x - goal.x) + (y - goal.y) * (y - goal.y));
}
}  // namespace

void GeodesicHeuristic::classifySquare(double x0, double y0, double size, CellClass* out) const {
  CellClass& c = *out;
  const double x1 = x0 + size, y1 = y0 + size;
  c.kind = CellKind::kExact;
  const int goal_visibility = fans_[0].squareVisibility(x0, y0, x1, y1);
  if (goal_visibility == 1) {
    c.kind = CellKind::kDirect;
  } else if (goal_visibility == 0) {
    // Corners in order of the least path through them from the cell (d(corner) + the distance from
    // the square to the corner). Once a corner visible from the whole cell is known, a corner whose
    // least path exceeds that corner's longest one can be the answer for no point of the cell: it
    // needs no test, and its visibility cannot leave the cell uncertified. The answer is the same
    // minimum (the corners left out are strictly dearer everywhere in the cell).
    const size_t n = corners_.size();
    std::array<double, 16> lower, upper;
    std::array<std::uint8_t, 16> order;
    for (size_t i = 0; i < n; ++i) {
      const double cx = corners_[i].x(), cy = corners_[i].y();
      const double nx = std::max(0.0, std::max(x0 - cx, cx - x1)), ny = std::max(0.0, std::max(y0 - cy, cy - y1));
      const double fx = std::max(std::abs(cx - x0), std::abs(cx - x1)),
                   fy = std::max(std::abs(cy - y0), std::abs(cy - y1));
      lower[i] = corner_distance_[i] + std::sqrt(nx * nx + ny * ny);
      upper[i] = corner_distance_[i] + std::sqrt(fx * fx + fy * fy);
      size_t k = i;  // insertion by lower bound, ties by index
      for (; k > 0 && lower[order[k - 1]] > lower[i]; --k) order[k] = order[k - 1];
      order[k] = static_cast<std::uint8_t>(i);
    }
    std::uint16_t mask = 0;
    bool certain = true;
    double best_upper = std::numeric_limits<double>::infinity();
    for (size_t k = 0; k < n && certain; ++k) {
      const size_t i = order[k];
      if (lower[i] > best_upper * (1.0 + 1e-12) + 1e-9) break;  // (a margin for the rounding of both bounds)
      const int v = fans_[1 + i].squareVisibility(x0, y0, x1, y1);
      if (v < 0) certain = false;
      if (v == 1) {
        mask = static_cast<std::uint16_t>(mask | (1u << i));
        best_upper = std::min(best_upper, upper[i]);
      }
    }
    if (certain) {
      c.kind = CellKind::kCorners;
      c.visible_corners = mask;
    }
  }
}

namespace {
/// A piece of positive length of the segment lies strictly inside the open rectangle @p b
/// (Liang-Barsky clip, then the clipped piece's midpoint against the interior, since the piece may
/// run along the boundary).
bool entersWall(double ax, double ay, double bx, double by, const Box2& b) {
  if (std::max(ax, bx) <= b.x_min || std::min(ax, bx) >= b.x_max || std::max(ay, by) <= b.y_min ||
      std::min(ay, by) >= b.y_max) {
    return false;  // boxes apart
  }
  double t0, t1;
  if (!clipSegment(ax, ay, bx, by, b, &t0, &t1) || t1 - t0 <= 1e-12) return false;
  const double tm = 0.5 * (t0 + t1), mx = ax + tm * (bx - ax), my = ay + tm * (by - ay);
  return mx > b.x_min && mx < b.x_max && my > b.y_min && my < b.y_max;
}
}  // namespace

bool GeodesicHeuristic::visible(double ax, double ay, double bx, double by) const {
  for (const Box2& b : walls_)
    if (entersWall(ax, ay, bx, by, b)) return false;
  return true;
}

std::vector<Eigen::Vector2d> GeodesicHeuristic::pathToGoal(double x, double y) const {
  std::vector<Eigen::Vector2d> path{Eigen::Vector2d(x, y)};
  // Each vertex hops to the goal centre when it sees it, else to the visible corner that realises
  // its distance (d(corner) + the hop's length least). d falls strictly at every hop, so no corner
  // comes twice; the bound on hops only guards against rounding.
  for (size_t hops = 0; hops < corners_.size(); ++hops) {
    const Eigen::Vector2d p = path.back();
    if (visible(p.x(), p.y(), goal_.x, goal_.y)) break;
    size_t next = corners_.size();
    double least = std::numeric_limits<double>::infinity();
    for (size_t i = 0; i < corners_.size(); ++i) {
      if (corners_[i] == p) continue;
      const double d = corner_distance_[i] + (corners_[i] - p).norm();
      if (d < least && visible(p.x(), p.y(), corners_[i].x(), corners_[i].y())) {
        least = d;
        next = i;
      }
    }
    if (next == corners_.size()) break;  // no way around the walls: the straight piece is the bound
    path.push_back(corners_[next]);
  }
  path.emplace_back(goal_.x, goal_.y);
  return path;
}

std::vector<Box2> wallsOnTheWay(const GoalRegion& goal, double x, double y, const std::vector<Box2>& candidates) {
  std::vector<char> taken(candidates.size(), 0);
  std::vector<Box2> chosen;
  // Every round takes at least one more wall or ends.
  for (size_t round = 0; round <= candidates.size(); ++round) {
    const std::vector<Eigen::Vector2d> path = GeodesicHeuristic(goal, 1.0, chosen).pathToGoal(x, y);
    bool more = false;
    for (size_t i = 0; i < candidates.size(); ++i) {
      if (taken[i]) continue;
      for (size_t k = 0; k + 1 < path.size() && !taken[i]; ++k) {
        if (entersWall(path[k].x(), path[k].y(), path[k + 1].x(), path[k + 1].y(), candidates[i])) taken[i] = 1;
      }
      more = more || taken[i];
    }
    if (!more) break;
    chosen.clear();
    for (size_t i = 0; i < candidates.size(); ++i)
      if (taken[i]) chosen.push_back(candidates[i]);
  }
  return chosen;
}

double GeodesicHeuristic::distanceToGoal(double x, double y) const {
  if (walls_.empty()) return centreDistance(goal_, x, y);  // (what the exact query returns without walls)
  if (cache_nx_ > 0 && x >= cache_x0_ && y >= cache_y0_) {
    const int ix = static_cast<int>((x - cache_x0_) * (1.0 / kCacheCell));
    const int iy = static_cast<int>((y - cache_y0_) * (1.0 / kCacheCell));
    if (ix < cache_nx_ && iy < cache_ny_) {
      // (Points on a cell's upper edges may land in the next cell up: its classification covers
      // its closed square, so the answer is the same.)
      const std::size_t index = static_cast<size_t>(iy) * cache_nx_ + ix;
      double x0 = cache_x0_ + ix * kCacheCell, y0 = cache_y0_ + iy * kCacheCell, size = kCacheCell;
      // Classified on first use, counted with the cells or with the quarters.
      auto once = [&](CellClass* c, std::size_t* classified, std::size_t* certified) {
        if (c->kind != CellKind::kUnknown) return;
        classifySquare(x0, y0, size, c);
        ++*classified;
        if (c->kind != CellKind::kExact) ++*certified;
      };
      CellClass* cell = &cells_[index];
      once(cell, &classified_, &certified_);
      // An uncertified cell: the quarter holding the point, down to kSplitLevels.
      for (int level = 0; cell->kind == CellKind::kExact && level < kSplitLevels; ++level) {
        std::size_t first = static_cast<std::size_t>(cell->quarters);
        if (cell->quarters < 0) {
          first = quarters_.size();
          cell->quarters = static_cast<std::int32_t>(first);
          quarters_.resize(first + 4);  // (may move the quarters: cell is not used again before it is reset)
        }
        size *= 0.5;
        const int qx = x >= x0 + size, qy = y >= y0 + size;
        x0 += qx * size;
        y0 += qy * size;
        if (x < x0 || x > x0 + size || y < y0 || y > y0 + size) break;  // (rounding): the exact query
        cell = &quarters_[first + static_cast<std::size_t>(2 * qy + qx)];
        once(cell, &quarters_classified_, &quarters_certified_);
      }
      const CellClass& c = *cell;
      if (c.kind == CellKind::kDirect) return centreDistance(goal_, x, y);
      if (c.kind == CellKind::kCorners) {
        const double inf = std::numeric_limits<double>::infinity();
        double best = inf;
        for (std::uint32_t m = c.visible_corners; m != 0; m &= m - 1) {
          const size_t i = static_cast<size_t>(__builtin_ctz(m));
          const double dx = x - corners_[i].x(), dy = y - corners_[i].y();
          best = std::min(best, corner_distance_[i] + std::sqrt(dx * dx + dy * dy));
        }
        return best < inf ? best : centreDistance(goal_, x, y);
      }
    }
  }
  return distanceToGoalExact(x, y);
}

double GeodesicHeuristic::distanceToGoalExact(double x, double y) const {
  const double direct = centreDistance(goal_, x, y);
  if (walls_.empty() || fans_[0].sees(x, y)) return direct;
  // The least d(corner) + |p - corner| over the visible corners. Corners are taken in order of a
  // lower bound of that sum without a square root (|p - corner| at least the larger coordinate
  // difference and their sum / sqrt 2, rounded down); a corner is scored, and tested for visibility,
  // only while its bound is below the best visible sum so far. The order is produced lazily
  // (selection of the next smallest): the first or second corner is usually the answer.
  constexpr size_t kMaxCorners = 256;
  constexpr double kOctagon = 0.7071067811865475 * (1.0 - 1e-12);
  std::array<double, kMaxCorners> bound;
  const size_t n = std::min(corners_.size(), kMaxCorners);
  for (size_t i = 0; i < n; ++i) {
    const double ax = std::abs(x - corners_[i].x()), ay = std::abs(y - corners_[i].y());
    bound[i] = corner_distance_[i] + (1.0 - 1e-12) * std::max(std::max(ax, ay), kOctagon * (ax + ay));
  }
  const double inf = std::numeric_limits<double>::infinity();
  double best = inf;
  for (size_t k = 0; k < n; ++k) {
    size_t i = 0;
    double bi = bound[0];
    for (size_t j = 1; j < n; ++j) {
      const bool less = bound[j] < bi;
      i = less ? j : i;
      bi = less ? bound[j] : bi;
    }
    if (!(bi < best)) break;  // no corner left can do better (or every corner was taken)
    bound[i] = inf;
    const double dx = x - corners_[i].x(), dy = y - corners_[i].y();
    const double through = corner_distance_[i] + std::sqrt(dx * dx + dy * dy);
    if (through < best && fans_[1 + i].sees(x, y)) best = through;
  }
  // Unreachable around the walls (or a point inside one): the Euclidean bound still holds.
  return std::isfinite(best) ? best : direct;
}

double GeodesicHeuristic::costToGo(const Pose2D& s) const {
  const double d = distanceToGoal(s.x, s.y) - goal_.tolerance;
  return d > 0.0 ? w_ * d : 0.0;
}

}  // namespace sbmpo_planner
