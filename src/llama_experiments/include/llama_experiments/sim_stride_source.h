#pragma once

#include <memory>

#include "stride_model/stride_source.h"

namespace llama_experiments {

/// Creates a StrideSource that runs the headless llama_bullet_sim simulator (Table I motors and
/// contact, open ground) with the trot controller (Table II gait) for each RunSpec, one stride
/// command per stride, and reports every stride (source "simulation"). A run in which the robot
/// falls, or that does not finish its strides in twice the planned time, fails naming why.
stride_model::Status makeSimulatorStrideSource(std::unique_ptr<stride_model::StrideSource>* source);

}  // namespace llama_experiments
