// The function library: every name a listing may call.
//
// Two kinds: intrinsics (pure functions of their arguments, evaluated by the
// compiled code through a function pointer) and functional blocks (INTGRL and
// the other elements with state, which the compiler turns into integrator
// states and memory). Both are registered from tables (functions.def,
// blocks.def), so the checker, the compiler and `intgrl --list-functions`
// see the same list.
#pragma once

#include <span>
#include <string_view>

namespace intgrl::stdlib {

enum class ResultType { Real, Integer, Generic };

// An intrinsic takes its arguments as a contiguous array of doubles.
using IntrinsicFn = double (*)(const double* args, int count);

struct Intrinsic {
  std::string_view name;
  int min_args;
  int max_args;  // -1: any number from min_args up
  ResultType result;
  IntrinsicFn fn;
  std::string_view doc;
  bool reads_time = false;  // TIME is passed as the last argument (STEP, RAMP, SINE)
};

enum class BlockKind { Intgrl };

struct Block {
  std::string_view name;
  BlockKind kind;
  int min_args;
  int max_args;
  std::string_view signature;
  std::string_view doc;
};

const Intrinsic* FindIntrinsic(std::string_view name);
const Block* FindBlock(std::string_view name);
std::span<const Intrinsic> AllIntrinsics();
std::span<const Block> AllBlocks();

// Integer power by repeated multiplication, as FORTRAN compiles X**N.
double PowInteger(double base, long long exponent);

}  // namespace intgrl::stdlib
