#pragma once

#include <memory>

#include "stride_model/stride_source.h"

namespace stride_model {

/// The seam to the headless simulator: creates a StrideSource that runs llama_bullet_sim with
/// the trot controller for a RunSpec and reports its strides. Fails with a reason while the
/// simulator integration is not linked (see docs/stride_model.md).
Status makeSimulatorStrideSource(std::unique_ptr<StrideSource>* source);

}  // namespace stride_model
