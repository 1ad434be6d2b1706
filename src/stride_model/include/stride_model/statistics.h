#pragma once

#include <Eigen/Core>

#include "stride_model/stride_model.h"

namespace stride_model {

/// Coefficient of determination R^2 = 1 - SS_res / SS_tot of @p prediction against @p target,
/// SS_res = sum (t - p)^2, SS_tot = sum (t - mean(t))^2. A constant target (SS_tot = 0) gives 1
/// when the prediction is exact and 0 otherwise. @pre equal sizes; empty input gives NaN.
double rSquared(const Eigen::Ref<const Eigen::VectorXd>& target, const Eigen::Ref<const Eigen::VectorXd>& prediction);

/// R^2 of every output row (omega, vx, vy, power) and their mean over the rows @p fitted marks as "overall".
R2Scores r2Scores(const Eigen::Ref<const Eigen::Matrix4Xd>& targets,
                  const Eigen::Ref<const Eigen::Matrix4Xd>& predictions,
                  const std::array<bool, kNumOutputs>& fitted = {{true, true, true, true}});

}  // namespace stride_model
