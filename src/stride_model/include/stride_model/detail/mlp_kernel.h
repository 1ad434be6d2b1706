#pragma once

// Plain-array form of a StrideModel for the prediction kernels. No Eigen types, so that its
// layout does not depend on the instruction set a translation unit is compiled for.

#include <string>

namespace stride_model {
namespace detail {

constexpr int kKernelIn = 2;
constexpr int kKernelH1 = 20;
constexpr int kKernelH2 = 20;
constexpr int kKernelOut = 4;

/// Weights stored so that the kernels' inner loops run over contiguous memory.
struct PackedStrideMlp {
  double w1[kKernelIn][kKernelH1];  //!< w1[j][i] = W1(i, j) (column-major)
  double b1[kKernelH1];
  double w2[kKernelH1][kKernelH2];  //!< w2[j][i] = W2(i, j)
  double b2[kKernelH2];
  double w3[kKernelH2][kKernelOut];  //!< w3[j][k] = W3(k, j)
  double b3[kKernelOut];
  double in_offset[kKernelIn];  //!< normalised input = (raw - offset) * inv_scale
  double in_inv_scale[kKernelIn];
  double out_offset[kKernelOut];  //!< raw output = normalised * scale + offset
  double out_scale[kKernelOut];
};

/// Prediction for @p n controls: @p controls holds (f, dy) pairs, @p out (omega, vx, vy, P) quadruples.
using PredictKernel = void (*)(const PackedStrideMlp& m, const double* controls, long n, double* out);

/// The fastest kernel this CPU runs: the AVX-512 build, else the AVX2+FMA build, else the
/// baseline (SSE2) build of the same source. Chosen once per process; the environment variable
/// STRIDE_MODEL_KERNEL=avx2-fma|baseline picks a slower supported one (for benchmarks).
PredictKernel selectPredictKernel();
/// The kernel of that name if this CPU runs it, else nullptr.
PredictKernel predictKernelByName(const std::string& name);
/// Name of the kernel selectPredictKernel() returns ("avx512", "avx2-fma" or "baseline").
const char* predictKernelName();

}  // namespace detail
}  // namespace stride_model
