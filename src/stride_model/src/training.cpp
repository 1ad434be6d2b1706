#include "stride_model/training.h"

#include <yaml-cpp/yaml.h>

#include <cmath>
#include <ctime>
#include <map>
#include <set>

#include "stride_model/statistics.h"
#include "stride_model/yaml_params.h"

namespace stride_model {

namespace {

Status requireRange(const char* key, double value, double lo, double hi) {
  if (!std::isfinite(value) || value < lo || value > hi)
    return Status::failure(std::string(key) + " must be in [" + std::to_string(lo) + ", " + std::to_string(hi) +
                           "], got " + std::to_string(value));
  return Status::success();
}

template <int kDim>
Eigen::Matrix<double, kDim, Eigen::Dynamic> columns(const Eigen::Matrix<double, kDim, Eigen::Dynamic>& m,
                                                    const std::vector<std::size_t>& idx) {
  Eigen::Matrix<double, kDim, Eigen::Dynamic> out(kDim, static_cast<Eigen::Index>(idx.size()));
  for (std::size_t i = 0; i < idx.size(); ++i)
    out.col(static_cast<Eigen::Index>(i)) = m.col(static_cast<Eigen::Index>(idx[i]));
  return out;
}

/// Normalised network data of one split.
NetData<StrideMlp> netData(const TrainingData& data, const std::vector<std::size_t>& idx, const Normalization<2>& in,
                           const Normalization<4>& out) {
  NetData<StrideMlp> d;
  d.inputs = ((columns<2>(data.inputs, idx).colwise() - in.offset).array().colwise() / in.scale.array()).matrix();
  d.targets = ((columns<4>(data.targets, idx).colwise() - out.offset).array().colwise() / out.scale.array()).matrix();
  return d;
}

R2Scores splitR2(const StrideModel& model, const TrainingData& data, const std::vector<std::size_t>& idx) {
  const Eigen::Matrix2Xd x = columns<2>(data.inputs, idx);
  Eigen::Matrix4Xd y;
  model.predictBatch(x, &y);
  return r2Scores(columns<4>(data.targets, idx), y, fittedOutputs(model.domain().gait));
}

}  // namespace

Status LmParams::validate() const {
  if (max_epochs < 1) return Status::failure("max_epochs must be at least 1");
  if (max_validation_failures < 1) return Status::failure("max_validation_failures must be at least 1");
  if (!(mu_initial > 0.0) || !std::isfinite(mu_initial)) return Status::failure("mu_initial must be positive");
  if (!(mu_decrease > 0.0 && mu_decrease < 1.0)) return Status::failure("mu_decrease must be in (0, 1)");
  if (!(mu_increase > 1.0) || !std::isfinite(mu_increase)) return Status::failure("mu_increase must be > 1");
  if (!(mu_max > mu_initial) || !std::isfinite(mu_max)) return Status::failure("mu_max must be > mu_initial");
  if (!(min_gradient >= 0.0) || !std::isfinite(min_gradient)) return Status::failure("min_gradient must be >= 0");
  if (!(goal_mse >= 0.0) || !std::isfinite(goal_mse)) return Status::failure("goal_mse must be >= 0");
  return Status::success();
}

Status TrainingParams::validate() const {
  Status s = requireRange("train_fraction", train_fraction, 0.05, 1.0);
  if (!s.ok()) return s;
  s = requireRange("validation_fraction", validation_fraction, 0.0, 0.95);
  if (!s.ok()) return s;
  if (train_fraction + validation_fraction > 1.0 + 1e-12)
    return Status::failure("train_fraction + validation_fraction must not exceed 1");
  if (settle_strides < 0 || settle_strides > 100) return Status::failure("settle_strides must be in [0, 100]");
  s = lm.validate();
  if (!s.ok()) return s;
  return domain().validate();
}

Status loadTrainingParams(const std::string& yaml_file, TrainingParams* params) {
  TrainingParams p = *params;
  YamlFields fields;
  fields.number("train_fraction", &p.train_fraction);
  fields.number("validation_fraction", &p.validation_fraction);
  fields.unsignedInteger("seed", &p.seed);
  fields.integer("settle_strides", &p.settle_strides);
  fields.integer("max_epochs", &p.lm.max_epochs);
  fields.integer("max_validation_failures", &p.lm.max_validation_failures);
  fields.number("mu_initial", &p.lm.mu_initial);
  fields.number("mu_decrease", &p.lm.mu_decrease);
  fields.number("mu_increase", &p.lm.mu_increase);
  fields.number("mu_max", &p.lm.mu_max);
  fields.number("min_gradient", &p.lm.min_gradient);
  fields.number("goal_mse", &p.lm.goal_mse);
  fields.gait("gait", &p.gait);
  fields.gaitDomains(&p.domains);
  return fields.readValidated(yaml_file, p, params);
}

DataSplit splitSamples(std::size_t n, const TrainingParams& params) {
  Random rng(params.seed);
  const std::vector<std::size_t> order = rng.permutation(n);
  const auto n_train = static_cast<std::size_t>(std::llround(params.train_fraction * static_cast<double>(n)));
  const auto n_val = std::min(
      n - n_train, static_cast<std::size_t>(std::llround(params.validation_fraction * static_cast<double>(n))));
  DataSplit split;
  split.train.assign(order.begin(), order.begin() + static_cast<std::ptrdiff_t>(n_train));
  split.validation.assign(order.begin() + static_cast<std::ptrdiff_t>(n_train),
                          order.begin() + static_cast<std::ptrdiff_t>(n_train + n_val));
  split.test.assign(order.begin() + static_cast<std::ptrdiff_t>(n_train + n_val), order.end());
  return split;
}

Status trainStrideModel(const TrainingData& data, const TrainingParams& params, const std::string& source,
                        const std::vector<std::string>& data_files, const EpochCallback& on_epoch, StrideModel* model,
                        TrainingReport* report) {
  Status s = params.validate();
  if (!s.ok()) return s;
  constexpr std::size_t kMinSamples = 20;
  if (data.size() < kMinSamples)
    return Status::failure("too few training samples: " + std::to_string(data.size()) + " (need at least " +
                           std::to_string(kMinSamples) + ")");
  if (!data.inputs.allFinite() || !data.targets.allFinite())
    return Status::failure("training data contains non-finite numbers");
  // Copies of a few strides fit exactly (R^2 = 1) and say nothing of the rest of the domain.
  constexpr std::size_t kMinDistinctControls = 10;
  std::set<std::pair<double, double>> controls;
  for (Eigen::Index c = 0; c < data.inputs.cols() && controls.size() < kMinDistinctControls; ++c)
    controls.insert({data.inputs(0, c), data.inputs(1, c)});
  if (controls.size() < kMinDistinctControls) {
    return Status::failure("the training strides hold only " + std::to_string(controls.size()) +
                           " distinct controls; a model needs strides at " + std::to_string(kMinDistinctControls) +
                           " or more points of its domain (collect's sweep and random runs)");
  }

  TrainingReport r;
  r.split = splitSamples(data.size(), params);
  const Normalization<2> in_norm = fitMinMax<2>(columns<2>(data.inputs, r.split.train));
  const Normalization<4> out_norm = fitStandard<4>(columns<4>(data.targets, r.split.train));
  // An output the gait does not drive is fitted as its training mean (0 in network units): its noise
  // would otherwise dominate the validation error and stop the training early.
  TrainingData fit = data;
  const std::array<bool, kNumOutputs> fitted = fittedOutputs(params.gait);
  for (int k = 0; k < kNumOutputs; ++k)
    if (!fitted[k]) fit.targets.row(k).setConstant(out_norm.offset(k));
  const NetData<StrideMlp> train = netData(fit, r.split.train, in_norm, out_norm);
  const NetData<StrideMlp> validation = netData(fit, r.split.validation, in_norm, out_norm);
  const NetData<StrideMlp> test = netData(fit, r.split.test, in_norm, out_norm);

  // The weights draw from a stream of their own, so that changing the split sizes does not
  // change the initial weights.
  Random init_rng(params.seed ^ 0x9e3779b97f4a7c15ULL);
  StrideMlp net;
  initializeWeights(&net, &init_rng);
  r.lm = trainLevenbergMarquardt(&net, train, validation, test, params.lm, on_epoch);
  r.validation_mse = meanSquaredError(net, validation);

  ModelMetadata md;
  md.source = source;
  md.samples = data.size();
  md.train_samples = r.split.train.size();
  md.validation_samples = r.split.validation.size();
  md.test_samples = r.split.test.size();
  md.dataset_hash = datasetHash(data);
  md.seed = params.seed;
  md.training_date = utcTimestamp();
  md.epochs = r.lm.epochs;
  md.best_epoch = r.lm.best_epoch;
  md.stop_reason = r.lm.stop_reason;
  md.data_files = data_files;
  StrideModel trained(net, in_norm, out_norm, params.domain(), md);
  r.r2_train = splitR2(trained, data, r.split.train);
  r.r2_validation = splitR2(trained, data, r.split.validation);
  r.r2_test = splitR2(trained, data, r.split.test);
  // An empty split has no R^2; store 0 so the model file stays finite.
  for (R2Scores* sc : {&r.r2_train, &r.r2_validation, &r.r2_test}) {
    if (!std::isfinite(sc->overall)) *sc = R2Scores();
  }
  md.r2_train = r.r2_train;
  md.r2_val = r.r2_validation;
  md.r2_test = r.r2_test;
  md.r2_validation = r.r2_validation.overall;
  *model = StrideModel(net, in_norm, out_norm, params.domain(), md);
  if (report) *report = std::move(r);
  return Status::success();
}

std::string utcTimestamp() {
  const std::time_t now = std::time(nullptr);
  std::tm tm{};
  gmtime_r(&now, &tm);
  char buf[32];
  std::strftime(buf, sizeof buf, "%Y-%m-%dT%H:%M:%SZ", &tm);
  return buf;
}

}  // namespace stride_model
