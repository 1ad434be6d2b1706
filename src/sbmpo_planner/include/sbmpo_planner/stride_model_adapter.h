#pragma once

#include <memory>
#include <string>

#include "sbmpo_planner/model.h"
#include "stride_model/stride_model.h"

namespace sbmpo_planner {

/// The learned stride model (stride_model::StrideModel, Section III-A) as the planner's Model,
/// evaluated in-process.
class StrideModelAdapter : public Model {
 public:
  StrideModelAdapter(stride_model::StrideModel model, std::string file, Propagation propagation = Propagation::kPaper);

  /// Loads a model file (stride_model's JSON format); the error names the file and the problem.
  static Status load(const std::string& file, Propagation propagation, std::shared_ptr<const StrideModelAdapter>* out);

  Prediction predict(const GaitCommand& u) const override;
  const ControlDomain& domain() const override { return domain_; }
  std::string describe() const override;

  /// A certified lower bound of P / |v| over the domain: branch and bound over boxes of controls,
  /// each box bounded by interval arithmetic through the network (affine layers with
  /// centre-radius intervals, the monotone logistic at the interval ends, the output
  /// denormalisation), P_low / |v|_high per box; boxes are split until the smallest box bound lies
  /// within 0.05 % of the best value sampled at box centres. Computed once, then cached.
  double energyPerMetreLowerBound() const override;

  const stride_model::StrideModel& strideModel() const { return model_; }

 private:
  stride_model::StrideModel model_;
  std::string file_;
  ControlDomain domain_;
  mutable double bound_ = -1.0;
};

/// The installed default stride model (stride_model::defaultModelFile()).
std::string defaultStrideModelFile();

}  // namespace sbmpo_planner
