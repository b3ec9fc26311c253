// The optimizer: Code::instrs -> Code::run (see optimize.h).
//
// Each stream is decoded into a list of nodes whose jumps name node
// indices, rewritten by small passes, and encoded with a Halt at the end.
// The passes reason about temporaries only: the unnamed slots the compiler
// uses inside one statement, which no other stream, the run loop or an
// integrator ever reads. Every other slot is written exactly when and as the
// compiler's stream writes it.
#include "runtime/compile/optimize.h"

#include <algorithm>
#include <bit>
#include <cstdint>
#include <limits>
#include <vector>

namespace intgrl::runtime {
namespace {

constexpr std::uint32_t kNoTarget = std::numeric_limits<std::uint32_t>::max();
// Superinstructions keep a third slot or a jump target in Instr::aux, as
// wide as a slot number.
constexpr std::uint32_t kMaxAux = 0xFFFFFFFFu;

struct Node {
  Instr in;
  std::uint32_t target = kNoTarget;  // a jump's target: an index into the node list
  std::uint32_t origin = 0;          // the index in Code::instrs it came from
  bool removed = false;
};

using Nodes = std::vector<Node>;

// A set of slots.
class SlotSet {
 public:
  explicit SlotSet(std::size_t n = 0) : words_((n + 63) / 64, 0) {}
  // Slots added after the set was made are not in it.
  bool has(std::uint32_t s) const {
    return s / 64 < words_.size() && ((words_[s / 64] >> (s % 64)) & 1u) != 0;
  }
  void add(std::uint32_t s) { words_[s / 64] |= std::uint64_t{1} << (s % 64); }
  void remove(std::uint32_t s) { words_[s / 64] &= ~(std::uint64_t{1} << (s % 64)); }
  // Calls f(slot) for every slot in the set, ascending.
  template <typename F>
  void for_each(F f) const {
    for (std::size_t w = 0; w < words_.size(); ++w) {
      for (std::uint64_t bits = words_[w]; bits != 0; bits &= bits - 1) {
        f(static_cast<std::uint32_t>(w * 64 + static_cast<std::size_t>(std::countr_zero(bits))));
      }
    }
  }

 private:
  std::vector<std::uint64_t> words_;
};

// ---- what an instruction reads and writes ----

bool IsJump(Op op) { return op == Op::Jump || op == Op::JumpIfZero; }

// Store writes v[d] or a later element of the array at d (the passes that
// need the whole range ask StoreRange); Fail writes nothing.
bool WritesDestination(Op op) { return !IsJump(op) && op != Op::Halt && op != Op::Fail; }

// The slots a Store may write, [first, end).
bool StoreRange(const Instr& in, std::uint32_t& first, std::uint32_t& end) {
  if (in.op != Op::Store) return false;
  first = in.d;
  end = in.d + in.aux;
  return true;
}

// Whether the instruction does nothing but compute v[d] from its operands.
bool IsPure(const Instr& in) { return WritesDestination(in.op) && in.op != Op::Block; }

// Calls f(slot) for every operand read as a single value, by reference so a
// pass can replace it. Reads of an argument array are not among them.
template <typename F>
void ForEachScalarRead(Instr& in, F f) {
  switch (in.op) {
    case Op::Jump:
    case Op::Halt:
    case Op::Block: return;
    case Op::Call:
      if (in.b == 1) f(in.a);
      return;
    case Op::Mov: case Op::Neg: case Op::Not: case Op::Trunc: case Op::HexRound: case Op::F32Round: case Op::PowK:
    case Op::JumpIfZero: case Op::Abs: case Op::Sqrt: case Op::Call1: case Op::Fail:
      f(in.a);
      return;
    case Op::Load:  // the array at a is read by ArrayRead
      f(in.b);
      return;
    default:
      f(in.a);
      f(in.b);
      return;
  }
}

// The argument array an instruction reads, [first, end), if it has one.
// A block's arity is not in the instruction, so it is taken to read every
// slot from its first argument on (the temporaries are the last slots).
bool ArrayRead(const Instr& in, std::uint32_t slot_count, std::uint32_t& first,
               std::uint32_t& end) {
  if (in.op == Op::Call && in.b != 1) {
    first = in.a;
    end = in.a + in.b;
    return true;
  }
  if (in.op == Op::Block) {
    first = in.a;
    end = slot_count;
    return true;
  }
  if (in.op == Op::Load) {
    first = in.a;
    end = in.a + in.aux;
    return true;
  }
  return false;
}

// ---- decoding, compaction, control flow ----

Nodes Decode(const Code& code) {
  Nodes nodes;
  nodes.reserve(code.instrs.size());
  for (std::size_t i = 0; i < code.instrs.size(); ++i) {
    Node n{code.instrs[i], kNoTarget, static_cast<std::uint32_t>(i), false};
    if (n.in.op == Op::Jump) n.target = n.in.a;
    if (n.in.op == Op::JumpIfZero) n.target = n.in.b;
    nodes.push_back(n);
  }
  return nodes;
}

// Drops removed nodes; a jump to a removed node goes to the next one kept.
// Nothing to do when none is removed (the usual case for a large model's
// 100,000 copies, which each pass of Simplify compacts).
void Compact(Nodes& nodes) {
  if (std::none_of(nodes.begin(), nodes.end(), [](const Node& n) { return n.removed; })) return;
  std::vector<std::uint32_t> index(nodes.size() + 1);
  std::uint32_t kept = 0;
  for (std::size_t i = 0; i < nodes.size(); ++i) {
    index[i] = kept;
    if (!nodes[i].removed) ++kept;
  }
  index[nodes.size()] = kept;
  Nodes out;
  out.reserve(kept);
  for (Node n : nodes) {
    if (n.removed) continue;
    if (n.target != kNoTarget) n.target = index[n.target];
    out.push_back(n);
  }
  nodes = std::move(out);
}

// leader[i]: node i starts a basic block (it is the first, a jump target,
// or follows a jump).
std::vector<bool> Leaders(const Nodes& nodes) {
  std::vector<bool> leader(nodes.size() + 1, false);
  leader[0] = true;
  for (std::size_t i = 0; i < nodes.size(); ++i) {
    if (nodes[i].target != kNoTarget) leader[nodes[i].target] = true;
    if (IsJump(nodes[i].in.op)) leader[i + 1] = true;
  }
  return leader;
}

// The temporaries live after each node (live_out), by backward dataflow.
// Nothing is live at the end of a stream. The sets have a bit per
// temporary, numbered in slot order, not a bit per slot: a model of 100,000
// cells has hundreds of thousands of slots and a few dozen temporaries, and
// a set per node over every slot grew as the square of the model. The sets
// of all nodes are rows of one table (no allocation per node: a stream of
// 100,000 copies made 300,000 small vectors per pass).
class Liveness {
 public:
  Liveness(const Nodes& nodes, const SlotSet& temps, std::uint32_t slot_count);
  // Whether temporary `slot` is live after node i (false for any other slot).
  bool after(std::size_t i, std::uint32_t slot) const {
    const std::uint32_t t = Number(slot);
    if (t == kNoTarget) return false;
    return ((out_[i * words_ + t / 64] >> (t % 64)) & 1u) != 0;
  }
  const std::vector<std::uint32_t>& temporaries() const { return slots_; }

 private:
  using Word = std::uint64_t;
  // The dense numbers of the temporaries in [first, end), as [lo, hi).
  void DenseRange(std::uint32_t first, std::uint32_t end, std::uint32_t& lo, std::uint32_t& hi) const {
    lo = static_cast<std::uint32_t>(std::lower_bound(slots_.begin(), slots_.end(), first) - slots_.begin());
    hi = static_cast<std::uint32_t>(std::lower_bound(slots_.begin(), slots_.end(), end) - slots_.begin());
  }
  // Node i's live_in from its successors' (`in`, a row per node and one for
  // the end) into `live`, its live_out into out_. W is the number of words
  // per set when it is known to be 1 (64 temporaries or fewer: the sets are
  // then single words, copied and compared without a library call), else
  // 0 for words_.
  template <std::size_t W>
  void Transfer(const Node& node, std::size_t i, const std::vector<Word>& in, std::uint32_t slot_count,
                Word* live);
  // One backward pass over nodes [begin, end); true if a set changed.
  template <std::size_t W>
  bool Pass(const Nodes& nodes, std::vector<Word>& in, std::uint32_t slot_count, std::size_t begin,
            std::size_t end, Word* live);
  bool Pass(const Nodes& nodes, std::vector<Word>& in, std::uint32_t slot_count, std::size_t begin,
            std::size_t end, Word* live) {
    return words_ == 1 ? Pass<1>(nodes, in, slot_count, begin, end, live)
                       : Pass<0>(nodes, in, slot_count, begin, end, live);
  }
  void KeepReadTemporaries(const Nodes& nodes, std::uint32_t slot_count);
  // The number of temporary `s` among the temporaries, or kNoTarget. Most
  // slots a stream names are below the first temporary (the compiler makes
  // them last), which one comparison settles.
  std::uint32_t Number(std::uint32_t s) const {
    if (slots_.empty() || s < slots_.front() || s > slots_.back()) return kNoTarget;
    auto it = std::lower_bound(slots_.begin(), slots_.end(), s);
    return *it == s ? static_cast<std::uint32_t>(it - slots_.begin()) : kNoTarget;
  }
  std::vector<std::uint32_t> slots_;  // by number: the temporary's slot, ascending
  std::size_t words_ = 0;             // per set
  std::vector<Word> out_;             // node i's set: words [i * words_, (i + 1) * words_)
};

template <std::size_t W>
void Liveness::Transfer(const Node& node, std::size_t i, const std::vector<Word>& in,
                        std::uint32_t slot_count, Word* live) {
  const std::size_t words = W != 0 ? W : words_;
  const Word* next = in.data() + (i + 1) * words;
  // A copy between slots that are not temporaries (a large model's 100,000
  // copies of its elements) kills and adds nothing: its successor's set
  // passes through, as the general case below would make it.
  if (node.in.op == Op::Mov && node.target == kNoTarget && Number(node.in.d) == kNoTarget &&
      Number(node.in.a) == kNoTarget) {
    std::copy(next, next + words, live);
    std::copy(next, next + words, out_.begin() + static_cast<std::ptrdiff_t>(i * words));
    return;
  }
  auto add = [&](std::uint32_t t) { live[t / 64] |= Word{1} << (t % 64); };
  std::fill(live, live + words, Word{0});
  if (node.in.op != Op::Jump) {
    for (std::size_t w = 0; w < words; ++w) live[w] |= in[(i + 1) * words + w];
  }
  if (node.target != kNoTarget) {
    for (std::size_t w = 0; w < words; ++w) live[w] |= in[node.target * words + w];
  }
  std::copy(live, live + words, out_.begin() + static_cast<std::ptrdiff_t>(i * words));
  if (WritesDestination(node.in.op) && Number(node.in.d) != kNoTarget) {
    const std::uint32_t t = Number(node.in.d);
    live[t / 64] &= ~(Word{1} << (t % 64));
  }
  Instr copy = node.in;
  ForEachScalarRead(copy, [&](std::uint32_t& s) {
    if (Number(s) != kNoTarget) add(Number(s));
  });
  std::uint32_t first = 0, end = 0;
  if (ArrayRead(node.in, slot_count, first, end)) {
    std::uint32_t lo = 0, hi = 0;
    DenseRange(first, end, lo, hi);
    for (std::uint32_t t = lo; t < hi; ++t) add(t);
  }
}

Liveness::Liveness(const Nodes& nodes, const SlotSet& temps, std::uint32_t slot_count) {
  temps.for_each([&](std::uint32_t s) {
    if (s < slot_count) slots_.push_back(s);
  });
  KeepReadTemporaries(nodes, slot_count);
  const std::size_t n = nodes.size();
  words_ = (slots_.size() + 63) / 64;
  out_.assign(n * words_, Word{0});
  if (words_ == 0) return;  // no temporaries: nothing is ever live
  std::vector<Word> in((n + 1) * words_, Word{0});
  std::vector<Word> live(words_);
  auto pass = [&](std::size_t begin, std::size_t end) {
    return Pass(nodes, in, slot_count, begin, end, live.data());
  };
  // A node's successors are after it except a backward jump's target, so
  // after the first pass only the nodes [lo, hi] that the backward jumps
  // span can change: they are passed over until they settle, then the
  // nodes before them once more. The same fixed point as passes over every
  // node until none changes, which a large model's straight-line copies
  // (100,000 of them around a DO loop of ten) made three times the work.
  std::size_t lo = n, hi = 0;
  for (std::size_t i = 0; i < n; ++i) {
    if (nodes[i].target != kNoTarget && nodes[i].target <= i) {
      lo = std::min<std::size_t>(lo, nodes[i].target);
      hi = std::max(hi, i);
    }
  }
  pass(0, n);
  if (lo > hi) return;
  while (pass(lo, hi + 1)) {
  }
  pass(0, lo);
}

template <std::size_t W>
bool Liveness::Pass(const Nodes& nodes, std::vector<Word>& in, std::uint32_t slot_count, std::size_t begin,
                    std::size_t end, Word* live) {
  const std::size_t words = W != 0 ? W : words_;
  bool changed = false;
  for (std::size_t i = end; i-- > begin;) {
    Transfer<W>(nodes[i], i, in, slot_count, live);
    Word* row = in.data() + i * words;
    if (!std::equal(live, live + words, row)) {
      std::copy(live, live + words, row);
      changed = true;
    }
  }
  return changed;
}

// Drops from slots_ the temporaries no node reads: only a read makes one
// live, so they never are, and a stream that reads none (the ICs' copies)
// needs no sets at all.
void Liveness::KeepReadTemporaries(const Nodes& nodes, std::uint32_t slot_count) {
  std::vector<char> read(slots_.size(), 0);
  for (const Node& node : nodes) {
    Instr copy = node.in;
    ForEachScalarRead(copy, [&](std::uint32_t& s) {
      if (Number(s) != kNoTarget) read[Number(s)] = 1;
    });
    std::uint32_t first = 0, end = 0;
    if (ArrayRead(node.in, slot_count, first, end)) {
      std::uint32_t lo = 0, hi = 0;
      DenseRange(first, end, lo, hi);
      std::fill(read.begin() + lo, read.begin() + hi, 1);
    }
  }
  std::size_t kept = 0;
  for (std::size_t t = 0; t < slots_.size(); ++t) {
    if (read[t]) slots_[kept++] = slots_[t];
  }
  slots_.resize(kept);
}

// ---- which slots are temporaries ----

// Initial, ic, step_start, derivative, terminal, event_times.
std::vector<Code*> Streams(Program& p) {
  return {&p.initial, &p.ic, &p.step_start, &p.derivative, &p.terminal, &p.event_times};
}

// Slots something besides the code reads or writes: states, derivatives,
// system values, the integrators' initial conditions, the blocks' hidden
// slots, the switches and the event times.
std::vector<bool> ExternalSlots(const Program& p) {
  std::vector<bool> ext(p.slot_count, false);
  auto mark = [&](std::uint32_t s) {
    if (s < ext.size()) ext[s] = true;
  };
  for (std::uint32_t s = 0; s < p.system_slot(SystemSlot::Count); ++s) mark(s);
  for (std::uint32_t s : p.ic_slots) mark(s);
  for (const auto& [begin, end] : p.block_state) {
    for (std::uint32_t s = begin; s < end; ++s) mark(s);
  }
  for (const Program::Switch& sw : p.switches) mark(sw.slot);
  for (std::uint32_t s : p.event_slots) mark(s);
  return ext;
}

// A temporary: an unnamed slot that only the code uses, that some stream
// writes and that no stream reads before writing it.
SlotSet FindTemporaries(Program& p, const std::vector<Nodes>& streams) {
  std::vector<bool> ext = ExternalSlots(p);
  SlotSet temps(p.slot_count);
  for (Code* code : Streams(p)) {
    for (const Instr& in : code->instrs) {
      if (WritesDestination(in.op) && in.d < p.slot_count && !ext[in.d] &&
          !p.named(in.d)) {
        temps.add(in.d);
      }
    }
  }
  for (const Nodes& nodes : streams) {
    if (nodes.empty()) continue;
    // A candidate live on entry to a stream is read before it is written.
    const Liveness live(nodes, temps, p.slot_count);
    Instr first = nodes[0].in;
    std::uint32_t a = 0, end = 0;
    const bool reads_array = ArrayRead(first, p.slot_count, a, end);
    for (std::uint32_t s : live.temporaries()) {
      bool live_in = live.after(0, s) && !(WritesDestination(first.op) && first.d == s);
      ForEachScalarRead(first, [&](std::uint32_t& r) { live_in = live_in || r == s; });
      if (reads_array && s >= a && s < end) live_in = true;
      if (live_in) temps.remove(s);
    }
  }
  return temps;
}

// ---- simplify ----

// An intrinsic of one argument: ABS and SQRT inline, any other read in place.
void DirectCalls(Nodes& nodes, const Program& p) {
  const stdlib::IntrinsicFn abs = stdlib::FindIntrinsic("ABS")->fn;
  const stdlib::IntrinsicFn sqrt = stdlib::FindIntrinsic("SQRT")->fn;
  for (Node& n : nodes) {
    if (n.in.op != Op::Call || n.in.b != 1) continue;
    stdlib::IntrinsicFn fn = p.functions[n.in.aux];
    n.in.op = fn == abs ? Op::Abs : fn == sqrt ? Op::Sqrt : Op::Call1;
    n.in.b = 0;
  }
}

// Within a basic block, a read of a temporary that holds a copy of another
// slot reads that slot instead.
void PropagateCopies(Nodes& nodes, const SlotSet& temps) {
  std::vector<bool> leader = Leaders(nodes);
  std::vector<std::pair<std::uint32_t, std::uint32_t>> copies;  // temporary, source
  for (std::size_t i = 0; i < nodes.size(); ++i) {
    Instr& in = nodes[i].in;
    if (leader[i]) copies.clear();
    ForEachScalarRead(in, [&](std::uint32_t& s) {
      for (const auto& [t, source] : copies) {
        if (t == s) s = source;
      }
    });
    if (in.op == Op::Block || in.op == Op::Store) copies.clear();  // it may write slots besides d
    if (!WritesDestination(in.op)) continue;
    if (!copies.empty()) {
      std::erase_if(copies, [&](const auto& c) { return c.first == in.d || c.second == in.d; });
    }
    if (in.op == Op::Mov && temps.has(in.d) && in.a != in.d) copies.emplace_back(in.d, in.a);
  }
}

// Drops jumps to the next instruction; true if any was dropped.
bool DropTrivialJumps(Nodes& nodes) {
  bool any = false;
  for (std::size_t i = 0; i < nodes.size(); ++i) {
    if (IsJump(nodes[i].in.op) && nodes[i].target == i + 1) {
      nodes[i].removed = true;
      any = true;
      Compact(nodes);
      --i;
    }
  }
  return any;
}

// Drops pure instructions whose temporary nobody reads; true if any.
bool DropDeadCode(Nodes& nodes, const SlotSet& temps, std::uint32_t slot_count) {
  const Liveness live(nodes, temps, slot_count);
  bool any = false;
  for (std::size_t i = 0; i < nodes.size(); ++i) {
    const Instr& in = nodes[i].in;
    if (IsPure(in) && temps.has(in.d) && !live.after(i, in.d)) {
      nodes[i].removed = true;
      any = true;
    }
  }
  Compact(nodes);
  return any;
}

void Simplify(Nodes& nodes, const Program& p, const SlotSet& temps) {
  DirectCalls(nodes, p);
  for (bool changed = true; changed;) {
    PropagateCopies(nodes, temps);
    changed = DropTrivialJumps(nodes);
    changed = DropDeadCode(nodes, temps, p.slot_count) || changed;
  }
}

// ---- hoist ----

enum class Change : std::uint8_t { Always, PerStep, PerRun };

// How often each slot's value can change, as DERIVATIVE sees it: PerRun if
// only INITIAL writes it (or nothing: constants, data), PerStep if DYNAMIC
// (DSL/VS step_start) writes it too, Always otherwise.
std::vector<Change> ChangeOf(Program& p, const SlotSet& temps) {
  std::vector<bool> ext = ExternalSlots(p);
  std::vector<Change> change(p.slot_count, Change::PerRun);
  for (std::uint32_t s = 0; s < p.slot_count; ++s) {
    if (ext[s] || temps.has(s)) change[s] = Change::Always;
  }
  auto mark = [&](const Code& code, Change c) {
    for (const Instr& in : code.instrs) {
      if (WritesDestination(in.op) && in.d < p.slot_count) change[in.d] = std::min(change[in.d], c);
      std::uint32_t first = 0, end = 0;
      if (StoreRange(in, first, end)) {
        for (std::uint32_t s = first; s < end && s < p.slot_count; ++s) change[s] = std::min(change[s], c);
      }
    }
  };
  mark(p.step_start, Change::PerStep);
  std::vector<Code*> streams = Streams(p);
  for (const Code* code : streams) {
    if (code != &p.initial && code != &p.step_start) mark(*code, Change::Always);
  }
  return change;
}

std::uint32_t AddHiddenSlot(Program& p, std::vector<Change>& change, Change c) {
  auto slot = static_cast<std::uint32_t>(p.slots.size());
  p.slots.push_back(SlotInfo{lang::SymbolKind::Variable});
  p.initial_values.push_back(0.0);
  p.slot_count = static_cast<std::uint32_t>(p.slots.size());
  change.push_back(c);
  return slot;
}

// Whether node i's temporary is read only as a single value, by nodes of
// its own basic block before it is written again. `end` receives the end of
// that range.
bool UsesStayInBlock(const Nodes& nodes, std::size_t i, const std::vector<bool>& leader,
                     const Liveness& live, std::uint32_t slot_count, std::size_t& end) {
  const std::uint32_t t = nodes[i].in.d;
  std::size_t j = i + 1;
  for (; j < nodes.size() && !leader[j]; ++j) {
    std::uint32_t first = 0, last = 0;
    if (ArrayRead(nodes[j].in, slot_count, first, last) && t >= first && t < last) return false;
    if (WritesDestination(nodes[j].in.op) && nodes[j].in.d == t) {
      end = j + 1;
      return true;
    }
  }
  end = j;
  return !live.after(j - 1, t);
}

// Moves DERIVATIVE's values that change at most once per step or run to
// the end of DYNAMIC and INITIAL, into slots of their own.
void Hoist(Program& p, Nodes& derivative, Nodes& initial, Nodes& step_start, const SlotSet& temps) {
  std::vector<Change> change = ChangeOf(p, temps);
  std::vector<bool> leader = Leaders(derivative);
  const Liveness live(derivative, temps, p.slot_count);
  Nodes per_run, per_step;
  for (std::size_t i = 0; i < derivative.size(); ++i) {
    Node& n = derivative[i];
    if (!IsPure(n.in) || n.in.op == Op::Mov || !temps.has(n.in.d)) continue;
    std::uint32_t first = 0, last = 0;
    if (ArrayRead(n.in, p.slot_count, first, last)) continue;
    Change c = Change::PerRun;
    ForEachScalarRead(n.in, [&](std::uint32_t& s) { c = std::min(c, change[s]); });
    std::size_t end = 0;
    if (c == Change::Always || !UsesStayInBlock(derivative, i, leader, live, p.slot_count, end)) {
      continue;
    }
    const std::uint32_t t = n.in.d;
    const std::uint32_t h = AddHiddenSlot(p, change, c);
    for (std::size_t j = i + 1; j < end; ++j) {
      ForEachScalarRead(derivative[j].in, [&](std::uint32_t& s) {
        if (s == t) s = h;
      });
    }
    Node moved = n;
    moved.in.d = h;
    moved.target = kNoTarget;
    (c == Change::PerRun ? per_run : per_step).push_back(moved);
    n.removed = true;
  }
  Compact(derivative);
  // INITIAL computes both kinds, so that they are right before the first
  // DYNAMIC of a run too; DYNAMIC recomputes the per-step ones.
  initial.insert(initial.end(), per_run.begin(), per_run.end());
  initial.insert(initial.end(), per_step.begin(), per_step.end());
  step_start.insert(step_start.end(), per_step.begin(), per_step.end());
}

// ---- fuse ----

Op FusedArithmetic(Op first, Op second, bool left) {
#define FUSE(name, a, b, op1, op2) \
  if (first == Op::a && second == Op::b) return left ? Op::name##L : Op::name##R;
#include "runtime/compile/fused_ops.def"
#undef FUSE
  return Op::Halt;
}

bool IsCompareAndJump(Op op) {
  return op == Op::JumpIfNotLt || op == Op::JumpIfNotLe || op == Op::JumpIfNotEq ||
         op == Op::JumpIfNotNe || op == Op::JumpIfNotGt || op == Op::JumpIfNotGe ||
         op == Op::JumpIfNotAbsLt || op == Op::JumpIfNotAbsGt;
}

Op Call1Then(Op second, bool left) {
  switch (second) {
    case Op::Add: return left ? Op::Call1AddL : Op::Call1AddR;
    case Op::Sub: return left ? Op::Call1SubL : Op::Call1SubR;
    case Op::Mul: return left ? Op::Call1MulL : Op::Call1MulR;
    default: return left ? Op::Call1DivL : Op::Call1DivR;
  }
}

bool IsArithmetic(Op op) { return op == Op::Add || op == Op::Sub || op == Op::Mul || op == Op::Div; }

Op CompareAndJump(Op compare) {
  switch (compare) {
    case Op::Lt: return Op::JumpIfNotLt;
    case Op::Le: return Op::JumpIfNotLe;
    case Op::Eq: return Op::JumpIfNotEq;
    case Op::Ne: return Op::JumpIfNotNe;
    case Op::Gt: return Op::JumpIfNotGt;
    case Op::Ge: return Op::JumpIfNotGe;
    default: return Op::Halt;
  }
}

// The superinstruction doing x then y, or false. t is x's result; dead:
// nothing reads t after y.
bool FusePair(const Instr& x, const Instr& y, bool dead, Instr& fused) {
  const std::uint32_t t = x.d;
  if (IsArithmetic(x.op) && IsArithmetic(y.op) && dead && (y.a == t) != (y.b == t)) {
    bool left = y.a == t;
    std::uint32_t other = left ? y.b : y.a;
    if (other > kMaxAux) return false;
    fused = Instr{FusedArithmetic(x.op, y.op, left), static_cast<std::uint32_t>(other), y.d, x.a, x.b};
    return true;
  }
  if (x.op == Op::Call1 && IsArithmetic(y.op) && dead && (y.a == t) != (y.b == t)) {
    bool left = y.a == t;
    fused = Instr{Call1Then(y.op, left), x.aux, y.d, x.a, left ? y.b : y.a};
    return true;
  }
  if (x.op == Op::Abs && dead && (y.op == Op::Lt || y.op == Op::Gt) && y.a == t && y.b != t) {
    fused = Instr{y.op == Op::Lt ? Op::AbsLt : Op::AbsGt, 0, y.d, x.a, y.b};
    return true;
  }
  if (x.op == Op::Abs && dead && y.op == Op::Div && y.b == t && y.a != t) {
    fused = Instr{Op::DivAbs, 0, y.d, x.a, y.a};
    return true;
  }
  if (x.op == Op::Mov && y.op == Op::Mov && y.a <= kMaxAux) {
    fused = Instr{Op::Mov2, static_cast<std::uint32_t>(y.a), x.d, x.a, y.d};
    return true;
  }
  return false;
}

void Fuse(Nodes& nodes, const SlotSet& temps, std::uint32_t slot_count) {
  if (nodes.size() >= kMaxAux) return;  // jump targets must fit in aux
  std::vector<bool> leader = Leaders(nodes);
  const Liveness live(nodes, temps, slot_count);
  for (std::size_t i = 0; i + 1 < nodes.size(); ++i) {
    Node& x = nodes[i];
    Node& y = nodes[i + 1];
    if (leader[i + 1] || !WritesDestination(x.in.op) || x.in.op == Op::Block) continue;
    // IF (ABS(X).GT.Y): ABS, the comparison and the jump in one.
    if (x.in.op == Op::Abs && (y.in.op == Op::Lt || y.in.op == Op::Gt) && i + 2 < nodes.size() &&
        !leader[i + 2] && nodes[i + 2].in.op == Op::JumpIfZero && nodes[i + 2].in.a == y.in.d &&
        y.in.a == x.in.d && y.in.b != x.in.d && temps.has(x.in.d) && !live.after(i + 1, x.in.d)) {
      Op op = y.in.op == Op::Lt ? Op::JumpIfNotAbsLt : Op::JumpIfNotAbsGt;
      x.in = Instr{op, 0, y.in.d, x.in.a, y.in.b};
      x.target = nodes[i + 2].target;
      y.removed = true;
      nodes[i + 2].removed = true;
      i += 2;
      continue;
    }
    Op jump = CompareAndJump(x.in.op);
    if (jump != Op::Halt && y.in.op == Op::JumpIfZero && y.in.a == x.in.d) {
      x.in = Instr{jump, 0, x.in.d, x.in.a, x.in.b};
      x.target = y.target;
      y.removed = true;
      ++i;
      continue;
    }
    const bool dead = temps.has(x.in.d) && !live.after(i + 1, x.in.d);
    Instr fused;
    if (FusePair(x.in, y.in, dead, fused)) {
      x.in = fused;
      y.removed = true;
      ++i;
    }
  }
  Compact(nodes);
}

// ---- encoding ----

void Encode(const Nodes& nodes, Code& code) {
  code.run.clear();
  code.run_origin.clear();
  code.run.reserve(nodes.size() + 1);
  code.run_origin.reserve(nodes.size() + 1);
  for (const Node& n : nodes) {
    Instr in = n.in;
    if (in.op == Op::Jump) in.a = n.target;
    if (in.op == Op::JumpIfZero) in.b = n.target;
    if (IsCompareAndJump(in.op)) in.aux = static_cast<std::uint32_t>(n.target);
    code.run.push_back(in);
    code.run_origin.push_back(n.origin);
  }
  code.run.push_back(Instr{Op::Halt, 0, 0, 0, 0});
  code.run_origin.push_back(static_cast<std::uint32_t>(code.instrs.size()));
}

}  // namespace

void Optimize(Program& program, const OptimizeOptions& options) {
  std::vector<Code*> streams = Streams(program);
  std::vector<Nodes> nodes;
  for (Code* code : streams) nodes.push_back(Decode(*code));
  SlotSet temps = FindTemporaries(program, nodes);
  if (options.simplify) {
    for (Nodes& n : nodes) Simplify(n, program, temps);
    // Streams(): 0 initial, 2 step_start, 3 derivative.
    if (options.hoist) Hoist(program, nodes[3], nodes[0], nodes[2], temps);
  }
  for (std::size_t i = 0; i < streams.size(); ++i) {
    if (options.fuse) Fuse(nodes[i], temps, program.slot_count);
    Encode(nodes[i], *streams[i]);
  }
}

}  // namespace intgrl::runtime
