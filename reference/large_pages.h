#pragma once

#include <sys/mman.h>

#include <cstddef>
#include <cstdlib>
#include <new>
#include <utility>
#include <vector>

namespace erp {

// An allocator for the renderer's large buffers (volumes, ray buffers, images) that asks the
// kernel for transparent huge pages. A frame touches tens of megabytes of fresh memory, and at
// 4 KiB per page fault that costs as much as sampling a region; 2 MiB pages fault 512 times
// less often. Where huge pages are disabled, madvise is a no-op and this is plain malloc.
template <typename T>
struct LargePageAllocator {
  using value_type = T;
  static constexpr std::size_t kHugePage = std::size_t{2} << 20;

  LargePageAllocator() = default;
  template <typename U>
  LargePageAllocator(const LargePageAllocator<U>&) noexcept {}

  T* allocate(std::size_t n) {
    if (n > static_cast<std::size_t>(-1) / sizeof(T)) throw std::bad_array_new_length();
    const std::size_t bytes = n * sizeof(T);
    void* p = nullptr;
    if (bytes >= kHugePage / 2) {
      const std::size_t rounded = (bytes + kHugePage - 1) / kHugePage * kHugePage;
      p = std::aligned_alloc(kHugePage, rounded);
      if (p != nullptr) madvise(p, rounded, MADV_HUGEPAGE);
    } else {
      p = std::malloc(bytes == 0 ? 1 : bytes);
    }
    if (p == nullptr) throw std::bad_alloc();
    return static_cast<T*>(p);
  }
  void deallocate(T* p, std::size_t) noexcept { std::free(p); }

  template <typename U>
  bool operator==(const LargePageAllocator<U>&) const noexcept {
    return true;
  }
  template <typename U>
  bool operator!=(const LargePageAllocator<U>&) const noexcept {
    return false;
  }
};

template <typename T>
using LargeVector = std::vector<T, LargePageAllocator<T>>;

// The same, but resize() leaves new elements default-initialised (uninitialised for plain
// integers): for buffers written whole before they are read, where zeroing tens of megabytes
// costs as much as filling them.
template <typename T>
struct UninitialisedLargePageAllocator : LargePageAllocator<T> {
  template <typename U>
  struct rebind {
    using other = UninitialisedLargePageAllocator<U>;
  };
  UninitialisedLargePageAllocator() = default;
  template <typename U>
  UninitialisedLargePageAllocator(const UninitialisedLargePageAllocator<U>&) noexcept {}

  template <typename U>
  void construct(U* p) noexcept {
    ::new (static_cast<void*>(p)) U;
  }
  template <typename U, typename... Args>
  void construct(U* p, Args&&... args) {
    ::new (static_cast<void*>(p)) U(std::forward<Args>(args)...);
  }
};

template <typename T>
using UninitialisedLargeVector = std::vector<T, UninitialisedLargePageAllocator<T>>;

}  // namespace erp
