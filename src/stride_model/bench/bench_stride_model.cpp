// Timing of StrideModel::predict() and predictBatch() on one core.
//   rosrun stride_model bench_stride_model [--benchmark_filter=...]
#include <benchmark/benchmark.h>

#include <cstdlib>
#include <iostream>

#include "stride_model/random.h"
#include "stride_model/stride_model.h"

namespace {

const stride_model::StrideModel& model() {
  static const stride_model::StrideModel m = [] {
    stride_model::StrideModel loaded;
    const auto s = stride_model::StrideModel::load(STRIDE_MODEL_SOURCE_DIR "/models/default.json", &loaded);
    if (!s.ok()) {
      std::cerr << s.error << std::endl;
      std::exit(1);
    }
    return loaded;
  }();
  return m;
}

Eigen::Matrix2Xd controls(Eigen::Index n) {
  const stride_model::ControlDomain& d = model().domain();
  stride_model::Random rng(3);
  Eigen::Matrix2Xd c(2, n);
  for (Eigen::Index i = 0; i < n; ++i) c.col(i) << rng.uniform(d.f_min, d.f_max), rng.uniform(d.dy_min, d.dy_max);
  return c;
}

void BM_PredictSingle(benchmark::State& state) {
  const stride_model::StrideModel& m = model();
  const Eigen::Matrix2Xd c = controls(1024);
  Eigen::Index i = 0;
  for (auto _ : state) {
    const stride_model::Prediction p = m.predict(c(0, i), c(1, i));
    benchmark::DoNotOptimize(p);
    i = (i + 1) & 1023;
  }
  state.SetItemsProcessed(state.iterations());
  state.SetLabel(stride_model::detail::predictKernelName());
}
BENCHMARK(BM_PredictSingle);

// The Eigen evaluation that training and the Jacobians use (normalised units), for comparison.
void BM_NetworkEigenSingle(benchmark::State& state) {
  const stride_model::StrideMlp& net = model().network();
  const Eigen::Matrix2Xd c = controls(1024);
  Eigen::Index i = 0;
  for (auto _ : state) {
    const Eigen::Vector4d y = net.evaluate(model().inputNormalization().normalize(c.col(i)));
    benchmark::DoNotOptimize(y.data());
    i = (i + 1) & 1023;
  }
  state.SetItemsProcessed(state.iterations());
}
BENCHMARK(BM_NetworkEigenSingle);

void BM_PredictBatch(benchmark::State& state) {
  const stride_model::StrideModel& m = model();
  const Eigen::Matrix2Xd c = controls(state.range(0));
  Eigen::Matrix4Xd out(4, state.range(0));
  for (auto _ : state) {
    m.predictBatch(c, &out);
    benchmark::DoNotOptimize(out.data());
    benchmark::ClobberMemory();
  }
  state.SetItemsProcessed(state.iterations() * state.range(0));
  state.SetLabel(stride_model::detail::predictKernelName());
}
BENCHMARK(BM_PredictBatch)->Arg(8)->Arg(64)->Arg(1024);

void BM_Jacobian(benchmark::State& state) {
  const stride_model::StrideModel& m = model();
  const Eigen::Matrix2Xd c = controls(1024);
  Eigen::Index i = 0;
  for (auto _ : state) {
    const auto j = m.jacobian(c(0, i), c(1, i));
    benchmark::DoNotOptimize(j.data());
    i = (i + 1) & 1023;
  }
  state.SetItemsProcessed(state.iterations());
}
BENCHMARK(BM_Jacobian);

}  // namespace

BENCHMARK_MAIN();
