#pragma once

#include <Eigen/Core>

#include "stride_model/detail/sigmoid.h"

namespace stride_model {

/// Logistic sigmoid 1 / (1 + exp(-z)) of every coefficient of a fixed-size matrix
/// (detail::sigmoid, the same function the prediction kernels use).
template <int kRows, int kCols>
Eigen::Matrix<double, kRows, kCols> sigmoid(Eigen::Matrix<double, kRows, kCols> z) {
  detail::sigmoidInPlace(z.data(), kRows * kCols);
  return z;
}

/// Feed-forward network with two logistic hidden layers and a linear output layer,
/// working in normalised units (normalisation is the caller's business, see StrideModel).
///
///   h1 = sigmoid(W1 x + b1),  h2 = sigmoid(W2 h1 + b2),  y = W3 h2 + b3,  sigmoid = logistic
///
/// Sizes are compile-time constants so that evaluation allocates nothing.
/// Parameter vector layout (used by the trainer and the model file order):
/// [W1 (column-major), b1, W2 (column-major), b2, W3 (column-major), b3].
template <int kIn, int kH1, int kH2, int kOut>
class Mlp {
 public:
  static constexpr int kInputs = kIn;
  static constexpr int kHidden1 = kH1;
  static constexpr int kHidden2 = kH2;
  static constexpr int kOutputs = kOut;
  static constexpr int kNumParams = kH1 * kIn + kH1 + kH2 * kH1 + kH2 + kOut * kH2 + kOut;
  /// Columns evaluated together by evaluateBatch() (fixed-size blocks, no allocation).
  static constexpr int kBatchBlock = 8;

  using Input = Eigen::Matrix<double, kIn, 1>;
  using Output = Eigen::Matrix<double, kOut, 1>;
  using W1Matrix = Eigen::Matrix<double, kH1, kIn>;
  using W2Matrix = Eigen::Matrix<double, kH2, kH1>;
  using W3Matrix = Eigen::Matrix<double, kOut, kH2>;
  using B1Vector = Eigen::Matrix<double, kH1, 1>;
  using B2Vector = Eigen::Matrix<double, kH2, 1>;
  using B3Vector = Eigen::Matrix<double, kOut, 1>;
  using InputJacobian = Eigen::Matrix<double, kOut, kIn>;

  /// All weights and biases zero.
  Mlp() { setZero(); }

  void setZero() {
    w1_.setZero();
    b1_.setZero();
    w2_.setZero();
    b2_.setZero();
    w3_.setZero();
    b3_.setZero();
  }

  /// Network output for one input.
  Output evaluate(const Input& x) const {
    const B1Vector h1 = sigmoid<kH1, 1>(w1_ * x + b1_);
    const B2Vector h2 = sigmoid<kH2, 1>(w2_ * h1 + b2_);
    return w3_ * h2 + b3_;
  }

  /// Outputs for the columns of @p x into the columns of @p y (same column count).
  /// Blocks of kBatchBlock columns go through matrix-matrix products.
  template <typename InDerived, typename OutDerived>
  void evaluateBatch(const Eigen::MatrixBase<InDerived>& x, Eigen::MatrixBase<OutDerived> const& y_out) const {
    auto& y = const_cast<Eigen::MatrixBase<OutDerived>&>(y_out);
    const Eigen::Index n = x.cols();
    Eigen::Index c = 0;
    for (; c + kBatchBlock <= n; c += kBatchBlock) {
      const Eigen::Matrix<double, kH1, kBatchBlock> h1 =
          sigmoid<kH1, kBatchBlock>((w1_ * x.template middleCols<kBatchBlock>(c)).colwise() + b1_);
      const Eigen::Matrix<double, kH2, kBatchBlock> h2 = sigmoid<kH2, kBatchBlock>((w2_ * h1).colwise() + b2_);
      y.template middleCols<kBatchBlock>(c).noalias() = (w3_ * h2).colwise() + b3_;
    }
    for (; c < n; ++c) y.col(c) = evaluate(x.col(c));
  }

  /// Output for @p x and, in @p jac (kOut x kNumParams), d output / d parameters
  /// in the layout of parameters().
  template <typename JacDerived>
  Output evaluateWithParamJacobian(const Input& x, Eigen::MatrixBase<JacDerived> const& jac_out) const {
    auto& jac = const_cast<Eigen::MatrixBase<JacDerived>&>(jac_out);
    const B1Vector h1 = sigmoid<kH1, 1>(w1_ * x + b1_);
    const B2Vector h2 = sigmoid<kH2, 1>(w2_ * h1 + b2_);
    // delta2(k, i) = d y_k / d z2_i, delta1(k, i) = d y_k / d z1_i.
    const Eigen::Matrix<double, kOut, kH2> delta2 = w3_ * (h2.array() * (1.0 - h2.array())).matrix().asDiagonal();
    const Eigen::Matrix<double, kOut, kH1> delta1 =
        (delta2 * w2_) * (h1.array() * (1.0 - h1.array())).matrix().asDiagonal();
    int p = 0;
    for (int j = 0; j < kIn; ++j) {  // W1(i, j), column-major
      jac.template middleCols<kH1>(p) = delta1 * x(j);
      p += kH1;
    }
    jac.template middleCols<kH1>(p) = delta1;
    p += kH1;
    for (int j = 0; j < kH1; ++j) {
      jac.template middleCols<kH2>(p) = delta2 * h1(j);
      p += kH2;
    }
    jac.template middleCols<kH2>(p) = delta2;
    p += kH2;
    for (int j = 0; j < kH2; ++j) {  // W3(k, j): only output k depends on it
      jac.template middleCols<kOut>(p).setZero();
      jac.template middleCols<kOut>(p).diagonal().setConstant(h2(j));
      p += kOut;
    }
    jac.template middleCols<kOut>(p).setIdentity();
    return w3_ * h2 + b3_;
  }

  /// d output / d input at @p x.
  InputJacobian inputJacobian(const Input& x) const {
    const B1Vector h1 = sigmoid<kH1, 1>(w1_ * x + b1_);
    const B2Vector h2 = sigmoid<kH2, 1>(w2_ * h1 + b2_);
    const Eigen::Matrix<double, kOut, kH2> delta2 = w3_ * (h2.array() * (1.0 - h2.array())).matrix().asDiagonal();
    return (delta2 * w2_) * (h1.array() * (1.0 - h1.array())).matrix().asDiagonal() * w1_;
  }

  /// All weights and biases as one vector (layout in the class comment).
  Eigen::VectorXd parameters() const {
    Eigen::VectorXd p(kNumParams);
    int i = 0;
    auto put = [&](const auto& m) {
      p.segment(i, m.size()) = Eigen::Map<const Eigen::VectorXd>(m.data(), m.size());
      i += static_cast<int>(m.size());
    };
    put(w1_);
    put(b1_);
    put(w2_);
    put(b2_);
    put(w3_);
    put(b3_);
    return p;
  }

  /// Inverse of parameters(); @pre p.size() == kNumParams.
  void setParameters(const Eigen::Ref<const Eigen::VectorXd>& p) {
    int i = 0;
    auto get = [&](auto& m) {
      Eigen::Map<Eigen::VectorXd>(m.data(), m.size()) = p.segment(i, m.size());
      i += static_cast<int>(m.size());
    };
    get(w1_);
    get(b1_);
    get(w2_);
    get(b2_);
    get(w3_);
    get(b3_);
  }

  const W1Matrix& w1() const { return w1_; }
  const B1Vector& b1() const { return b1_; }
  const W2Matrix& w2() const { return w2_; }
  const B2Vector& b2() const { return b2_; }
  const W3Matrix& w3() const { return w3_; }
  const B3Vector& b3() const { return b3_; }
  W1Matrix& w1() { return w1_; }
  B1Vector& b1() { return b1_; }
  W2Matrix& w2() { return w2_; }
  B2Vector& b2() { return b2_; }
  W3Matrix& w3() { return w3_; }
  B3Vector& b3() { return b3_; }

 private:
  W1Matrix w1_;
  B1Vector b1_;
  W2Matrix w2_;
  B2Vector b2_;
  W3Matrix w3_;
  B3Vector b3_;
};

/// The stride network of Section III-A: (f, DY) -> (omega, vx, vy, P), 20 + 20 hidden units.
using StrideMlp = Mlp<2, 20, 20, 4>;

}  // namespace stride_model
