#pragma once

// Fixtures shared by the stride_model tests.

#include <unistd.h>

#include <string>

#include "stride_model/random.h"
#include "stride_model/stride_model.h"

namespace stride_model {
namespace test {

/// A StrideMlp with seeded random weights of order one.
inline StrideMlp randomNetwork(std::uint64_t seed) {
  Random rng(seed);
  StrideMlp net;
  Eigen::VectorXd p(StrideMlp::kNumParams);
  for (Eigen::Index i = 0; i < p.size(); ++i) p(i) = rng.uniform(-1.0, 1.0);
  net.setParameters(p);
  return net;
}

/// A complete model with random weights, plausible normalisation and filled metadata.
inline StrideModel randomModel(std::uint64_t seed, const ControlDomain& domain = ControlDomain()) {
  Normalization<2> in;
  in.offset << 3.62, 0.0;
  in.scale << 1.12, 0.12;
  Normalization<4> out;
  out.offset << 0.01, 1.1, -0.002, 900.0;
  out.scale << 0.5, 0.3, 0.02, 150.0;
  ModelMetadata md;
  md.source = "test";
  md.samples = 1234;
  md.train_samples = 864;
  md.validation_samples = 185;
  md.test_samples = 185;
  md.r2_train = {{{0.99, 0.98, 0.7, 0.995}}, 0.91625};
  md.r2_val = {{{0.981, 0.97, 0.65, 0.99}}, 0.89775};
  md.r2_test = {{{0.98, 0.96, 0.6, 0.99}}, 0.8825};
  md.r2_validation = md.r2_val.overall;
  md.dataset_hash = "fnv1a64:0123456789abcdef";
  md.seed = seed;
  md.training_date = "2024-01-02T03:04:05Z";
  md.epochs = 23;
  md.best_epoch = 17;
  md.stop_reason = "validation error did not improve for 6 epochs";
  md.data_files = {"a.bag", "b.bag"};
  return StrideModel(randomNetwork(seed), in, out, domain, md);
}

/// A fresh path under /tmp for this test process.
inline std::string tempPath(const std::string& name) {
  return "/tmp/stride_model_test_" + std::to_string(::getpid()) + "_" + name;
}

}  // namespace test
}  // namespace stride_model
