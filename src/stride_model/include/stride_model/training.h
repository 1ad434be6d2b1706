#pragma once

#include <string>
#include <vector>

#include "stride_model/lm_trainer.h"
#include "stride_model/stride_model.h"
#include "stride_model/stride_sample.h"

namespace stride_model {

/// Settings of trainStrideModel(); loaded from config/train.yaml by loadTrainingParams().
struct TrainingParams {
  double train_fraction = 0.70;       //!< of the samples, randomly drawn with the seed
  double validation_fraction = 0.15;  //!< the rest is the test split
  std::uint64_t seed = 1;             //!< split permutation, then weight initialisation
  /// Strides after a change of the gait left out of training (StrideRecord::strides_since_change
  /// below this): the planner adds their extra energy as its transition term.
  int settle_strides = 2;
  LmParams lm;
  Gait gait = Gait::kTrot;  //!< the gait the model is trained for; strides of other gaits are excluded
  GaitDomains domains;      //!< domain(): stored in the model; samples outside it are excluded
  ControlDomain domain() const { return domains.of(gait); }
  Status validate() const;
};

/// Reads a flat YAML map of TrainingParams (keys: train_fraction, validation_fraction, seed, settle_strides,
/// max_epochs, max_validation_failures, mu_initial, mu_decrease, mu_increase, mu_max,
/// min_gradient, goal_mse, gait, f_min, f_max and each gait's parameter bounds: dy_min, dy_max,
/// yaw_min, yaw_max, lateral_min, lateral_max). Keys may be omitted (defaults kept);
/// unknown keys and bad values are errors naming the key. @p params unchanged on failure.
Status loadTrainingParams(const std::string& yaml_file, TrainingParams* params);

/// Indices into the TrainingData columns of each split.
struct DataSplit {
  std::vector<std::size_t> train, validation, test;
};

/// Seeded random 70/15/15 (per @p params) split of @p n samples; sizes round to nearest.
DataSplit splitSamples(std::size_t n, const TrainingParams& params);

/// What trainStrideModel() did, for reports and plots.
struct TrainingReport {
  DataSplit split;
  LmResult lm;
  R2Scores r2_train, r2_validation, r2_test;
  double validation_mse = 0.0;  //!< at the kept epoch, normalised units
};

/// Fits input (min-max to [-1, 1]) and output (zero mean, unit variance) normalisation on the
/// training split, initialises weights from the seed, trains with Levenberg-Marquardt and fills
/// the metadata (samples, R^2 per split, data set hash, seed, date, epochs).
/// @p data: already filtered (selectTrainingData()); at least 20 samples.
Status trainStrideModel(const TrainingData& data, const TrainingParams& params, const std::string& source,
                        const std::vector<std::string>& data_files, const EpochCallback& on_epoch, StrideModel* model,
                        TrainingReport* report);

/// Current UTC time as ISO 8601, "YYYY-MM-DDTHH:MM:SSZ".
std::string utcTimestamp();

}  // namespace stride_model
