#include <gtest/gtest.h>

#include <cmath>

#include "stride_model/statistics.h"
#include "stride_model/stride_sample.h"
#include "stride_model/training.h"

namespace stride_model {
namespace {

TEST(RSquared, HandComputedValues) {
  Eigen::VectorXd t(4), p(4);
  t << 1, 2, 3, 4;
  p << 1.1, 1.9, 3.2, 3.8;
  // mean 2.5: SS_tot = 2.25 + 0.25 + 0.25 + 2.25 = 5; SS_res = 0.01 + 0.01 + 0.04 + 0.04 = 0.1
  EXPECT_NEAR(rSquared(t, p), 1.0 - 0.1 / 5.0, 1e-14);
  EXPECT_DOUBLE_EQ(rSquared(t, t), 1.0);
  EXPECT_DOUBLE_EQ(rSquared(t, Eigen::VectorXd::Constant(4, 2.5)), 0.0);  // the mean predicts nothing
  p << 4, 3, 2, 1;  // SS_res = 9 + 1 + 1 + 9 = 20 -> 1 - 20/5 = -3
  EXPECT_NEAR(rSquared(t, p), -3.0, 1e-14);
}

TEST(RSquared, ConstantAndEmptyTargets) {
  const Eigen::VectorXd c = Eigen::VectorXd::Constant(3, 2.0);
  EXPECT_EQ(rSquared(c, c), 1.0);
  EXPECT_EQ(rSquared(c, Eigen::VectorXd::Constant(3, 2.5)), 0.0);
  EXPECT_TRUE(std::isnan(rSquared(Eigen::VectorXd(), Eigen::VectorXd())));
}

TEST(RSquared, ScoresPerOutputAndOverallMean) {
  Eigen::Matrix4Xd t(4, 4), p(4, 4);
  t.row(0) << 1, 2, 3, 4;
  p.row(0) << 1.1, 1.9, 3.2, 3.8;  // 0.98
  t.row(1) << 1, 2, 3, 4;
  p.row(1) << 1, 2, 3, 4;  // 1
  t.row(2) << 1, 2, 3, 4;
  p.row(2).setConstant(2.5);  // 0
  t.row(3) << 1, 2, 3, 4;
  p.row(3) << 4, 3, 2, 1;  // -3
  const R2Scores s = r2Scores(t, p);
  EXPECT_NEAR(s.per_output[0], 0.98, 1e-14);
  EXPECT_DOUBLE_EQ(s.per_output[1], 1.0);
  EXPECT_DOUBLE_EQ(s.per_output[2], 0.0);
  EXPECT_NEAR(s.per_output[3], -3.0, 1e-14);
  EXPECT_NEAR(s.overall, (0.98 + 1.0 + 0.0 - 3.0) / 4.0, 1e-14);
  // A turn's model fits omega and power; vx and vy are noise it predicts as their mean.
  const R2Scores turn = r2Scores(t, p, fittedOutputs(Gait::kTurn));
  EXPECT_EQ(turn.per_output, s.per_output);
  EXPECT_NEAR(turn.overall, (0.98 - 3.0) / 2.0, 1e-14);
  EXPECT_EQ(fittedOutputs(Gait::kTrot), (std::array<bool, kNumOutputs>{{true, true, true, true}}));
  EXPECT_EQ(fittedOutputs(Gait::kSidestep), (std::array<bool, kNumOutputs>{{true, false, true, true}}));
}

TEST(TrainingData, SelectionExcludesStartupNonFiniteAndOutOfDomain) {
  std::vector<StrideRecord> samples(6);
  for (std::size_t i = 0; i < samples.size(); ++i) {
    samples[i].f = 3.0;
    samples[i].dy = 0.01 * static_cast<double>(i);
    samples[i].vx = static_cast<double>(i);
  }
  samples[1].startup = true;
  samples[2].mean_power = std::nan("");
  samples[3].f = 5.0;
  SampleFilterReport r;
  const TrainingData d = selectTrainingData(samples, ControlDomain(), 0, &r);
  EXPECT_EQ(r.kept, 3u);
  EXPECT_EQ(r.startup, 1u);
  EXPECT_EQ(r.non_finite, 1u);
  EXPECT_EQ(r.out_of_domain, 1u);
  ASSERT_EQ(d.size(), 3u);
  EXPECT_EQ(d.targets(1, 0), 0.0);  // vx of samples 0, 4, 5 in order
  EXPECT_EQ(d.targets(1, 1), 4.0);
  EXPECT_EQ(d.targets(1, 2), 5.0);
}

TEST(TrainingData, SelectionLeavesOutTheStridesSettlingAfterAChange) {
  std::vector<StrideRecord> samples(6);
  for (std::size_t i = 0; i < samples.size(); ++i) {
    samples[i].f = 3.0;
    samples[i].vx = static_cast<double>(i);
  }
  const std::uint32_t since[] = {0, 1, 2, 3, 0, 2};
  for (std::size_t i = 0; i < samples.size(); ++i) samples[i].strides_since_change = since[i];
  SampleFilterReport r;
  const TrainingData d = selectTrainingData(samples, ControlDomain(), 2, &r);
  EXPECT_EQ(r.settling, 3u);
  ASSERT_EQ(d.size(), 3u);
  EXPECT_EQ(d.targets(1, 0), 2.0);
  EXPECT_EQ(d.targets(1, 1), 3.0);
  EXPECT_EQ(d.targets(1, 2), 5.0);
  EXPECT_EQ(selectTrainingData(samples, ControlDomain(), 0, &r).size(), 6u);
  EXPECT_EQ(r.settling, 0u);
}

TEST(TrainingData, AModelOfAGaitTrainsOnItsStridesAndItsParameter) {
  std::vector<StrideRecord> samples(4);
  for (std::size_t i = 0; i < samples.size(); ++i) samples[i].f = 3.0;
  samples[0].gait = Gait::kTurn;
  samples[0].yaw = 0.2;
  samples[1].gait = Gait::kTurn;
  samples[1].yaw = 0.35;  // outside the turn's domain
  samples[2].dy = 0.1;    // a trot
  samples[3].gait = Gait::kSidestep;
  SampleFilterReport r;
  const TrainingData d = selectTrainingData(samples, GaitDomains().of(Gait::kTurn), 0, &r);
  ASSERT_EQ(d.size(), 1u);
  EXPECT_EQ(d.inputs(1, 0), 0.2);
  EXPECT_EQ(r.other_gait, 2u);
  EXPECT_EQ(r.out_of_domain, 1u);
}

TEST(TrainingData, HashIsFnv1aOfTheSamples) {
  EXPECT_EQ(datasetHash(TrainingData{Eigen::Matrix2Xd(2, 0), Eigen::Matrix4Xd(4, 0)}),
            "fnv1a64:cbf29ce484222325");  // the FNV-1a offset basis: nothing hashed
  TrainingData a{Eigen::Matrix2Xd::Constant(2, 3, 0.5), Eigen::Matrix4Xd::Constant(4, 3, 1.5)};
  TrainingData b = a;
  EXPECT_EQ(datasetHash(a), datasetHash(b));
  b.targets(3, 2) = std::nextafter(1.5, 2.0);
  EXPECT_NE(datasetHash(a), datasetHash(b));
  EXPECT_EQ(datasetHash(a).size(), 8u + 16u);
}

}  // namespace
}  // namespace stride_model

namespace stride_model {
namespace {

TEST(TrainingParams, SettleStridesMustBeANonNegativeCount) {
  TrainingParams p;
  EXPECT_EQ(p.settle_strides, 2);
  EXPECT_TRUE(p.validate().ok());
  p.settle_strides = -1;
  const Status s = p.validate();
  EXPECT_FALSE(s.ok());
  EXPECT_NE(s.error.find("settle_strides"), std::string::npos) << s.error;
}

}  // namespace
}  // namespace stride_model
