// The CPU's widest SIMD lanes for doubles, read from its own feature flags
// here (not from runtime::HostLaneWidth, which the tests check against it):
// 8 with AVX-512F, 4 with AVX2 or AVX, else 2.
#pragma once

namespace intgrl::testing {

inline int WidestLanes() {
#if defined(__x86_64__) || defined(__i386__)
  __builtin_cpu_init();
  if (__builtin_cpu_supports("avx512f")) return 8;
  if (__builtin_cpu_supports("avx2") || __builtin_cpu_supports("avx")) return 4;
#endif
  return 2;
}

}  // namespace intgrl::testing
