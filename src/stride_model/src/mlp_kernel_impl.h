// Body of the prediction kernel. Included by one translation unit per instruction set, each
// defining STRIDE_MODEL_KERNEL_NAME; everything here has internal linkage or that unique name, and
// nothing is included that defines inline functions with external linkage (so no ODR clash
// between the builds). The loops are written for the auto-vectoriser: fixed trip counts,
// contiguous inner loops, and several independent accumulators so that FMA latency does not
// serialise the sums (the summation order therefore differs from Eigen's by rounding only).
#include "stride_model/detail/mlp_kernel.h"
#include "stride_model/detail/sigmoid.h"

namespace stride_model {
namespace detail {

namespace {

constexpr int kBlock = 8;  // samples evaluated together by predictBlock()
constexpr int kSplit = 4;  // partial sums per accumulator in predictOne()

/// One sample, vectorised over the hidden units.
inline void predictOne(const PackedStrideMlp& m, double f, double dy, double* __restrict out) {
  const double x0 = (f - m.in_offset[0]) * m.in_inv_scale[0];
  const double x1 = (dy - m.in_offset[1]) * m.in_inv_scale[1];
  double h1[kKernelH1];
  for (int i = 0; i < kKernelH1; ++i) h1[i] = m.w1[0][i] * x0 + m.w1[1][i] * x1 + m.b1[i];
  sigmoidInPlace(h1, kKernelH1);
  double part[kSplit][kKernelH2] = {};
  for (int j = 0; j < kKernelH1; j += kSplit)
    for (int s = 0; s < kSplit; ++s)
      for (int i = 0; i < kKernelH2; ++i) part[s][i] += m.w2[j + s][i] * h1[j + s];
  double h2[kKernelH2];
  for (int i = 0; i < kKernelH2; ++i) h2[i] = m.b2[i] + ((part[0][i] + part[1][i]) + (part[2][i] + part[3][i]));
  sigmoidInPlace(h2, kKernelH2);
  double y[kSplit][kKernelOut] = {};
  for (int j = 0; j < kKernelH2; j += kSplit)
    for (int s = 0; s < kSplit; ++s)
      for (int k = 0; k < kKernelOut; ++k) y[s][k] += m.w3[j + s][k] * h2[j + s];
  for (int k = 0; k < kKernelOut; ++k)
    out[k] = (m.b3[k] + ((y[0][k] + y[1][k]) + (y[2][k] + y[3][k]))) * m.out_scale[k] + m.out_offset[k];
}

/// kBlock samples, vectorised over the samples (structure of arrays).
inline void predictBlock(const PackedStrideMlp& m, const double* __restrict controls, double* __restrict out) {
  double x0[kBlock], x1[kBlock];
  for (int s = 0; s < kBlock; ++s) {
    x0[s] = (controls[2 * s] - m.in_offset[0]) * m.in_inv_scale[0];
    x1[s] = (controls[2 * s + 1] - m.in_offset[1]) * m.in_inv_scale[1];
  }
  double h1[kKernelH1][kBlock];
  for (int i = 0; i < kKernelH1; ++i)
    for (int s = 0; s < kBlock; ++s) h1[i][s] = m.w1[0][i] * x0[s] + m.w1[1][i] * x1[s] + m.b1[i];
  sigmoidInPlace(&h1[0][0], kKernelH1 * kBlock);
  // Accumulators per output unit stay in registers while j runs; the out-of-order core overlaps
  // consecutive units, so the FMA chains do not serialise.
  double h2[kKernelH2][kBlock];
  for (int i = 0; i < kKernelH2; ++i) {
    double acc[kBlock];
    for (int s = 0; s < kBlock; ++s) acc[s] = m.b2[i];
    for (int j = 0; j < kKernelH1; ++j)
      for (int s = 0; s < kBlock; ++s) acc[s] += m.w2[j][i] * h1[j][s];
    for (int s = 0; s < kBlock; ++s) h2[i][s] = acc[s];
  }
  sigmoidInPlace(&h2[0][0], kKernelH2 * kBlock);
  for (int k = 0; k < kKernelOut; ++k) {
    double acc[kBlock];
    for (int s = 0; s < kBlock; ++s) acc[s] = m.b3[k];
    for (int j = 0; j < kKernelH2; ++j)
      for (int s = 0; s < kBlock; ++s) acc[s] += m.w3[j][k] * h2[j][s];
    for (int s = 0; s < kBlock; ++s) out[kKernelOut * s + k] = acc[s] * m.out_scale[k] + m.out_offset[k];
  }
}

}  // namespace

void STRIDE_MODEL_KERNEL_NAME(const PackedStrideMlp& m, const double* controls, long n, double* out) {
  long c = 0;
  for (; c + kBlock <= n; c += kBlock) predictBlock(m, controls + 2 * c, out + kKernelOut * c);
  for (; c < n; ++c) predictOne(m, controls[2 * c], controls[2 * c + 1], out + kKernelOut * c);
}

}  // namespace detail
}  // namespace stride_model
