#pragma once

#include <llama_msgs/PowerState.h>
#include <visualization_msgs/MarkerArray.h>

#include <string>
#include <vector>

#include "llama_bullet_sim/simulator.h"
#include "llama_bullet_sim/world.h"
#include "llama_world/ros/conversions.h"

namespace llama_bullet_sim {

/// The motors of one step as llama_msgs/PowerState.
llama_msgs::PowerState toPowerState(const PowerSample& power, double energy, double time);
/// One CUBE or CYLINDER marker per obstacle (namespace "obstacles", id = index).
visualization_msgs::MarkerArray toMarkers(const std::vector<Obstacle>& obstacles, const std::string& frame_id,
                                          double time);

}  // namespace llama_bullet_sim
