// The function library: every name a listing may call.
//
// Two kinds: intrinsics (pure functions of their arguments, evaluated by the
// compiled code through a function pointer) and functional blocks (INTGRL and
// the other elements with state, which the compiler turns into integrator
// states and memory). Both are registered from tables (functions.def,
// blocks.def), so the checker, the compiler and `intgrl --list-functions`
// see the same list.
#pragma once

#include <cstdint>
#include <span>
#include <string>
#include <string_view>
#include <utility>
#include <vector>

#include "stdlib/spline.h"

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

enum class BlockKind { Integrator, ModeIntegrator, Expansion, Memory, Table, Subroutine };
// blocks.def's output and time-event columns.
enum class BlockOutput { Continuous, Switching };
enum class BlockTimeEvent { NoTimeEvent, Periodic, PulseEnd };

// A FUNCTION table as the run uses it.
struct Table {
  Table() = default;
  Table(std::vector<double> xs, std::vector<double> ys)
      : x(std::move(xs)), y(std::move(ys)), curvature(NaturalSplineCurvature(x, y)) {}

  std::vector<double> x;
  std::vector<double> y;
  std::vector<double> curvature;  // the natural cubic spline's second derivatives, for CSPLIN
};

// Something a block reports while a run goes on (AFGEN out of range, ...).
struct BlockEvent {
  std::string_view block;
  std::string message;
  std::uint32_t statement = 0;  // filled in by the evaluator: where the block stands
  bool above = false;  // a table's input above its range (message 117; below is 116)
};

// A copy of every slot of the model, made by CALL DEBUG (csmp-language.md
// 6.3) where it stands; the run prints it (runtime/run/debug_dump.h).
// FST's WRITE and PRINT statements use the same channel: `slots` then holds
// the statement's values and `output_statement` its number.
struct DebugSnapshot {
  int number = 0;  // the dump's number in the run: 1 .. N
  std::vector<double> slots;
  int output_statement = -1;  // a WRITE or PRINT statement (lang/fst/output_statement.h)
};

// What a block sees besides its arguments and its own hidden slots.
struct BlockContext {
  double time = 0.0;
  bool keep = false;                           // an accepted time point: update history
  const std::vector<Table>* tables = nullptr;  // for the table blocks: AFGEN, NLFGEN, CSPLIN
  std::vector<BlockEvent>* events = nullptr;   // reported by the run loop
  // Every slot, and where to put copies of them: for DEBUG only. Null where
  // no dump is wanted (the fault replay of fault_check.cpp).
  const double* slots = nullptr;
  std::uint32_t slot_count = 0;
  std::vector<DebugSnapshot>* dumps = nullptr;
};

// A block's evaluation: its arguments, its hidden state, the context; returns
// the output. Only called with the number of arguments the table allows.
using BlockFn = double (*)(const double* args, double* state, const BlockContext& context);

struct Block {
  std::string_view name;
  int min_args;
  int max_args;
  BlockKind kind;
  int state_slots;  // hidden slots per use; kSlotsFromFirstArgument for DELAY
  BlockFn fn;
  std::string_view signature;
  std::string_view doc;
  BlockOutput output;
  BlockTimeEvent time_event;
  int outputs;  // the names left of the '=': 2 for OUTSW, else 1
};

// A block's state_slots when its first argument, a whole number written as
// a constant, is the number of points it keeps (DELAY(N,P,X)): it then has
// DelayStateSlots(N) hidden slots.
constexpr int kSlotsFromFirstArgument = -1;

// The hidden slots DELAY(N,P,X) needs for a given N.
int DelayStateSlots(int points);

const Intrinsic* FindIntrinsic(std::string_view name);
const Block* FindBlock(std::string_view name);
std::span<const Intrinsic> AllIntrinsics();
std::span<const Block> AllBlocks();

// Integer power by repeated multiplication, as FORTRAN compiles X**N.
double PowInteger(double base, long long exponent);

}  // namespace intgrl::stdlib
