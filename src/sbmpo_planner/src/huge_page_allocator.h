#pragma once

#include <sys/mman.h>

#include <cstddef>
#include <cstdlib>
#include <new>

namespace sbmpo_planner {

/// Blocks aligned to cache lines; blocks of 2 MB and more (a search's strides and nodes) aligned
/// to 2 MB and offered to the kernel for transparent huge pages, so that a first search takes a few
/// huge-page faults instead of thousands of 4 kB ones (docs/planner.md, "First solve").
template <class T>
struct HugePageAllocator {
  using value_type = T;
  static constexpr std::size_t kHuge = std::size_t{2} << 20;
  HugePageAllocator() = default;
  template <class U>
  HugePageAllocator(const HugePageAllocator<U>&) {}
  T* allocate(std::size_t n) {
    const std::size_t bytes = n * sizeof(T);
    if (bytes < kHuge) {  // cache-line aligned (the nodes are laid out in lines)
      void* p = std::aligned_alloc(64, (bytes + 63) & ~std::size_t{63});
      if (p == nullptr) throw std::bad_alloc();
      return static_cast<T*>(p);
    }
    const std::size_t rounded = (bytes + kHuge - 1) & ~(kHuge - 1);  // aligned_alloc wants a multiple
    void* p = std::aligned_alloc(kHuge, rounded);
    if (p == nullptr) throw std::bad_alloc();
#ifdef MADV_HUGEPAGE
    madvise(p, rounded, MADV_HUGEPAGE);  // a hint: refused is fine
#endif
    return static_cast<T*>(p);
  }
  void deallocate(T* p, std::size_t /*n*/) { std::free(p); }
  template <class U>
  bool operator==(const HugePageAllocator<U>&) const {
    return true;
  }
  template <class U>
  bool operator!=(const HugePageAllocator<U>&) const {
    return false;
  }
};

}  // namespace sbmpo_planner
