#pragma once

#include <cstdint>
#include <string>

#include "llama_world/scenario.h"

namespace sbmpo_planner {

/// The map a global planner plans on (our stand-in for costmap_2d, which Debian does not package):
/// an occupancy grid in a frame, with a version that changes whenever the grid does.
class Costmap {
 public:
  /// Replaces the grid; bumps version().
  void update(llama_world::OccupancyGrid grid, std::string frame_id) {
    grid_ = std::move(grid);
    frame_id_ = std::move(frame_id);
    ++version_;
  }
  const llama_world::OccupancyGrid& grid() const { return grid_; }
  const std::string& frameId() const { return frame_id_; }
  std::uint64_t version() const { return version_; }
  bool empty() const { return grid_.width <= 0 || grid_.height <= 0; }

 private:
  llama_world::OccupancyGrid grid_;
  std::string frame_id_ = "map";
  std::uint64_t version_ = 0;
};

}  // namespace sbmpo_planner
