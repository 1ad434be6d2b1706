#pragma once

#include <ros/node_handle.h>

#include "llama_description/params.h"

namespace llama_description {

/// Loads the motor and contact files named by the private parameters
/// `motors_file` and `contact_file` (defaults: this package's config/).
Status loadParams(const ros::NodeHandle& nh, MotorParams* motors, ContactParams* contact);

}  // namespace llama_description
