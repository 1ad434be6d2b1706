#pragma once

// The shared world types (llama_world) under the names the simulator's code uses.
#include "llama_world/gait_command.h"
#include "llama_world/goal_region.h"
#include "llama_world/plan_file.h"
#include "llama_world/pose.h"
#include "llama_world/scenario.h"
#include "llama_world/stride_record.h"

namespace llama_bullet_sim {

using llama_world::Bounds;
using llama_world::GaitCommand;
using llama_world::GoalRegion;
using llama_world::kStandCommand;
using llama_world::Obstacle;
using llama_world::ObstacleType;
using llama_world::OccupancyGrid;
using llama_world::PlanFile;
using llama_world::PlanStride;
using llama_world::Pose2D;
using llama_world::Scenario;
using llama_world::StrideRecord;

}  // namespace llama_bullet_sim
