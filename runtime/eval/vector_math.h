// Vector math for the lanes (docs/performance.md, "Lanes: vector math"):
// which of SLEEF's functions the lane step calls for an intrinsic, for how
// many lanes at once, on this CPU.
//
// SLEEF's 1.0-ulp variants that use FMA (purecfma for 1 value, avx2128 for
// 2, avx2 for 4, avx512f for 8) are one algorithm written for four widths:
// they give the same bits for the same argument (tests/bench/
// vector_math_bench.cpp counts no difference in a million values of each
// function), so a lane's value does not depend on W or on its position
// (for SIN and COS with the calls per argument class, below). A
// CPU without AVX2 and FMA has none of them: the lanes then call the
// scalar functions, one per lane.
#pragma once

#include <string>
#include <string_view>
#include <utility>
#include <vector>

#include "stdlib/functions.h"

namespace intgrl::runtime {

// The widths of the SLEEF calls this CPU can make, ascending: {1, 2, 4, 8}
// with AVX-512F, {1, 2, 4} with AVX2 and FMA, none otherwise.
const std::vector<int>& VectorMathWidths();

// How `lanes` values go through a function of the widths `widths` offers:
// calls of `width` values each, the last padded. The smallest width that
// holds them all, else the largest, as many times as needed. 0 calls when
// `widths` is empty.
struct VectorCalls {
  int width = 0;
  int calls = 0;
};
VectorCalls PlanVectorCalls(int lanes, const std::vector<int>& widths);

// The SLEEF function of `width` values for the intrinsic of that name (SIN,
// COS, EXP, ALOG, ALOG10, ATAN, TANH, ATAN2, and LOG and LOG10, ALOG's and
// ALOG10's other names), with its argument count, or an empty name: it has
// none. By name, not by function: the JIT's module has a copy of the stdlib
// of its own (Program::function_names).
//
// SIN and COS choose their argument reduction once for the whole vector,
// by its largest |x|: below 15, below 1e14, or beyond (SLEEF's
// TRIGRANGEMAX2 and TRIGRANGEMAX), and the three give different last bits
// for the same small x. So that a lane's value depends on its own argument
// alone, as in the one-value variant, the lane code calls such a function
// once per class its lanes are in, each lane's argument in its own class's
// call and the others replaced by a value of that class (`classes`: the
// classes' lower bounds of |x| after the first, ascending; empty for a
// function that treats every lane alike). tests/bench/vector_math_bench.cpp
// checks that every function gives each lane the one-value variant's bits
// whatever the other lanes hold.
struct VectorFunction {
  std::string symbol;
  int arguments = 0;
  std::vector<double> classes;
};
VectorFunction VectorMathFunction(std::string_view intrinsic, int width);
// The same for X**Y with a real exponent (std::pow in the scalar code).
VectorFunction VectorPowFunction(int width);

// Every SLEEF function the lane code may call, by name, with its address
// here (ExternalSymbols defines them for the JIT).
std::vector<std::pair<std::string, const void*>> VectorMathSymbols();

}  // namespace intgrl::runtime
