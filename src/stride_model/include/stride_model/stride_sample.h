#pragma once

#include <Eigen/Core>
#include <cstdint>
#include <string>
#include <vector>

#include "llama_world/stride_record.h"
#include "stride_model/stride_model.h"

namespace stride_model {

using llama_world::Pose2D;
using llama_world::StrideRecord;

/// Why samples were left out of a training set.
struct SampleFilterReport {
  std::size_t kept = 0;
  std::size_t startup = 0;        //!< flagged start-up strides
  std::size_t settling = 0;       //!< strides_since_change below the settling count
  std::size_t non_finite = 0;     //!< a control or an output is NaN/inf
  std::size_t out_of_domain = 0;  //!< control outside the model's control domain
  std::size_t other_gait = 0;     //!< a stride of another gait than the model's
};

/// Training inputs (f, the gait's parameter) and targets (omega, vx, vy, power) as matrix columns.
struct TrainingData {
  Eigen::Matrix2Xd inputs;   //!< rows f [Hz], the gait's parameter (dy [-], yaw [rad] or lateral [m])
  Eigen::Matrix4Xd targets;  //!< rows omega [rad/s], vx [m/s], vy [m/s], power [W]
  std::size_t size() const { return static_cast<std::size_t>(inputs.cols()); }
};

/// Keeps the strides usable for training a model of @p domain's gait: of that gait, not start-up,
/// settled (strides_since_change at least @p settle_strides), finite, (f, the gait's parameter)
/// inside @p domain. Order is preserved.
TrainingData selectTrainingData(const std::vector<StrideRecord>& samples, const ControlDomain& domain,
                                int settle_strides, SampleFilterReport* report);

/// FNV-1a (64 bit) over the IEEE-754 bytes, least significant first, of
/// f, dy, omega, vx, vy, power of every column in order; "fnv1a64:" + 16 hex digits.
std::string datasetHash(const TrainingData& data);

}  // namespace stride_model
