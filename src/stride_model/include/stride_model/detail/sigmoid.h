#pragma once

// The logistic sigmoid used by every evaluation of the stride network (training, Jacobians and
// the prediction kernels), written as branch-free scalar code that compilers vectorise, and with
// internal linkage so that kernels compiled with other instruction sets never share a copy.

#include <cstdint>

namespace stride_model {
namespace detail {

/// exp(x) for |x| <= 700 (clamped beyond): x = k ln2 + r, |r| <= ln2 / 2, exp(r) by its Taylor
/// polynomial to r^12 (truncation < 2e-16 relative), 2^k assembled in the exponent bits.
static inline double kernelExp(double x) {
  x = x < -700.0 ? -700.0 : x;
  x = x > 700.0 ? 700.0 : x;
  constexpr double kLog2e = 1.4426950408889634074;
  constexpr double kShifter = 6755399441055744.0;  // 1.5 * 2^52: adding it rounds to an integer
  constexpr double kLn2Hi = 6.93147180369123816490e-01;
  constexpr double kLn2Lo = 1.90821492927058770002e-10;
  double kd = x * kLog2e + kShifter;
  std::uint64_t ki;
  __builtin_memcpy(&ki, &kd, sizeof ki);  // low mantissa bits hold k
  kd -= kShifter;
  const double r = (x - kd * kLn2Hi) - kd * kLn2Lo;
  double p = 1.0 / 479001600.0;  // 1/12!
  p = p * r + 1.0 / 39916800.0;
  p = p * r + 1.0 / 3628800.0;
  p = p * r + 1.0 / 362880.0;
  p = p * r + 1.0 / 40320.0;
  p = p * r + 1.0 / 5040.0;
  p = p * r + 1.0 / 720.0;
  p = p * r + 1.0 / 120.0;
  p = p * r + 1.0 / 24.0;
  p = p * r + 1.0 / 6.0;
  p = p * r + 0.5;
  p = p * r + 1.0;
  p = p * r + 1.0;
  const std::uint64_t bits = (ki << 52) + 0x3ff0000000000000ULL;  // 2^k
  double scale;
  __builtin_memcpy(&scale, &bits, sizeof scale);
  return p * scale;
}

/// 1 / (1 + exp(-z)).
static inline double sigmoid(double z) { return 1.0 / (1.0 + kernelExp(-z)); }

/// sigmoid() of @p n values in place (a loop the compiler vectorises).
static inline void sigmoidInPlace(double* __restrict z, int n) {
  for (int i = 0; i < n; ++i) z[i] = sigmoid(z[i]);
}

}  // namespace detail
}  // namespace stride_model
