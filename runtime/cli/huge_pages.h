// Huge pages for the command line's heap. A large model's setup writes
// about 100 MB of symbols, slots and code (the heat equation of 100,000
// cells); in 4 KB pages that is about 25,000 page faults, which cost as much
// CPU time as the setup's instructions. In 2 MB pages it is about 50.
#pragma once

namespace intgrl::cli {

// Reserves address space for the main heap in one piece and advises the
// kernel to back it with transparent huge pages (MADV_HUGEPAGE: used where
// /sys/kernel/mm/transparent_hugepage/enabled is "always" or "madvise",
// ignored where it is "never"). Allocations up to 32 MB then come from that
// heap rather than from mmap calls of their own, and freed memory stays in
// it for reuse (the heap is not trimmed). Does nothing where the C library
// is not glibc or its allocator is replaced (a sanitizer's). Call once, at
// the start of main, before any thread starts.
void UseHugePagesForTheHeap();

}  // namespace intgrl::cli
