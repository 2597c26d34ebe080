#pragma once

#include <sys/mman.h>

#include <cstddef>
#include <cstdlib>
#include <mutex>
#include <new>
#include <type_traits>
#include <utility>
#include <vector>

namespace erp {

// Huge-page blocks freed and kept for the next allocation of their size. A renderer allocates
// the same few window-sized buffers at every frame, and a fresh block costs a page fault and the
// kernel's clearing of each 2 MiB page: at 128^3 that was a tenth of a frame. A block is freed
// instead when the kept ones would pass kKeptBlocks or kKeptBytes.
class HugeBlockCache {
 public:
  static constexpr std::size_t kKeptBlocks = 8;
  static constexpr std::size_t kKeptBytes = std::size_t{256} << 20;

  // A kept block of exactly `bytes`, or nullptr.
  static void* take(std::size_t bytes) {
    State& s = state();
    std::lock_guard<std::mutex> lock(s.mutex);
    for (Block& b : s.blocks) {
      if (b.bytes != bytes) continue;
      void* p = b.p;
      s.kept -= bytes;
      b = s.blocks.back();
      s.blocks.pop_back();
      return p;
    }
    return nullptr;
  }
  static std::size_t kept_blocks() {
    State& s = state();
    std::lock_guard<std::mutex> lock(s.mutex);
    return s.blocks.size();
  }
  // Keeps a block; false when there is no room and the caller frees it.
  static bool keep(void* p, std::size_t bytes) {
    State& s = state();
    std::lock_guard<std::mutex> lock(s.mutex);
    if (s.blocks.size() >= kKeptBlocks || s.kept + bytes > kKeptBytes) return false;
    s.blocks.push_back({p, bytes});
    s.kept += bytes;
    return true;
  }

 private:
  struct Block {
    void* p;
    std::size_t bytes;
  };
  struct State {
    std::mutex mutex;
    std::vector<Block> blocks;
    std::size_t kept = 0;
  };
  // Never destroyed: a large buffer with static storage may be freed after any destructor here
  // would have run. What it keeps at exit is the process's to release.
  static State& state() {
    static State* s = new State;
    return *s;
  }
};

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
      const std::size_t rounded = rounded_bytes(bytes);
      p = HugeBlockCache::take(rounded);
      if (p != nullptr) return static_cast<T*>(p);
      p = std::aligned_alloc(kHugePage, rounded);
      if (p != nullptr) madvise(p, rounded, MADV_HUGEPAGE);
    } else {
      p = std::malloc(bytes == 0 ? 1 : bytes);
    }
    if (p == nullptr) throw std::bad_alloc();
    return static_cast<T*>(p);
  }
  void deallocate(T* p, std::size_t n) noexcept {
    const std::size_t bytes = n * sizeof(T);
    if (bytes >= kHugePage / 2 && HugeBlockCache::keep(p, rounded_bytes(bytes))) return;
    std::free(p);
  }
  static std::size_t rounded_bytes(std::size_t bytes) {
    return (bytes + kHugePage - 1) / kHugePage * kHugePage;
  }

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

// The same, but resize() leaves new elements uninitialised: for buffers written whole before
// they are read, where zeroing tens of megabytes costs as much as filling them. That holds for
// trivially copyable elements even when they have default member initialisers (an RGBA of
// zeros); others are default-initialised.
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
    if constexpr (!(std::is_trivially_copyable_v<U> && std::is_trivially_destructible_v<U>)) {
      ::new (static_cast<void*>(p)) U;
    }
  }
  template <typename U, typename... Args>
  void construct(U* p, Args&&... args) {
    ::new (static_cast<void*>(p)) U(std::forward<Args>(args)...);
  }
};

template <typename T>
using UninitialisedLargeVector = std::vector<T, UninitialisedLargePageAllocator<T>>;

}  // namespace erp
