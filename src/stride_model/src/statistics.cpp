#include "stride_model/statistics.h"

#include <limits>

namespace stride_model {

double rSquared(const Eigen::Ref<const Eigen::VectorXd>& target, const Eigen::Ref<const Eigen::VectorXd>& prediction) {
  if (target.size() == 0) return std::numeric_limits<double>::quiet_NaN();
  const double ss_res = (target - prediction).squaredNorm();
  const double ss_tot = (target.array() - target.mean()).square().sum();
  if (ss_tot == 0.0) return ss_res == 0.0 ? 1.0 : 0.0;
  return 1.0 - ss_res / ss_tot;
}

R2Scores r2Scores(const Eigen::Ref<const Eigen::Matrix4Xd>& targets,
                  const Eigen::Ref<const Eigen::Matrix4Xd>& predictions, const std::array<bool, kNumOutputs>& fitted) {
  R2Scores s;
  double sum = 0.0;
  int n = 0;
  for (int k = 0; k < kNumOutputs; ++k) {
    s.per_output[k] = rSquared(targets.row(k).transpose(), predictions.row(k).transpose());
    if (!fitted[k]) continue;
    sum += s.per_output[k];
    ++n;
  }
  s.overall = n > 0 ? sum / n : std::numeric_limits<double>::quiet_NaN();
  return s;
}

}  // namespace stride_model
