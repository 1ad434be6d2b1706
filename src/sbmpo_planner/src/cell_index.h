#pragma once

#include <algorithm>
#include <cstddef>
#include <cstdint>
#include <vector>

namespace sbmpo_planner {

constexpr std::uint64_t kEmptyKey = ~std::uint64_t{0};  //!< a free slot

/// Open-addressing hash map from cell key to node index (linear probing, power-of-two capacity).
/// A key and its value share a slot, so a probe touches one cache line.
class CellIndex {
 public:
  /// Room for @p n keys before the first growth.
  void reserve(std::size_t n) {
    std::size_t capacity = 1024;
    while (capacity < 2 * n) capacity *= 2;
    if (capacity > slots_.size()) resize(capacity);
  }
  void clear() {
    if (slots_.empty()) resize(1024);
    std::fill(slots_.begin(), slots_.end(), Slot{kEmptyKey, -1});
    size_ = 0;
  }
  std::int32_t find(std::uint64_t key) const {
    for (std::size_t i = slot(key);; i = (i + 1) & mask_) {
      if (slots_[i].key == key) return slots_[i].value;
      if (slots_[i].key == kEmptyKey) return -1;
    }
  }
  /// Starts loading the slot of @p key (a hint; a later find or insert of it then hits the cache).
  void prefetch(std::uint64_t key) const { __builtin_prefetch(&slots_[slot(key)]); }
  /// The value stored for @p key, inserting @p value first if the key is new.
  std::int32_t findOrInsert(std::uint64_t key, std::int32_t value, bool* inserted) {
    if (2 * (size_ + 1) > slots_.size()) resize(2 * slots_.size());
    for (std::size_t i = slot(key);; i = (i + 1) & mask_) {
      if (slots_[i].key == key) {
        *inserted = false;
        return slots_[i].value;
      }
      if (slots_[i].key == kEmptyKey) {
        slots_[i] = {key, value};
        ++size_;
        *inserted = true;
        return value;
      }
    }
  }

 private:
  struct Slot {
    std::uint64_t key;
    std::int32_t value;
  };
  std::size_t slot(std::uint64_t key) const {
    return static_cast<std::size_t>((key * 0x9E3779B97F4A7C15ull) >> shift_);
  }
  void resize(std::size_t capacity) {
    std::vector<Slot> old = std::move(slots_);
    slots_.assign(capacity, Slot{kEmptyKey, -1});
    mask_ = capacity - 1;
    shift_ = 64;
    for (std::size_t c = capacity; c > 1; c >>= 1) --shift_;
    size_ = 0;
    for (const Slot& sl : old) {
      if (sl.key == kEmptyKey) continue;
      bool inserted;
      findOrInsert(sl.key, sl.value, &inserted);
    }
  }
  std::vector<Slot> slots_;
  std::size_t mask_ = 0, size_ = 0;
  int shift_ = 64;
};

}  // namespace sbmpo_planner
