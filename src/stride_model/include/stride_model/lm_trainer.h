#pragma once

#include <Eigen/Cholesky>
#include <Eigen/Core>
#include <cmath>
#include <functional>
#include <limits>
#include <string>
#include <vector>

#include "llama_description/params.h"
#include "stride_model/mlp.h"
#include "stride_model/random.h"

namespace stride_model {

using llama_description::Status;

/// Levenberg-Marquardt settings (defaults as MATLAB's trainlm, whose curve Fig. 7 shows).
struct LmParams {
  int max_epochs = 1000;
  /// Stop after this many epochs in a row whose validation error is not below the best so far.
  int max_validation_failures = 6;
  double mu_initial = 1e-3;    //!< damping at the start
  double mu_decrease = 0.1;    //!< factor after an accepted step, in (0, 1)
  double mu_increase = 10.0;   //!< factor after a rejected step, > 1
  double mu_max = 1e10;        //!< stop when the damping exceeds this
  double min_gradient = 1e-7;  //!< stop when |J^T e| / residual count falls below this
  double goal_mse = 0.0;       //!< stop when the training MSE reaches this (normalised units)
  Status validate() const;
};

/// Errors after one epoch; MSE is the mean over samples and outputs in network (normalised) units.
struct EpochRecord {
  int epoch = 0;  //!< 0 = before the first step
  double mu = 0.0;
  double train_mse = 0.0;
  double validation_mse = 0.0;  //!< NaN without a validation set
  double test_mse = 0.0;        //!< NaN without a test set
};

struct LmResult {
  std::vector<EpochRecord> history;  //!< epoch 0 .. epochs
  int epochs = 0;                    //!< steps taken
  int best_epoch = 0;                //!< epoch of the kept parameters (lowest validation error)
  std::string stop_reason;
};

using EpochCallback = std::function<void(const EpochRecord&)>;

/// Inputs and targets of one split, in network units, as matrix columns.
template <class Net>
struct NetData {
  Eigen::Matrix<double, Net::kInputs, Eigen::Dynamic> inputs;
  Eigen::Matrix<double, Net::kOutputs, Eigen::Dynamic> targets;
  Eigen::Index size() const { return inputs.cols(); }
};

/// Mean squared error of @p net on @p data (NaN when empty).
template <class Net>
double meanSquaredError(const Net& net, const NetData<Net>& data) {
  if (data.size() == 0) return std::numeric_limits<double>::quiet_NaN();
  Eigen::Matrix<double, Net::kOutputs, Eigen::Dynamic> y(Net::kOutputs, data.size());
  net.evaluateBatch(data.inputs, y);
  return (y - data.targets).squaredNorm() / static_cast<double>(data.targets.size());
}

/// Seeded Glorot-uniform weights (limit sqrt(6 / (fan_in + fan_out))), zero biases.
template <int kIn, int kH1, int kH2, int kOut>
void initializeWeights(Mlp<kIn, kH1, kH2, kOut>* net, Random* rng) {
  auto fill = [rng](auto& m) {
    const double a = std::sqrt(6.0 / static_cast<double>(m.rows() + m.cols()));
    for (Eigen::Index c = 0; c < m.cols(); ++c)
      for (Eigen::Index r = 0; r < m.rows(); ++r) m(r, c) = rng->uniform(-a, a);
  };
  net->setZero();
  fill(net->w1());
  fill(net->w2());
  fill(net->w3());
}

/// Trains @p net (starting from its current parameters) on @p train with Levenberg-Marquardt:
/// each epoch builds J^T J and J^T e from the analytic Jacobian, solves
/// (J^T J + mu I) dp = -J^T e by Cholesky, accepts the step if the training error drops (mu
/// shrinks) or retries with a larger mu. Early stopping on @p validation; on return @p net holds
/// the parameters of the best validation epoch (the last epoch when @p validation is empty).
/// @p on_epoch (may be empty) is called for epoch 0 and after every epoch.
template <class Net>
LmResult trainLevenbergMarquardt(Net* net, const NetData<Net>& train, const NetData<Net>& validation,
                                 const NetData<Net>& test, const LmParams& params, const EpochCallback& on_epoch) {
  constexpr int kOut = Net::kOutputs;
  constexpr int kP = Net::kNumParams;
  constexpr Eigen::Index kBlockSamples = 32;  // rows of J held at once: kBlockSamples * kOut
  LmResult result;
  const Eigen::Index n = train.size();
  const double residual_count = static_cast<double>(n * kOut);

  Eigen::VectorXd theta = net->parameters();
  Eigen::VectorXd best_theta = theta;
  double train_sse = meanSquaredError(*net, train) * residual_count;
  double best_val = meanSquaredError(*net, validation);
  double mu = params.mu_initial;
  int failures = 0;

  auto record = [&](int epoch) {
    EpochRecord r;
    r.epoch = epoch;
    r.mu = mu;
    r.train_mse = train_sse / residual_count;
    r.validation_mse = meanSquaredError(*net, validation);
    r.test_mse = meanSquaredError(*net, test);
    result.history.push_back(r);
    if (on_epoch) on_epoch(r);
    return r;
  };
  record(0);
  if (n == 0) {
    result.stop_reason = "no training samples";
    return result;
  }

  Eigen::MatrixXd jtj(kP, kP);
  Eigen::VectorXd gradient(kP);
  Eigen::MatrixXd jblock(kBlockSamples * kOut, kP);
  Eigen::VectorXd eblock(kBlockSamples * kOut);
  Eigen::MatrixXd damped(kP, kP);
  Eigen::LLT<Eigen::MatrixXd> llt(kP);

  for (int epoch = 1; epoch <= params.max_epochs; ++epoch) {
    // Normal equations, lower triangle only, a block of samples at a time.
    jtj.setZero();
    gradient.setZero();
    for (Eigen::Index start = 0; start < n; start += kBlockSamples) {
      const Eigen::Index count = std::min(kBlockSamples, n - start);
      for (Eigen::Index i = 0; i < count; ++i) {
        const auto x = train.inputs.col(start + i);
        const typename Net::Output y = net->evaluateWithParamJacobian(x, jblock.template middleRows<kOut>(i * kOut));
        eblock.template segment<kOut>(i * kOut) = y - train.targets.col(start + i);
      }
      const auto jb = jblock.topRows(count * kOut);
      jtj.template selfadjointView<Eigen::Lower>().rankUpdate(jb.transpose());
      gradient.noalias() += jb.transpose() * eblock.head(count * kOut);
    }
    if (gradient.norm() / residual_count < params.min_gradient) {
      result.stop_reason = "minimum gradient reached";
      break;
    }
    bool accepted = false;
    while (mu <= params.mu_max) {
      damped.template triangularView<Eigen::Lower>() = jtj.template triangularView<Eigen::Lower>();
      damped.diagonal().array() += mu;
      llt.compute(damped);
      if (llt.info() == Eigen::Success) {
        const Eigen::VectorXd candidate = theta - llt.solve(gradient);
        net->setParameters(candidate);
        const double sse = meanSquaredError(*net, train) * residual_count;
        if (std::isfinite(sse) && sse < train_sse) {
          theta = candidate;
          train_sse = sse;
          mu *= params.mu_decrease;
          accepted = true;
          break;
        }
      }
      mu *= params.mu_increase;
    }
    if (!accepted) {
      net->setParameters(theta);
      result.stop_reason = "maximum mu reached";
      break;
    }
    result.epochs = epoch;
    const EpochRecord r = record(epoch);
    if (validation.size() > 0) {
      if (r.validation_mse < best_val) {
        best_val = r.validation_mse;
        best_theta = theta;
        result.best_epoch = epoch;
        failures = 0;
      } else if (++failures >= params.max_validation_failures) {
        result.stop_reason = "validation error did not improve for " + std::to_string(failures) + " epochs";
        break;
      }
    } else {
      best_theta = theta;
      result.best_epoch = epoch;
    }
    if (r.train_mse <= params.goal_mse) {
      result.stop_reason = "goal error reached";
      break;
    }
    if (epoch == params.max_epochs) result.stop_reason = "maximum epochs reached";
  }
  if (result.stop_reason.empty()) result.stop_reason = "maximum epochs reached";
  net->setParameters(best_theta);
  return result;
}

}  // namespace stride_model
