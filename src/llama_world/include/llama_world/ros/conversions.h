#pragma once

// The one conversion between each shared world type and its ROS message.
#include <geometry_msgs/Pose2D.h>
#include <llama_msgs/StrideReport.h>
#include <nav_msgs/OccupancyGrid.h>

#include <string>

#include "llama_world/pose.h"
#include "llama_world/scenario.h"
#include "llama_world/stride_record.h"

namespace llama_world {

geometry_msgs::Pose2D toMsg(const Pose2D& pose);
Pose2D fromMsg(const geometry_msgs::Pose2D& msg);

/// Stamped at the stride's end (sim time), in @p frame_id.
llama_msgs::StrideReport toMsg(const StrideRecord& record, const std::string& frame_id = "odom");
/// start_time is the stamp less the duration; a gait number that names no Gait is kept as it is.
StrideRecord fromMsg(const llama_msgs::StrideReport& msg);

/// The grid with an unrotated origin; the header is left to the caller.
nav_msgs::OccupancyGrid toMsg(const OccupancyGrid& grid);
/// Fails, leaving @p grid unchanged, on a rotated origin, an empty map or a data size that does not
/// match width x height.
Status fromMsg(const nav_msgs::OccupancyGrid& msg, OccupancyGrid* grid);

}  // namespace llama_world
