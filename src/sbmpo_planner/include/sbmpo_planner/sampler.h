#pragma once

#include <cstdint>
#include <memory>
#include <random>
#include <string>
#include <vector>

#include "sbmpo_planner/options.h"
#include "sbmpo_planner/types.h"

namespace sbmpo_planner {

/// Draws the controls u(k) an expansion propagates (SBMPO's "Sampler", Section II-A).
///
/// Contract: sample() depends only on the sampler's construction arguments and @p node_key, never
/// on the order of calls, so that a search that revisits a node (LPA*'s replan()) sees the same
/// branches as a fresh search. Every returned control lies inside the domain.
class Sampler {
 public:
  virtual ~Sampler() = default;
  /// Replaces @p out with the controls for expanding the node whose grid cell is @p node_key.
  virtual void sample(std::uint64_t node_key, std::vector<GaitCommand>* out) = 0;
  /// True when every node gets the same controls (their predictions can then be cached).
  virtual bool fixedSet() const = 0;
  /// Controls returned per call.
  virtual int samplesPerExpansion() const = 0;
  virtual std::string name() const = 0;
};

/// The first n points of the 2-D Halton sequence (bases 2 and 3) after @p skip, scaled to the
/// domain: a low-discrepancy set, the same for every node.
class HaltonSampler : public Sampler {
 public:
  HaltonSampler(const ControlDomain& domain, int n, std::uint64_t skip = 0);
  void sample(std::uint64_t node_key, std::vector<GaitCommand>* out) override;
  bool fixedSet() const override { return true; }
  int samplesPerExpansion() const override { return static_cast<int>(set_.size()); }
  std::string name() const override { return "halton"; }

 private:
  std::vector<GaitCommand> set_;
};

/// A uniform nf x ndy grid including the domain's corners, nf = max(2, round(sqrt(n))),
/// ndy = the odd number nearest n / nf (so DY = 0, straight strides, is always in the set).
class GridSampler : public Sampler {
 public:
  GridSampler(const ControlDomain& domain, int n);
  void sample(std::uint64_t node_key, std::vector<GaitCommand>* out) override;
  bool fixedSet() const override { return true; }
  int samplesPerExpansion() const override { return static_cast<int>(set_.size()); }
  std::string name() const override { return "grid"; }

 private:
  std::vector<GaitCommand> set_;
};

/// n controls that differ only in DY, all at one stride frequency: DY evenly spaced over the
/// domain's range, both ends included (odd n puts one at the centre, DY = 0 in a symmetric
/// domain; n = 1 is the centre alone), the same for every node. With LLAMA's model a stride's
/// frequency barely changes where it goes (its length and turn depend on DY) but sets what it
/// costs, so the Halton set spends most of its samples on strides that land where a cheaper
/// sibling lands (docs/planner.md, "A turn-rate sampler"). Planner::create() picks the frequency
/// whose straight stride costs least per metre unless PlannerParams::turn_frequency sets one.
class TurnSampler : public Sampler {
 public:
  /// @pre @p frequency lies in [domain.f_min, domain.f_max], n >= 1.
  TurnSampler(const ControlDomain& domain, int n, double frequency);
  void sample(std::uint64_t node_key, std::vector<GaitCommand>* out) override;
  bool fixedSet() const override { return true; }
  int samplesPerExpansion() const override { return static_cast<int>(set_.size()); }
  std::string name() const override { return "turns"; }
  double frequency() const { return frequency_; }

 private:
  double frequency_;
  std::vector<GaitCommand> set_;
};

/// n uniform random controls per node from the sampler's own 64-bit Mersenne twister, reseeded
/// for every node from (seed, node key): fixed seeds give identical searches, and different nodes
/// get different branches.
class RandomSampler : public Sampler {
 public:
  RandomSampler(const ControlDomain& domain, int n, std::uint64_t seed);
  void sample(std::uint64_t node_key, std::vector<GaitCommand>* out) override;
  bool fixedSet() const override { return false; }
  int samplesPerExpansion() const override { return n_; }
  std::string name() const override { return "random"; }

 private:
  ControlDomain domain_;
  int n_;
  std::uint64_t seed_;
  std::mt19937_64 rng_;
};

/// Radical inverse of @p index in @p base (the van der Corput sequence), in [0, 1).
double radicalInverse(std::uint64_t index, int base);

/// n >= 1. @p frequency [Hz] is the turns sampler's (inside the domain's f range; the other kinds
/// ignore it).
Status makeSampler(SamplerKind kind, const ControlDomain& domain, int n, std::uint64_t seed,
                   std::unique_ptr<Sampler>* out, double frequency = 0.0);

}  // namespace sbmpo_planner
