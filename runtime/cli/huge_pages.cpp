// runtime/cli/huge_pages.h: the main heap in transparent huge pages.
#include "runtime/cli/huge_pages.h"

#include <cstdint>
#include <cstdlib>
#include <limits>

#if defined(__GLIBC__)
#include <malloc.h>
#include <sys/mman.h>
#include <unistd.h>
#endif

namespace intgrl::cli {

#if defined(__GLIBC__) && defined(MADV_HUGEPAGE)

namespace {

// Address space, not memory: only the pages written are backed. Large
// enough for the largest model lang/limits.h admits (1,000,000 elements,
// about 260 bytes each) with its code.
constexpr std::size_t kHeapReserve = std::size_t{1} << 30;
// glibc's largest threshold for serving a request from mmap (32 MB on a
// 64-bit system): below it, requests come from the heap.
constexpr int kMmapThreshold = 32 << 20;
constexpr std::uintptr_t kHugePage = std::uintptr_t{2} << 20;

}  // namespace

void UseHugePagesForTheHeap() {
  // mallopt returns 0 where it is not glibc's allocator that serves malloc
  // (a sanitizer's interceptors): then leave everything as it is.
  if (mallopt(M_MMAP_THRESHOLD, kMmapThreshold) == 0) return;
  mallopt(M_TRIM_THRESHOLD, std::numeric_limits<int>::max());
  mallopt(M_TOP_PAD, static_cast<int>(kHeapReserve));
  // A request larger than the heap's free top makes glibc extend the heap,
  // by the request plus M_TOP_PAD, in one sbrk. Freed, the probe joins the
  // heap's free top, which the trim threshold keeps (below the top's size,
  // free would give the top back down to M_TOP_PAD).
  void* probe = std::malloc(std::size_t{4} << 20);
  const auto probe_at = reinterpret_cast<std::uintptr_t>(probe);
  std::free(probe);
  mallopt(M_TOP_PAD, 128 << 10);  // glibc's default, for any later extension
  if (probe_at == 0) return;
  // From the first huge page boundary in the new part of the heap.
  const auto begin = (probe_at + kHugePage - 1) & ~(kHugePage - 1);
  const auto end = reinterpret_cast<std::uintptr_t>(sbrk(0));
  // sbrk failed, or glibc served the probe from mmap: no heap to advise.
  if (end == static_cast<std::uintptr_t>(-1) || end <= begin + kHugePage) return;
  madvise(reinterpret_cast<void*>(begin), end - begin, MADV_HUGEPAGE);
}

#else

void UseHugePagesForTheHeap() {}

#endif

}  // namespace intgrl::cli
