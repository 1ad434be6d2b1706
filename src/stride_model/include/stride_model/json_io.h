#pragma once

#include <nlohmann/json.hpp>

#include "stride_model/stride_model.h"

namespace stride_model {

/// {"omega": .., "vx": .., "vy": .., "power": .., "overall": ..}, as in the model file.
nlohmann::json r2ToJson(const R2Scores& scores);

}  // namespace stride_model
