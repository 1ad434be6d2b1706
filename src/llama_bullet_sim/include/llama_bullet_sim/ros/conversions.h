#pragma once

#include <llama_msgs/PowerState.h>
#include <llama_msgs/StrideReport.h>
#include <nav_msgs/OccupancyGrid.h>
#include <visualization_msgs/MarkerArray.h>

#include <string>
#include <vector>

#include "llama_bullet_sim/scenario.h"
#include "llama_bullet_sim/simulator.h"

namespace llama_bullet_sim {

/// A finished stride as llama_msgs/StrideReport, stamped at its end (sim time).
llama_msgs::StrideReport toStrideReport(const StrideRecord& record, const std::string& frame_id = "odom");
/// The motors of one step as llama_msgs/PowerState.
llama_msgs::PowerState toPowerState(const PowerSample& power, double energy, double time);
nav_msgs::OccupancyGrid toOccupancyGrid(const OccupancyGrid& grid, const std::string& frame_id, double time);
/// One CUBE or CYLINDER marker per obstacle (namespace "obstacles", id = index).
visualization_msgs::MarkerArray toMarkers(const std::vector<Obstacle>& obstacles, const std::string& frame_id,
                                          double time);

}  // namespace llama_bullet_sim
