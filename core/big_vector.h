#pragma once

#include <cstddef>
#include <cstdlib>
#include <new>
#include <type_traits>
#include <utility>
#include <vector>

namespace sightline::core {

// Memory for large arrays: a block of 4 MiB or more is aligned to 2 MiB and
// marked for transparent huge pages (madvise), so that filling it costs one
// page fault per 2 MiB rather than one per 4 KiB (on a virtual machine a fault
// costs microseconds); smaller blocks come from malloc. Either is released
// with std::free. Returns nullptr when out of memory.
void* huge_page_allocate(std::size_t bytes) noexcept;

// Releases a block of `bytes` from huge_page_allocate. A large block may be
// kept (at most 2 GiB or an eighth of the machine's memory in all) for the next request of
// about its size (its pages then neither fault nor are cleared again);
// anything else goes back to std::free. Blocks from huge_page_allocate may
// also be released with std::free.
void huge_page_free(void* data, std::size_t bytes) noexcept;

// Marks the 2 MiB pages that lie inside [data, data + bytes) for transparent
// huge pages: for a large array that another library allocated (OpenMesh's
// std::vectors), before it is first written. Advice only; nothing happens to
// memory already touched.
void advise_huge_pages(const void* data, std::size_t bytes) noexcept;

// An allocator over huge_page_allocate, for the large per-triangle arrays.
template <class T>
struct HugePageAllocator {
  using value_type = T;

  HugePageAllocator() = default;
  template <class U>
  HugePageAllocator(const HugePageAllocator<U>&) {}

  T* allocate(std::size_t n) {
    if (n > static_cast<std::size_t>(-1) / sizeof(T)) throw std::bad_array_new_length();
    if (void* p = huge_page_allocate(n * sizeof(T))) return static_cast<T*>(p);
    throw std::bad_alloc();
  }
  void deallocate(T* p, std::size_t n) { huge_page_free(p, n * sizeof(T)); }
  template <class U>
  bool operator==(const HugePageAllocator<U>&) const {
    return true;
  }
};

// A std::vector in huge pages once it is large.
template <class T>
using BigVector = std::vector<T, HugePageAllocator<T>>;

// HugePageAllocator that constructs nothing when asked for a value without
// arguments: `resize(n)` then leaves new elements of a trivially copyable type
// as the memory was (no constructor runs, not even default member
// initializers) instead of writing each one (a pass over the memory on one
// thread, which pays its page faults), for arrays that are filled in parallel
// right after. Other types are default-initialized.
template <class T>
struct UninitializedAllocator : HugePageAllocator<T> {
  template <class U>
  struct rebind {
    using other = UninitializedAllocator<U>;
  };
  UninitializedAllocator() = default;
  template <class U>
  UninitializedAllocator(const UninitializedAllocator<U>&) {}

  template <class U>
  void construct(U* p) noexcept(std::is_nothrow_default_constructible_v<U>) {
    // (Trivially copyable aggregates and scalars are implicit-lifetime types:
    // the allocation itself holds them.)
    if constexpr (!std::is_trivially_copyable_v<U>) ::new (static_cast<void*>(p)) U;
  }
  template <class U, class... Args>
  void construct(U* p, Args&&... args) {
    ::new (static_cast<void*>(p)) U(std::forward<Args>(args)...);
  }
};

// A BigVector whose resize(n) does not write the new elements.
template <class T>
using BigBuffer = std::vector<T, UninitializedAllocator<T>>;

}  // namespace sightline::core
