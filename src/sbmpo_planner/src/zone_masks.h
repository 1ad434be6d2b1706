#pragma once

#include <array>
#include <cstddef>
#include <cstdint>
#include <vector>

#include "sbmpo_planner/collision.h"

namespace sbmpo_planner {

/// The masks of the hard checker and of the keep-clear zone's side by side, so that testing a pose
/// against both loads one cache line, and their clearances likewise; indexed by
/// CollisionChecker::cellIndex() of either checker (they share the map).
struct ZoneMasks {
  std::vector<std::array<std::uint64_t, 2>> cells;
  std::vector<std::array<float, 2>> clearances;
  void build(const CollisionChecker& hard, const CollisionChecker& zone) {
    const std::size_t n = hard.masks().size();
    cells.resize(n);
    clearances.resize(n);
    for (std::size_t i = 0; i < n; ++i) {
      cells[i] = {hard.masks()[i], zone.masks()[i]};
      clearances[i] = {hard.clearances()[i], zone.clearances()[i]};
    }
  }
};

}  // namespace sbmpo_planner
