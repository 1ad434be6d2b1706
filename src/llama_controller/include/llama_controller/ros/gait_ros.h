#pragma once

#include <llama_msgs/GaitCommand.h>
#include <ros/node_handle.h>

#include <string>

#include "llama_controller/gait_params.h"

namespace llama_controller {

/// Loads the gait file named by the parameter `gait_file` of @p nh (default:
/// the installed config/gait.yaml).
Status loadParams(const ros::NodeHandle& nh, GaitParams* params);

/// Converts a llama_msgs/GaitCommand into a GaitCommand clamped into its gait's control domain.
/// @p warning (may be null) says what was clamped, empty when nothing was.
/// Fails, leaving @p command unchanged, when a number is NaN or the gait is none of the gaits
/// (such a message is dropped rather than guessed at).
Status fromMsg(const llama_msgs::GaitCommand& msg, GaitCommand* command, std::string* warning);
/// The message of @p command (header left empty).
llama_msgs::GaitCommand toMsg(const GaitCommand& command);

}  // namespace llama_controller
