#include <gtest/gtest.h>

#include "stride_model/mlp.h"
#include "stride_model/stride_model.h"
#include "test_helpers.h"

namespace stride_model {
namespace {

const Eigen::Vector2d kInputs[] = {{0.0, 0.0}, {0.7, -0.3}, {-1.0, 1.0}, {0.2, 0.9}};

TEST(Mlp, ParameterJacobianMatchesFiniteDifferences) {
  StrideMlp net = test::randomNetwork(5);
  const Eigen::VectorXd p0 = net.parameters();
  constexpr double kStep = 1e-6;
  for (const Eigen::Vector2d& x : kInputs) {
    Eigen::Matrix<double, 4, StrideMlp::kNumParams> jac;
    const StrideMlp::Output y = net.evaluateWithParamJacobian(x, jac);
    EXPECT_TRUE(y.isApprox(net.evaluate(x), 1e-14));
    for (int i = 0; i < StrideMlp::kNumParams; ++i) {
      Eigen::VectorXd p = p0;
      p(i) += kStep;
      net.setParameters(p);
      const StrideMlp::Output up = net.evaluate(x);
      p(i) -= 2 * kStep;
      net.setParameters(p);
      const StrideMlp::Output down = net.evaluate(x);
      net.setParameters(p0);
      const Eigen::Vector4d fd = (up - down) / (2 * kStep);
      for (int k = 0; k < 4; ++k) EXPECT_NEAR(jac(k, i), fd(k), 1e-7) << "output " << k << " parameter " << i;
    }
  }
}

TEST(Mlp, InputJacobianMatchesFiniteDifferences) {
  const StrideMlp net = test::randomNetwork(6);
  constexpr double kStep = 1e-6;
  for (const Eigen::Vector2d& x : kInputs) {
    const StrideMlp::InputJacobian jac = net.inputJacobian(x);
    for (int j = 0; j < 2; ++j) {
      const Eigen::Vector2d dx = Eigen::Vector2d::Unit(j) * kStep;
      const Eigen::Vector4d fd = (net.evaluate(x + dx) - net.evaluate(x - dx)) / (2 * kStep);
      for (int k = 0; k < 4; ++k) EXPECT_NEAR(jac(k, j), fd(k), 1e-7);
    }
  }
}

TEST(Mlp, ParametersRoundTripAndLayout) {
  const StrideMlp net = test::randomNetwork(7);
  StrideMlp copy;
  copy.setParameters(net.parameters());
  EXPECT_EQ(copy.parameters(), net.parameters());
  EXPECT_EQ(StrideMlp::kNumParams, 20 * 2 + 20 + 20 * 20 + 20 + 4 * 20 + 4);
  // Layout: W1 column-major first, b3 last.
  EXPECT_EQ(net.parameters()(1), net.w1()(1, 0));
  EXPECT_EQ(net.parameters()(20), net.w1()(0, 1));
  EXPECT_EQ(net.parameters()(StrideMlp::kNumParams - 1), net.b3()(3));
}

TEST(Mlp, BatchEqualsSingle) {
  const StrideMlp net = test::randomNetwork(8);
  Random rng(1);
  Eigen::Matrix2Xd x(2, 21);  // two full blocks of 8 and a remainder
  for (Eigen::Index c = 0; c < x.cols(); ++c) x.col(c) << rng.uniform(-1, 1), rng.uniform(-1, 1);
  Eigen::Matrix4Xd y(4, x.cols());
  net.evaluateBatch(x, y);
  for (Eigen::Index c = 0; c < x.cols(); ++c)
    EXPECT_TRUE(y.col(c).isApprox(net.evaluate(x.col(c)), 1e-13)) << "column " << c;
}

TEST(StrideModel, PredictBatchEqualsPredictAndJacobianMatchesFiniteDifferences) {
  const StrideModel model = test::randomModel(9);
  Random rng(2);
  const ControlDomain& d = model.domain();
  Eigen::Matrix2Xd c(2, 19);
  for (Eigen::Index i = 0; i < c.cols(); ++i)
    c.col(i) << rng.uniform(d.f_min + 0.01, d.f_max - 0.01), rng.uniform(d.dy_min + 1e-3, d.dy_max - 1e-3);
  Eigen::Matrix4Xd out;
  model.predictBatch(c, &out);
  ASSERT_EQ(out.cols(), c.cols());
  for (Eigen::Index i = 0; i < c.cols(); ++i) {
    const Prediction p = model.predict(c(0, i), c(1, i));
    const Eigen::Vector4d single(p.omega, p.vx, p.vy, p.power);
    EXPECT_TRUE(out.col(i).isApprox(single, 1e-13));
    // Raw-unit Jacobian, steps relative to each control's range.
    const StrideModel::Jacobian jac = model.jacobian(c(0, i), c(1, i));
    const double steps[2] = {1e-6, 1e-7};
    for (int j = 0; j < 2; ++j) {
      Eigen::Vector2d up = c.col(i), down = c.col(i);
      up(j) += steps[j];
      down(j) -= steps[j];
      const Prediction pu = model.predict(up(0), up(1)), pd = model.predict(down(0), down(1));
      const Eigen::Vector4d fd =
          (Eigen::Vector4d(pu.omega, pu.vx, pu.vy, pu.power) - Eigen::Vector4d(pd.omega, pd.vx, pd.vy, pd.power)) /
          (2 * steps[j]);
      for (int k = 0; k < 4; ++k) EXPECT_NEAR(jac(k, j), fd(k), 1e-5 * std::max(1.0, std::abs(fd(k))));
    }
  }
}

TEST(StrideModel, RefusesControlsOutsideTheDomain) {
  const StrideModel model = test::randomModel(10);
  Prediction p{};
  EXPECT_TRUE(model.predictChecked(2.5, -0.12, &p).ok());
  EXPECT_TRUE(model.predictChecked(4.74, 0.12, &p).ok());
  for (const auto& [f, dy] : std::vector<std::pair<double, double>>{
           {2.49, 0.0}, {4.75, 0.0}, {3.0, 0.1201}, {3.0, -0.13}, {std::nan(""), 0.0}, {3.0, std::nan("")}}) {
    const Status s = model.predictChecked(f, dy, &p);
    EXPECT_FALSE(s.ok()) << f << " " << dy;
    EXPECT_NE(s.error.find("outside the model's domain"), std::string::npos) << s.error;
  }
}

}  // namespace
}  // namespace stride_model

namespace stride_model {
namespace {

TEST(PredictKernels, EveryKernelThisCpuRunsAgreesWithTheEigenNetwork) {
  const StrideModel model = test::randomModel(12);
  Random rng(4);
  const ControlDomain& d = model.domain();
  constexpr int kN = 37;  // blocks of 8 and a remainder
  Eigen::Matrix2Xd c(2, kN);
  for (int i = 0; i < kN; ++i) c.col(i) << rng.uniform(d.f_min, d.f_max), rng.uniform(d.dy_min, d.dy_max);
  c.col(0) << d.f_min, d.dy_min;
  c.col(1) << d.f_max, d.dy_max;
  ASSERT_NE(detail::predictKernelByName("baseline"), nullptr);
  EXPECT_EQ(detail::predictKernelByName("no-such-kernel"), nullptr);
  for (const char* name : {"baseline", "avx2-fma", "avx512"}) {
    const detail::PredictKernel kernel = detail::predictKernelByName(name);
    if (!kernel) continue;  // not on this CPU
    const StrideMlp& net = model.network();
    const detail::PackedStrideMlp packed =
        detail::packStrideMlp(net, model.inputNormalization(), model.outputNormalization());
    Eigen::Matrix4Xd out(4, kN);
    kernel(packed, c.data(), kN, out.data());
    for (int i = 0; i < kN; ++i) {
      const Eigen::Vector4d reference =
          model.outputNormalization().denormalize(net.evaluate(model.inputNormalization().normalize(c.col(i))));
      for (int k = 0; k < 4; ++k)
        EXPECT_NEAR(out(k, i), reference(k), 1e-12 * std::max(1.0, std::abs(reference(k)))) << name << " column " << i;
    }
    // One at a time (the single-sample path) gives the same as well.
    for (int i = 0; i < kN; i += 9) {
      double y[4];
      kernel(packed, c.col(i).data(), 1, y);
      for (int k = 0; k < 4; ++k) EXPECT_NEAR(y[k], out(k, i), 1e-12 * std::max(1.0, std::abs(y[k]))) << name;
    }
  }
}

TEST(Sigmoid, MatchesTheLibraryFunctionOverTheWholeRange) {
  for (double z = -800.0; z <= 800.0; z += 0.37) {
    const double expected = 1.0 / (1.0 + std::exp(-z));
    EXPECT_NEAR(detail::sigmoid(z), expected, 1e-15 * expected + 1e-300) << z;
  }
  EXPECT_EQ(detail::sigmoid(0.0), 0.5);
  for (double x = -700.0; x <= 700.0; x += 1.3) EXPECT_NEAR(detail::kernelExp(x) / std::exp(x), 1.0, 1e-15) << x;
}

}  // namespace
}  // namespace stride_model
