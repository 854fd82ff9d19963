#include "render/process_heap.h"

#include <malloc.h>
#include <sys/mman.h>

#include <algorithm>
#include <cstdint>
#include <cstdlib>

namespace render {

void reserveRenderHeap(std::size_t bytes) {
  constexpr std::size_t kHuge = 2u << 20, kMaxThreshold = 32u << 20;  // glibc's largest mmap threshold
  bytes = std::min(bytes, kMaxThreshold - 2 * kHuge);
  // large blocks from the main heap rather than fresh mappings, and the heap kept when they are freed
  if (!mallopt(M_MMAP_THRESHOLD, static_cast<int>(kMaxThreshold))) return;
  mallopt(M_TRIM_THRESHOLD, static_cast<int>(4 * kMaxThreshold));
  auto* block = static_cast<std::uint8_t*>(std::malloc(bytes + kHuge));
  if (!block) return;
  const auto first = (reinterpret_cast<std::uintptr_t>(block) + kHuge - 1) & ~(kHuge - 1);
  madvise(reinterpret_cast<void*>(first), bytes, MADV_HUGEPAGE);
  // one write per page faults the block in (per huge page where granted); volatile, so that it is not elided
  volatile std::uint8_t* p = block;
  for (std::size_t i = 0; i < bytes + kHuge; i += 4096) p[i] = 0;
  std::free(block);
}

}  // namespace render
