#pragma once

#include <cstdint>
#include <random>
#include <vector>

namespace stride_model {

/// Seeded random numbers whose sequence is fixed by the C++ standard (std::mt19937_64 raw
/// output), unlike std::*_distribution whose results differ between standard libraries.
class Random {
 public:
  explicit Random(std::uint64_t seed) : engine_(seed) {}
  /// Uniform in [0, 1).
  double uniform() { return static_cast<double>(engine_() >> 11) * 0x1.0p-53; }
  /// Uniform in [lo, hi).
  double uniform(double lo, double hi) { return lo + (hi - lo) * uniform(); }
  /// Uniform integer in [lo, hi] (tiny modulo bias is irrelevant at these sizes).
  int uniformInt(int lo, int hi) { return lo + static_cast<int>(engine_() % static_cast<std::uint64_t>(hi - lo + 1)); }
  /// Standard normal (Box-Muller, one value per call).
  double normal();
  /// Fisher-Yates permutation of 0 .. n-1.
  std::vector<std::size_t> permutation(std::size_t n);

 private:
  std::mt19937_64 engine_;
};

}  // namespace stride_model
