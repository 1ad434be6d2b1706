#include "stride_model/detail/mlp_kernel.h"

#include <cstdlib>
#include <cstring>
#include <string>
#include <vector>

namespace stride_model {
namespace detail {

void predictBaseline(const PackedStrideMlp& m, const double* controls, long n, double* out);
#ifdef STRIDE_MODEL_HAVE_X86_KERNELS
void predictAvx2Fma(const PackedStrideMlp& m, const double* controls, long n, double* out);
void predictAvx512(const PackedStrideMlp& m, const double* controls, long n, double* out);
#endif

namespace {

struct Choice {
  PredictKernel kernel;
  const char* name;
};

/// Fastest first.
std::vector<Choice> supported() {
  std::vector<Choice> list;
#ifdef STRIDE_MODEL_HAVE_X86_KERNELS
  // libgcc's CPU detection also checks that the OS saves the vector registers (XCR0).
  __builtin_cpu_init();
  if (__builtin_cpu_supports("avx512f") && __builtin_cpu_supports("avx512dq") && __builtin_cpu_supports("avx512vl") &&
      __builtin_cpu_supports("avx512bw"))
    list.push_back({predictAvx512, "avx512"});
  if (__builtin_cpu_supports("avx2") && __builtin_cpu_supports("fma")) list.push_back({predictAvx2Fma, "avx2-fma"});
#endif
  list.push_back({predictBaseline, "baseline"});
  return list;
}

Choice choose() {
  const std::vector<Choice> list = supported();
  // Diagnostics and benchmarks may ask for a slower kernel; an unknown or unsupported name is ignored.
  if (const char* wanted = std::getenv("STRIDE_MODEL_KERNEL")) {
    for (const Choice& c : list)
      if (std::strcmp(c.name, wanted) == 0) return c;
  }
  return list.front();
}

const Choice& chosen() {
  static const Choice c = choose();
  return c;
}

}  // namespace

PredictKernel selectPredictKernel() { return chosen().kernel; }

PredictKernel predictKernelByName(const std::string& name) {
  for (const Choice& c : supported())
    if (name == c.name) return c.kernel;
  return nullptr;
}
const char* predictKernelName() { return chosen().name; }

}  // namespace detail
}  // namespace stride_model
