#include <gtest/gtest.h>

#include <algorithm>
#include <set>

#include "stride_model/lm_trainer.h"
#include "stride_model/synthetic_source.h"
#include "stride_model/training.h"

namespace stride_model {
namespace {

using SmallNet = Mlp<2, 4, 4, 2>;

NetData<SmallNet> teacherData(const SmallNet& teacher, int n, std::uint64_t seed) {
  Random rng(seed);
  NetData<SmallNet> d;
  d.inputs.resize(2, n);
  for (int c = 0; c < n; ++c) d.inputs.col(c) << rng.uniform(-1, 1), rng.uniform(-1, 1);
  d.targets.resize(2, n);
  teacher.evaluateBatch(d.inputs, d.targets);
  return d;
}

TEST(LevenbergMarquardt, FitsAKnownSmallNetworkFromItsOwnOutputs) {
  Random rng(11);
  SmallNet teacher;
  initializeWeights(&teacher, &rng);
  teacher.b1().setConstant(0.3);
  const NetData<SmallNet> train = teacherData(teacher, 200, 12);
  SmallNet student;
  Random init(13);
  initializeWeights(&student, &init);
  const double initial = meanSquaredError(student, train);
  LmParams params;
  params.max_epochs = 400;
  params.goal_mse = 1e-20;
  params.min_gradient = 0.0;
  const LmResult r = trainLevenbergMarquardt(&student, train, NetData<SmallNet>(), NetData<SmallNet>(), params, {});
  const double final_mse = meanSquaredError(student, train);
  EXPECT_GT(initial, 1e-3);
  EXPECT_LT(final_mse, 1e-12) << "stopped: " << r.stop_reason << " after " << r.epochs << " epochs";
  // Unseen inputs too: the network itself was recovered, not only the samples.
  const NetData<SmallNet> fresh = teacherData(teacher, 100, 14);
  EXPECT_LT(meanSquaredError(student, fresh), 1e-10);
  // Every accepted step lowers the training error.
  for (std::size_t i = 1; i < r.history.size(); ++i) EXPECT_LT(r.history[i].train_mse, r.history[i - 1].train_mse);
}

TEST(LevenbergMarquardt, StopsWhenValidationErrorRisesSixTimesAndKeepsTheBestEpoch) {
  // Few noisy samples and many parameters: the fit overfits and the validation error turns up.
  Random rng(21);
  auto make = [&rng](int n) {
    NetData<StrideMlp> d;
    d.inputs.resize(2, n);
    d.targets.resize(4, n);
    for (int c = 0; c < n; ++c) {
      const double a = rng.uniform(-1, 1), b = rng.uniform(-1, 1);
      d.inputs.col(c) << a, b;
      d.targets.col(c) << a * b + 0.3 * rng.normal(), std::sin(2 * a) + 0.3 * rng.normal(), b + 0.3 * rng.normal(),
          a * a + 0.3 * rng.normal();
    }
    return d;
  };
  const NetData<StrideMlp> train = make(60), validation = make(60), test = make(20);
  StrideMlp net;
  Random init(22);
  initializeWeights(&net, &init);
  LmParams params;
  params.max_epochs = 300;
  const LmResult r = trainLevenbergMarquardt(&net, train, validation, test, params, {});
  ASSERT_NE(r.stop_reason.find("validation"), std::string::npos) << r.stop_reason;
  EXPECT_EQ(r.epochs, r.best_epoch + params.max_validation_failures);
  const double best = r.history[static_cast<std::size_t>(r.best_epoch)].validation_mse;
  for (const EpochRecord& e : r.history) EXPECT_GE(e.validation_mse, best);
  for (int e = r.best_epoch + 1; e <= r.epochs; ++e)
    EXPECT_GE(r.history[static_cast<std::size_t>(e)].validation_mse, best);
  // The kept parameters are those of the best epoch.
  EXPECT_DOUBLE_EQ(meanSquaredError(net, validation), best);
}

TEST(Training, SplitIsSeededDisjointAndSeventyFifteenFifteen) {
  TrainingParams p;
  p.seed = 4;
  const DataSplit a = splitSamples(1000, p), b = splitSamples(1000, p);
  EXPECT_EQ(a.train.size(), 700u);
  EXPECT_EQ(a.validation.size(), 150u);
  EXPECT_EQ(a.test.size(), 150u);
  EXPECT_EQ(a.train, b.train);
  std::set<std::size_t> all(a.train.begin(), a.train.end());
  all.insert(a.validation.begin(), a.validation.end());
  all.insert(a.test.begin(), a.test.end());
  EXPECT_EQ(all.size(), 1000u);
  p.seed = 5;
  EXPECT_NE(splitSamples(1000, p).train, a.train);
}

TrainingData syntheticData(int n, std::uint64_t seed) {
  const SyntheticRelation rel;
  Random rng(seed);
  TrainingData d{Eigen::Matrix2Xd(2, n), Eigen::Matrix4Xd(4, n)};
  for (int c = 0; c < n; ++c) {
    const double f = rng.uniform(2.5, 4.74), dy = rng.uniform(-0.12, 0.12);
    d.inputs.col(c) << f, dy;
    d.targets.col(c) = rel.steady(f, dy);
  }
  return d;
}

TEST(Training, TrainsTheStrideModelDeterministicallyAndFillsMetadata) {
  const TrainingData data = syntheticData(300, 31);
  TrainingParams p;
  p.seed = 3;
  p.lm.max_epochs = 15;
  int callbacks = 0;
  StrideModel a, b;
  TrainingReport ra;
  ASSERT_TRUE(trainStrideModel(
                  data, p, "test", {"x.bag"}, [&](const EpochRecord&) { ++callbacks; }, &a, &ra)
                  .ok());
  ASSERT_TRUE(trainStrideModel(data, p, "test", {"x.bag"}, {}, &b, nullptr).ok());
  EXPECT_EQ(a.network().parameters(), b.network().parameters());  // bit-identical
  EXPECT_EQ(callbacks, static_cast<int>(ra.lm.history.size()));
  const ModelMetadata& md = a.metadata();
  EXPECT_EQ(md.samples, 300u);
  EXPECT_EQ(md.train_samples + md.validation_samples + md.test_samples, 300u);
  EXPECT_EQ(md.dataset_hash, datasetHash(data));
  EXPECT_EQ(md.seed, 3u);
  EXPECT_EQ(md.epochs, ra.lm.epochs);
  EXPECT_EQ(md.r2_validation, md.r2_val.overall);
  EXPECT_EQ(md.source, "test");
  // The noise-free relation is smooth: even 15 epochs fit it closely.
  EXPECT_GT(md.r2_val.overall, 0.95);
  p.seed = 4;
  StrideModel c;
  ASSERT_TRUE(trainStrideModel(data, p, "test", {}, {}, &c, nullptr).ok());
  EXPECT_NE(c.network().parameters(), a.network().parameters());
}

TEST(Training, RejectsTooFewSamplesAndBadParams) {
  StrideModel m;
  EXPECT_NE(trainStrideModel(syntheticData(5, 1), TrainingParams(), "t", {}, {}, &m, nullptr).error.find("too few"),
            std::string::npos);
  // 500 copies of 3 strides: an exact fit of nothing, refused instead of reported as R^2 = 1.
  TrainingData copies{Eigen::Matrix2Xd(2, 500), Eigen::Matrix4Xd(4, 500)};
  const TrainingData three = syntheticData(3, 2);
  for (int c = 0; c < 500; ++c) {
    copies.inputs.col(c) = three.inputs.col(c % 3);
    copies.targets.col(c) = three.targets.col(c % 3);
  }
  const Status s = trainStrideModel(copies, TrainingParams(), "t", {}, {}, &m, nullptr);
  EXPECT_NE(s.error.find("only 3 distinct controls"), std::string::npos) << s.error;
  TrainingParams p;
  p.train_fraction = 0.9;
  p.validation_fraction = 0.2;
  EXPECT_FALSE(p.validate().ok());
  p = TrainingParams();
  p.lm.mu_decrease = 2.0;
  EXPECT_NE(p.validate().error.find("mu_decrease"), std::string::npos);
}

}  // namespace
}  // namespace stride_model
