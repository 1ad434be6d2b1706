#include "sbmpo_planner/sampler.h"

#include <algorithm>
#include <cmath>
#include <cstdio>

namespace sbmpo_planner {

double radicalInverse(std::uint64_t index, int base) {
  double result = 0.0;
  double digit_weight = 1.0 / base;
  while (index > 0) {
    result += static_cast<double>(index % base) * digit_weight;
    index /= base;
    digit_weight /= base;
  }
  return result;
}

HaltonSampler::HaltonSampler(const ControlDomain& domain, int n, std::uint64_t skip) {
  set_.reserve(static_cast<size_t>(std::max(n, 0)));
  // Index 0 is the corner (0, 0); start at 1 so that the set is centred in the domain.
  for (int i = 0; i < n; ++i) {
    const std::uint64_t index = skip + static_cast<std::uint64_t>(i) + 1;
    set_.push_back(domain.fromUnit(radicalInverse(index, 2), radicalInverse(index, 3)));
  }
}

void HaltonSampler::sample(std::uint64_t /*node_key*/, std::vector<GaitCommand>* out) { *out = set_; }

GridSampler::GridSampler(const ControlDomain& domain, int n) {
  const int nf = std::max(2, static_cast<int>(std::lround(std::sqrt(std::max(n, 1)))));
  int ndy = std::max(1, static_cast<int>(std::lround(static_cast<double>(n) / nf)));
  if (ndy % 2 == 0) ++ndy;
  for (int i = 0; i < nf; ++i) {
    for (int j = 0; j < ndy; ++j) {
      const double b = ndy == 1 ? 0.5 : static_cast<double>(j) / (ndy - 1);
      set_.push_back(domain.fromUnit(static_cast<double>(i) / (nf - 1), b));
    }
  }
}

void GridSampler::sample(std::uint64_t /*node_key*/, std::vector<GaitCommand>* out) { *out = set_; }

TurnSampler::TurnSampler(const ControlDomain& domain, int n, double frequency) : frequency_(frequency) {
  const int count = std::max(n, 1);
  set_.reserve(static_cast<size_t>(count));
  for (int i = 0; i < count; ++i) {
    const double b = count == 1 ? 0.5 : static_cast<double>(i) / (count - 1);
    set_.push_back({frequency, domain.dy_min + b * (domain.dy_max - domain.dy_min)});
  }
}

void TurnSampler::sample(std::uint64_t /*node_key*/, std::vector<GaitCommand>* out) { *out = set_; }

RandomSampler::RandomSampler(const ControlDomain& domain, int n, std::uint64_t seed)
    : domain_(domain), n_(n), seed_(seed) {}

void RandomSampler::sample(std::uint64_t node_key, std::vector<GaitCommand>* out) {
  // splitmix64 finaliser: nearby keys give unrelated streams.
  std::uint64_t z = seed_ + 0x9E3779B97F4A7C15ull * (node_key + 1);
  z = (z ^ (z >> 30)) * 0xBF58476D1CE4E5B9ull;
  z = (z ^ (z >> 27)) * 0x94D049BB133111EBull;
  rng_.seed(z ^ (z >> 31));
  std::uniform_real_distribution<double> unit(0.0, 1.0);
  out->resize(static_cast<size_t>(n_));
  for (GaitCommand& u : *out) {
    const double a = unit(rng_);
    u = domain_.fromUnit(a, unit(rng_));
  }
}

Status makeSampler(SamplerKind kind, const ControlDomain& domain, int n, std::uint64_t seed,
                   std::unique_ptr<Sampler>* out, double frequency) {
  if (n < 1) return Status::failure("samples_per_expansion must be at least 1");
  if (kind == SamplerKind::kHalton) {
    *out = std::make_unique<HaltonSampler>(domain, n, seed);
  } else if (kind == SamplerKind::kGrid) {
    *out = std::make_unique<GridSampler>(domain, n);
  } else if (kind == SamplerKind::kRandom) {
    *out = std::make_unique<RandomSampler>(domain, n, seed);
  } else {
    if (!(frequency >= domain.f_min && frequency <= domain.f_max)) {
      char text[160];
      std::snprintf(text, sizeof(text), "turns sampler: frequency %.3g Hz outside the domain's [%.3g, %.3g] Hz",
                    frequency, domain.f_min, domain.f_max);
      return Status::failure(text);
    }
    *out = std::make_unique<TurnSampler>(domain, n, frequency);
  }
  return Status::success();
}

}  // namespace sbmpo_planner
