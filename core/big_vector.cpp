#include "core/big_vector.h"

#include <sys/mman.h>
#include <unistd.h>

#include <algorithm>
#include <cstdint>
#include <mutex>
#include <vector>

namespace sightline::core {

namespace {

constexpr std::size_t kHuge = std::size_t{2} << 20;

// Large blocks freed through huge_page_free, kept for the next request of
// about their size: a program that renders frame after frame (or view after
// view) then reuses its arrays' pages instead of faulting and clearing them
// again, as a GPU driver keeps its buffers. At most kMaxBlocks blocks and
// the smaller of 2 GiB and an eighth of the machine's memory (this file is
// also built into the image codec module, so it stands alone); none under
// AddressSanitizer, whose
// use-after-free reports need freed memory to stay freed.
#if defined(__SANITIZE_ADDRESS__)
constexpr bool kReuse = false;
#elif defined(__has_feature)
#if __has_feature(address_sanitizer)
constexpr bool kReuse = false;
#else
constexpr bool kReuse = true;
#endif
#else
constexpr bool kReuse = true;
#endif
constexpr std::size_t kMaxBlocks = 32;

struct Block {
  void* data;
  std::size_t bytes;  // a multiple of kHuge
};

struct BlockCache {
  std::mutex mutex;
  std::vector<Block> blocks;  // oldest first
  std::size_t bytes = 0;
};

std::size_t cache_limit() {
  static const std::size_t limit = [] {
    const long pages = sysconf(_SC_PHYS_PAGES), page = sysconf(_SC_PAGE_SIZE);
    const std::size_t physical =
        pages > 0 && page > 0 ? std::size_t(pages) * std::size_t(page) : std::size_t{0};
    return std::min(std::size_t{2} << 30, physical / 8);
  }();
  return limit;
}

BlockCache& cache() {
  static BlockCache* c = new BlockCache;  // never destroyed: frees may come during exit
  return *c;
}

}  // namespace

void* huge_page_allocate(std::size_t bytes) noexcept {
  if (bytes < 2 * kHuge) return std::malloc(bytes ? bytes : 1);
  const std::size_t rounded = (bytes + kHuge - 1) / kHuge * kHuge;
  if (rounded < bytes) return nullptr;
  if (kReuse) {
    BlockCache& c = cache();
    const std::lock_guard lock(c.mutex);
    // The smallest kept block that holds the request and is less than twice it.
    std::size_t best = c.blocks.size();
    for (std::size_t i = 0; i < c.blocks.size(); ++i)
      if (c.blocks[i].bytes >= rounded && c.blocks[i].bytes / 2 < rounded &&
          (best == c.blocks.size() || c.blocks[i].bytes < c.blocks[best].bytes))
        best = i;
    if (best < c.blocks.size()) {
      void* p = c.blocks[best].data;
      c.bytes -= c.blocks[best].bytes;
      c.blocks.erase(c.blocks.begin() + std::ptrdiff_t(best));
      return p;
    }
  }
  void* p = std::aligned_alloc(kHuge, rounded);
  if (p) madvise(p, rounded, MADV_HUGEPAGE);  // advice only: failure is harmless
  return p;
}

void huge_page_free(void* data, std::size_t bytes) noexcept {
  if (!data) return;
  const std::size_t rounded = (bytes + kHuge - 1) / kHuge * kHuge;
  const std::size_t limit = kReuse && bytes >= 2 * kHuge ? cache_limit() : 0;
  if (rounded > limit) {
    std::free(data);
    return;
  }
  std::vector<void*> released;
  {
    BlockCache& c = cache();
    const std::lock_guard lock(c.mutex);
    try {
      c.blocks.push_back({data, rounded});
    } catch (...) {
      std::free(data);
      return;
    }
    c.bytes += rounded;
    while (c.blocks.size() > kMaxBlocks || c.bytes > limit) {
      released.push_back(c.blocks.front().data);
      c.bytes -= c.blocks.front().bytes;
      c.blocks.erase(c.blocks.begin());
    }
  }
  for (void* p : released) std::free(p);
}

void advise_huge_pages(const void* data, std::size_t bytes) noexcept {
  constexpr auto huge = std::uintptr_t{kHuge};
  const auto begin = (reinterpret_cast<std::uintptr_t>(data) + huge - 1) / huge * huge;
  const auto end = (reinterpret_cast<std::uintptr_t>(data) + bytes) / huge * huge;
  if (end > begin) madvise(reinterpret_cast<void*>(begin), end - begin, MADV_HUGEPAGE);
}

}  // namespace sightline::core
