#include "sbmpo_planner/distance_field.h"

#include <algorithm>
#include <cmath>
#include <cstddef>
#include <cstdint>
#include <limits>
#include <utility>
#include <vector>

namespace sbmpo_planner {
namespace {

// Wavefront steps: the 16 of a grid's axis, diagonal and knight moves. Integer weights per cell
// (157, 222 and 351: each at most the step's length, by less than 0.02 %) let a bucket queue
// (Dial's) replace the heap.
constexpr std::uint32_t kAxisWeight = 157;
constexpr std::uint32_t kDiagonalWeight = 222;
constexpr std::uint32_t kKnightWeight = 351;
constexpr std::uint32_t kFar = std::numeric_limits<std::uint32_t>::max();

struct Step {
  int di, dj;
  std::uint32_t weight;
};
constexpr int kStepCount = 16;
constexpr Step kSteps[kStepCount] = {
    {1, 0, kAxisWeight},     {0, 1, kAxisWeight},      {-1, 0, kAxisWeight},      {0, -1, kAxisWeight},
    {1, 1, kDiagonalWeight}, {-1, 1, kDiagonalWeight}, {-1, -1, kDiagonalWeight}, {1, -1, kDiagonalWeight},
    {2, 1, kKnightWeight},   {1, 2, kKnightWeight},    {-1, 2, kKnightWeight},    {-2, 1, kKnightWeight},
    {-2, -1, kKnightWeight}, {-1, -2, kKnightWeight},  {1, -2, kKnightWeight},    {2, -1, kKnightWeight}};

}  // namespace

void DistanceField::setMap(const CollisionChecker& checker, double cell) {
  const OccupancyGrid& g = checker.grid();
  const int k = std::max(1, static_cast<int>(std::lround(cell / g.resolution)));
  const int w = g.width, h = g.height;
  std::vector<std::uint8_t> full(static_cast<std::size_t>(w) * h);
  const std::vector<std::uint64_t>& masks = checker.masks();
  for (std::size_t i = 0; i < full.size(); ++i) full[i] = masks[i] == ~std::uint64_t{0};
  auto fullAt = [&](int x, int y) {
    return x < 0 || y < 0 || x >= w || y >= h || full[static_cast<std::size_t>(y) * w + x] != 0;
  };
  const int nx = (w + k - 1) / k, ny = (h + k - 1) / k;
  std::vector<std::uint8_t> blocked(static_cast<std::size_t>(nx) * ny);
  for (int cj = 0; cj < ny; ++cj) {
    for (int ci = 0; ci < nx; ++ci) {
      bool all = true;
      for (int y = cj * k - 1; all && y <= cj * k + k; ++y)
        for (int x = ci * k - 1; all && x <= ci * k + k; ++x) all = fullAt(x, y);
      blocked[static_cast<std::size_t>(cj) * nx + ci] = all;
    }
  }
  setCells(g.origin_x, g.origin_y, k * g.resolution, nx, ny, std::move(blocked));
}

void DistanceField::setCells(double x0, double y0, double cell, int nx, int ny, std::vector<std::uint8_t> cells) {
  x0_ = x0;
  y0_ = y0;
  cell_ = cell;
  inv_cell_ = 1.0 / cell;
  nx_ = nx;
  ny_ = ny;
  blocked_ = std::move(cells);
  const std::size_t corners = static_cast<std::size_t>(nx + 1) * (ny + 1);
  steps_.assign(corners, 0);
  for (int j = 0; j <= ny; ++j) {
    for (int i = 0; i <= nx; ++i) {
      std::uint16_t bits = 0;
      for (int k = 0; k < kStepCount; ++k) {
        const Step& st = kSteps[k];
        bool open;
        if (st.weight == kAxisWeight) {  // beside a free cell: the two cells the step runs between
          open = st.di != 0 ? !blocked(std::min(i, i + st.di), j - 1) || !blocked(std::min(i, i + st.di), j)
                            : !blocked(i - 1, std::min(j, j + st.dj)) || !blocked(i, std::min(j, j + st.dj));
        } else {  // across free cells: those holding the points a quarter and three quarters along
          auto cellAt = [&](double t) {
            return !blocked(static_cast<int>(std::floor(i + t * st.di)), static_cast<int>(std::floor(j + t * st.dj)));
          };
          open = cellAt(0.25) && cellAt(0.75);
        }
        if (open) bits = static_cast<std::uint16_t>(bits | (1u << k));
      }
      steps_[static_cast<std::size_t>(j) * (nx + 1) + i] = bits;
    }
  }
  bound_.assign(corners, kUnreachable);
  reached_ = 0;
}

void DistanceField::compute(const GoalRegion& goal) {
  const int stride = nx_ + 1;
  wave_.assign(bound_.size(), kFar);
  buckets_.resize(kKnightWeight + 1);
  for (auto& b : buckets_) b.clear();
  // Every corner within the goal radius plus sqrt(10) cells starts at 0 (the class comment).
  const double reach = goal.tolerance + std::sqrt(10.0) * cell_;
  const int i0 = std::max(0, static_cast<int>(std::floor((goal.x - reach - x0_) * inv_cell_)));
  const int i1 = std::min(nx_, static_cast<int>(std::ceil((goal.x + reach - x0_) * inv_cell_)));
  const int j0 = std::max(0, static_cast<int>(std::floor((goal.y - reach - y0_) * inv_cell_)));
  const int j1 = std::min(ny_, static_cast<int>(std::ceil((goal.y + reach - y0_) * inv_cell_)));
  std::size_t pending = 0;
  for (int j = j0; j <= j1; ++j) {
    for (int i = i0; i <= i1; ++i) {
      const double dx = x0_ + i * cell_ - goal.x, dy = y0_ + j * cell_ - goal.y;
      if (dx * dx + dy * dy > reach * reach) continue;
      const std::uint32_t v = static_cast<std::uint32_t>(j * stride + i);
      wave_[v] = 0;
      buckets_[0].push_back(v);
      ++pending;
    }
  }
  // A step's corner offset (the mask keeps every step inside the grid: off it, cells are blocked).
  std::int64_t offset[kStepCount];
  for (int s = 0; s < kStepCount; ++s) offset[s] = static_cast<std::int64_t>(kSteps[s].dj) * stride + kSteps[s].di;
  reached_ = 0;
  for (std::uint32_t d = 0; pending > 0; ++d) {
    std::vector<std::uint32_t>& bucket = buckets_[d % buckets_.size()];
    for (std::size_t n = 0; n < bucket.size(); ++n) {  // relaxations push to other buckets only
      const std::uint32_t v = bucket[n];
      --pending;
      if (wave_[v] != d) continue;  // a stale entry: reached cheaper since
      ++reached_;
      const std::uint16_t bits = steps_[v];
      for (int s = 0; s < kStepCount; ++s) {
        if (!((bits >> s) & 1u)) continue;
        const std::uint32_t u = static_cast<std::uint32_t>(v + offset[s]);
        const std::uint32_t nd = d + kSteps[s].weight;
        if (nd < wave_[u]) {
          wave_[u] = nd;
          buckets_[nd % buckets_.size()].push_back(u);
          ++pending;
        }
      }
    }
    bucket.clear();
  }
  const double unit = cell_ / kAxisWeight / kStepRatio;
  for (std::size_t v = 0; v < bound_.size(); ++v) bound_[v] = wave_[v] == kFar ? kUnreachable : wave_[v] * unit;
}

bool DistanceField::blocksAllOf(const DistanceField& other) const {
  if (!sameGrid(other)) return false;
  for (std::size_t i = 0; i < blocked_.size(); ++i)
    if (other.blocked_[i] && !blocked_[i]) return false;
  return true;
}

bool DistanceField::sameCells(const DistanceField& other) const {
  return sameGrid(other) && blocked_ == other.blocked_;
}

}  // namespace sbmpo_planner
