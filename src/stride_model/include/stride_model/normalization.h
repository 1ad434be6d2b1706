#pragma once

#include <Eigen/Core>

namespace stride_model {

/// Per-dimension affine normalisation: normalised = (raw - offset) / scale.
template <int kDim>
struct Normalization {
  using Vector = Eigen::Matrix<double, kDim, 1>;
  Vector offset = Vector::Zero();
  Vector scale = Vector::Ones();  //!< > 0 in every dimension

  Vector normalize(const Vector& raw) const { return ((raw - offset).array() / scale.array()).matrix(); }
  Vector denormalize(const Vector& normalised) const { return (normalised.array() * scale.array()).matrix() + offset; }
};

/// Maps the range of each row of @p data to [-1, 1] (a constant row gets scale 1).
template <int kDim>
Normalization<kDim> fitMinMax(const Eigen::Ref<const Eigen::Matrix<double, kDim, Eigen::Dynamic>>& data) {
  Normalization<kDim> n;
  const auto lo = data.rowwise().minCoeff();
  const auto hi = data.rowwise().maxCoeff();
  n.offset = 0.5 * (lo + hi);
  n.scale = 0.5 * (hi - lo);
  for (int i = 0; i < kDim; ++i)
    if (!(n.scale(i) > 0.0)) n.scale(i) = 1.0;
  return n;
}

/// Maps each row of @p data to zero mean and unit standard deviation (a constant row gets scale 1).
template <int kDim>
Normalization<kDim> fitStandard(const Eigen::Ref<const Eigen::Matrix<double, kDim, Eigen::Dynamic>>& data) {
  Normalization<kDim> n;
  const double count = static_cast<double>(data.cols());
  n.offset = data.rowwise().mean();
  n.scale = ((data.colwise() - n.offset).array().square().rowwise().sum() / count).sqrt().matrix();
  for (int i = 0; i < kDim; ++i)
    if (!(n.scale(i) > 0.0)) n.scale(i) = 1.0;
  return n;
}

}  // namespace stride_model
