#pragma once

#include <cstdint>
#include <cstring>

namespace sbmpo_planner {

struct Key {
  double k1, k2;
};

/// A queue key as the bit patterns of its two doubles, which are non-negative (costs and
/// heuristics; -0.0 becomes +0.0) and then order like the doubles. The heap compares integers, so
/// picking the smaller child needs no branch on the outcome, which cannot be predicted.
struct HeapKey {
  std::uint64_t k1, k2;
  static HeapKey of(const Key& k) {
    HeapKey h;
    const double a = k.k1 + 0.0, b = k.k2 + 0.0;
    std::memcpy(&h.k1, &a, sizeof a);
    std::memcpy(&h.k2, &b, sizeof b);
    return h;
  }
  bool operator<(const HeapKey& o) const { return (k1 < o.k1) | ((k1 == o.k1) & (k2 < o.k2)); }
};

struct HeapEntry {
  HeapKey key;
  std::int32_t node;
};

}  // namespace sbmpo_planner
