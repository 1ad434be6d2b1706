#pragma once

#include <cstdint>
#include <optional>
#include <string>
#include <vector>

#include "llama_description/status.h"
#include "llama_world/goal_region.h"
#include "llama_world/pose.h"

namespace llama_world {

using llama_description::Status;

/// Axis-aligned world bounds [m].
struct Bounds {
  double x_min = 0.0, x_max = 0.0, y_min = 0.0, y_max = 0.0;
  bool contains(double x, double y) const { return x >= x_min && x <= x_max && y >= y_min && y <= y_max; }
};

enum class ObstacleType { kBox, kCylinder };

/// A static obstacle standing on the ground (z from 0 to height).
struct Obstacle {
  ObstacleType type = ObstacleType::kBox;
  double x = 0.0, y = 0.0;  //!< centre [m]
  double yaw = 0.0;         //!< box orientation [rad]
  double size_x = 0.0;      //!< box extent along its own x [m]
  double size_y = 0.0;      //!< box extent along its own y [m]
  double radius = 0.0;      //!< cylinder radius [m]
  double height = 1.0;      //!< [m]

  /// True when the point (px, py) lies inside the obstacle grown by @p inflation [m].
  bool contains(double px, double py, double inflation = 0.0) const;
};

/// Occupancy grid with ROS conventions: row-major, cell (0, 0) at the origin
/// corner, 0 = free, 100 = occupied, -1 = unknown.
struct OccupancyGrid {
  double resolution = 0.05;  //!< cell size [m]
  double origin_x = 0.0;     //!< world x of the lower-left corner of cell (0, 0) [m]
  double origin_y = 0.0;     //!< [m]
  int width = 0;             //!< cells along x
  int height = 0;            //!< cells along y
  std::vector<int8_t> data;  //!< width * height values

  bool cellInMap(int ix, int iy) const { return ix >= 0 && iy >= 0 && ix < width && iy < height; }
  int8_t at(int ix, int iy) const { return data[static_cast<size_t>(iy) * width + ix]; }
  /// Cell of a world point; beyond the map it is -1 or width (height) on that side, also for a huge or
  /// NaN coordinate (NaN: -1).
  void worldToCell(double x, double y, int* ix, int* iy) const;
  /// Occupied or unknown, or outside the map: not traversable.
  bool blocked(double x, double y) const;
};

/// A navigation scenario (DESIGN.md "Scenario" format).
struct Scenario {
  std::string name;
  std::string frame_id = "map";
  std::string file;  //!< where it was loaded from
  Bounds bounds;
  double resolution = 0.05;  //!< planning grid cell size [m]
  Pose2D start;
  GoalRegion goal;
  std::vector<Obstacle> obstacles;
  std::optional<OccupancyGrid> map;  //!< set when the scenario names a map_server map
};

/// The most cells a scenario's raster or a map image may have (10^8: 100 MB as an occupancy grid),
/// checked before anything is allocated.
constexpr double kMaxGridCells = 1e8;

/// Loads and validates a scenario file. Unknown keys, missing keys, bad values
/// and bad obstacles are errors naming the key or the entry ("obstacles[2]: ...").
/// @p scenario is unchanged on failure.
Status loadScenario(const std::string& file, Scenario* scenario);

/// Loads a map_server-style map (YAML with image, resolution, origin,
/// occupied_thresh, free_thresh, negate; the image must be PGM, P2 or P5).
Status loadMap(const std::string& yaml_file, OccupancyGrid* grid);

/// The scenario's occupancy grid: its map if it names one, otherwise its
/// bounds rasterised at its resolution with every obstacle marked (a cell is
/// occupied when its centre lies inside an obstacle grown by half a cell
/// diagonal, so no obstacle falls between cells).
OccupancyGrid rasterize(const Scenario& scenario);

/// Boxes of height @p height [m] covering the occupied cells (value 100) of
/// @p grid, one box per maximal run of occupied cells along a row, so that a
/// map scenario has the same walls in the physics world as on the map.
std::vector<Obstacle> mapObstacles(const OccupancyGrid& grid, double height);

}  // namespace llama_world
