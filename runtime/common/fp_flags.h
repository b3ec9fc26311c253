// The IEEE exception flags of the floating-point unit: invalid operation
// (0/0, SQRT(-1.), Inf - Inf, a conversion to integer out of range),
// division by zero and overflow. They are sticky, so clearing them before
// an accepted point's evaluation and reading them after says whether any
// operation of it, including one whose NaN or Inf a comparison or AMAX1
// then dropped, made a value that is not finite (fault_check.h).
//
// On x86-64 the flags are read from MXCSR directly: <cfenv>'s calls also
// save and restore the x87 environment, which costs more than the check is
// worth once per step, and neither intgrl nor the libm it calls does double
// arithmetic on the x87.
#pragma once

#if defined(__SSE2__) && (defined(__x86_64__) || defined(_M_X64))
#include <immintrin.h>
#else
#include <cfenv>
#endif

namespace intgrl::runtime::fp_flags {

#if defined(__SSE2__) && (defined(__x86_64__) || defined(_M_X64))
// MXCSR's sticky exception bits: IE (invalid), ZE (divide by zero), OE
// (overflow); DE, UE and PE (denormal, underflow, inexact) are harmless.
inline constexpr unsigned kWatched = 0x01u | 0x04u | 0x08u;

// Clears the watched flags, and writes MXCSR only when one is raised:
// a write (LDMXCSR) costs about 9 ns, and it comes once a step; the
// harmless flags stay as they are, as nothing reads them.
inline void Clear() {
  const unsigned csr = _mm_getcsr();
  if ((csr & kWatched) != 0) _mm_setcsr(csr & ~kWatched);
}
inline bool Raised() { return (_mm_getcsr() & kWatched) != 0; }
// Raises the invalid-operation flag (the exceptions stay masked): for a
// check made after an evaluation that raised flags elsewhere (a lane group's).
inline void RaiseInvalid() { _mm_setcsr(_mm_getcsr() | 0x01u); }
#else
inline void Clear() { std::feclearexcept(FE_ALL_EXCEPT); }
inline bool Raised() { return std::fetestexcept(FE_INVALID | FE_DIVBYZERO | FE_OVERFLOW) != 0; }
inline void RaiseInvalid() { std::feraiseexcept(FE_INVALID); }
#endif

}  // namespace intgrl::runtime::fp_flags
