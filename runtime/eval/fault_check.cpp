// Run-time faults: the scan after each KEEP = 1 evaluation, and the
// instruction-by-instruction replay that finds the statement to blame.
#include "runtime/eval/fault_check.h"

#include <cmath>
#include <cstring>

#include <fmt/format.h>

#include "runtime/common/fp_flags.h"
#include "runtime/common/number_format.h"

namespace intgrl::runtime {
namespace {

// INTEGER*4, the S/360 FORTRAN integer.
constexpr double kIntegerMax = 2147483647.0;
constexpr double kIntegerMin = -2147483648.0;
// Backward jumps the replay follows before giving up on locating.
constexpr long long kReplayJumps = 1'000'000;

struct Site {
  bool found = false;
  lang::DiagCode code = lang::DiagCode::NonFiniteValue;
  std::uint32_t statement = 0;
  std::uint32_t instr = 0;
  std::string what;  // how the value came about
};

bool IsFunction(const Program& p, const Instr& in, std::initializer_list<const char*> names) {
  for (const char* name : names) {
    const stdlib::Intrinsic* f = stdlib::FindIntrinsic(name);
    if (f != nullptr && p.functions[in.aux] == f->fn) return true;
  }
  return false;
}

bool Binary(Op op) {
  return op == Op::Add || op == Op::Sub || op == Op::Mul || op == Op::Div || op == Op::IDiv ||
         op == Op::Pow || op == Op::PowI;
}

// Whether the operands an instruction reads are all finite (blocks: assumed).
bool OperandsFinite(const Instr& in, const double* v) {
  if (in.op == Op::Call) {
    for (std::uint32_t i = 0; i < in.b; ++i) {
      if (!std::isfinite(v[in.a + i])) return false;
    }
    return true;
  }
  if (in.op == Op::Block) return true;
  // A copy (an array element in or out) never makes a value non-finite.
  if (in.op == Op::Load || in.op == Op::Store) return false;
  if (Binary(in.op)) return std::isfinite(v[in.a]) && std::isfinite(v[in.b]);
  return std::isfinite(v[in.a]);
}

// Why instruction `in`, with finite operands, made a value that is not.
void Classify(const Program& p, const Instr& in, const double* before, double after, Site& s) {
  const double a = before[in.a];
  const double b = Binary(in.op) ? before[in.b] : 0.0;
  if ((in.op == Op::Div || in.op == Op::IDiv) && b == 0.0) {
    s.code = lang::DiagCode::DivisionByZero;
    s.what = fmt::format("{} / 0", FormatRoundTrip(a));
  } else if (in.op == Op::Call && IsFunction(p, in, {"SQRT"}) && a < 0.0) {
    s.code = lang::DiagCode::SqrtNegative;
    s.what = fmt::format("SQRT({})", FormatRoundTrip(a));
  } else if (in.op == Op::Call && IsFunction(p, in, {"ALOG", "ALOG10", "LOG", "LOG10"}) && a <= 0.0) {
    s.code = lang::DiagCode::LogNotPositive;
    s.what = fmt::format("the logarithm of {}", FormatRoundTrip(a));
  } else if (in.op == Op::Pow && a < 0.0 && b != std::trunc(b)) {
    s.code = lang::DiagCode::NegativeBasePower;
    s.what = fmt::format("{} ** {}", FormatRoundTrip(a), FormatRoundTrip(b));
  } else if (!std::isfinite(after)) {
    s.what = "an operation whose result is beyond the range of a REAL";
  } else {
    s.what = fmt::format("an invalid operation (its result, {}, is finite)", FormatRoundTrip(after));
  }
}

// Replays `code` on `v`, one instruction at a time with the reference tier.
Site Replay(const Program& p, const Code& code, std::vector<double>& v, const ExecEnv& env) {
  Code one;
  one.instrs.resize(1);
  one.statement_of.assign(1, 0);
  std::vector<double> before;
  long long jumps = 0;
  for (std::size_t pc = 0; pc < code.instrs.size();) {
    const Instr& in = code.instrs[pc];
    if (in.op == Op::Jump) {
      if (in.a <= pc && ++jumps > kReplayJumps) break;
      pc = in.a;
      continue;
    }
    if (in.op == Op::JumpIfZero) {
      pc = v[in.a] == 0.0 ? in.b : pc + 1;
      continue;
    }
    const bool finite_in = OperandsFinite(in, v.data());
    before = v;
    one.instrs[0] = in;
    fp_flags::Clear();
    Execute(one, p, v.data(), env);
    // A finite result with a flag raised: a conversion to integer out of
    // range, or an operation inside a block.
    const bool raised = fp_flags::Raised();
    if (finite_in && in.d < v.size() && (raised || !std::isfinite(v[in.d]))) {
      Site s{true, lang::DiagCode::NonFiniteValue, code.statement_of[pc], static_cast<std::uint32_t>(pc), {}};
      Classify(p, in, before.data(), v[in.d], s);
      return s;
    }
    ++pc;
  }
  return Site{};
}

// The variable a statement sets: the first named slot it stores into from
// instruction `from` on.
std::string VariableOf(const Program& p, const Code& code, std::uint32_t from) {
  const std::uint32_t statement = code.statement_of[from];
  for (std::size_t i = from; i < code.instrs.size() && code.statement_of[i] == statement; ++i) {
    const Instr& in = code.instrs[i];
    if (in.op == Op::Jump || in.op == Op::JumpIfZero || in.d >= p.slot_count) continue;
    if (p.named(in.d)) return p.slot_name(in.d);
  }
  return "";
}

// The statement that sets `slot`: its INTGRL for a state, else the first
// statement of INITIAL, DYNAMIC, DERIVATIVE or TERMINAL that stores into it.
lang::SourceSpan SpanOfSlot(const Program& p, std::uint32_t slot) {
  if (slot < p.state_count) return p.statements[p.state_statements[slot]].span;
  for (const Code* code : {&p.initial, &p.step_start, &p.derivative, &p.terminal}) {
    for (std::size_t i = 0; i < code->instrs.size(); ++i) {
      const Instr& in = code->instrs[i];
      if (in.op != Op::Jump && in.op != Op::JumpIfZero && in.d == slot) {
        return p.statements[code->statement_of[i]].span;
      }
    }
  }
  return {};
}

// The fault the replay found. When the statement's variable is finite, the
// NaN or Inf was an intermediate value a comparison, AMAX1/AMIN1 or a
// switch function dropped; FORTRAN would have gone on with a wrong branch
// or value, so it stops the run all the same.
void ReportSite(const Program& p, const Site& s, const Code& code, const double* values, double time,
                int run, lang::DiagnosticSink& diags) {
  const std::string name = VariableOf(p, code, s.instr);
  const std::uint32_t slot = p.find(name);
  const StatementInfo& st = p.statements[s.statement];
  const bool dropped = slot < p.slot_count && std::isfinite(values[slot]);
  const std::string subject =
      name.empty() ? "an intermediate value"
      : dropped    ? fmt::format("an intermediate value of the statement setting {} (= {})", name,
                                 FormatRoundTrip(values[slot]))
                   : name;
  ReportAtStatement(diags, s.code, st,
                    fmt::format("{} is not finite at {} = {} in run {}: {}; the run stops", subject,
                                p.system_name(SystemSlot::Time), FormatRoundTrip(time), run, s.what));
}

// Whether a double is NaN or infinite, as a carry into bit 63: its exponent
// bits are all ones exactly when adding the exponent's lowest bit to them
// carries into the sign bit.
inline std::uint64_t NonFiniteCarry(double x) {
  constexpr std::uint64_t kExponent = 0x7ff0'0000'0000'0000;
  constexpr std::uint64_t kExponentLowBit = 0x0010'0000'0000'0000;
  std::uint64_t bits;
  std::memcpy(&bits, &x, sizeof bits);
  return (bits & kExponent) + kExponentLowBit;
}

// The first slot of `runs` whose value is not finite, or UINT32_MAX. The
// scan runs after every accepted point, so it ORs the carries of all the
// slots with no branch per value (a loop over consecutive slots, which the
// compiler vectorizes) and looks for which one only when one is set.
std::uint32_t FirstNonFinite(const double* v, const std::vector<std::pair<std::uint32_t, std::uint32_t>>& runs) {
  std::uint64_t carries = 0;
  for (const auto& [first, end] : runs) {
    for (std::uint32_t s = first; s < end; ++s) carries |= NonFiniteCarry(v[s]);
  }
  if ((carries >> 63) == 0) return UINT32_MAX;
  for (const auto& [first, end] : runs) {
    for (std::uint32_t s = first; s < end; ++s) {
      if (!std::isfinite(v[s])) return s;
    }
  }
  return UINT32_MAX;
}

// Marks the named slots `code` assigns.
void MarkWrittenNamed(const Program& p, const Code& code, std::vector<char>& marked) {
  for (const Instr& in : code.instrs) {
    std::uint32_t first = 0, end = 0;
    WrittenSlots(in, first, end);
    for (std::uint32_t s = first; s < end && s < p.slot_count; ++s) {
      if (p.named(s)) marked[s] = 1;
    }
  }
}

// The marked slots as ascending runs [first, end) of consecutive slots.
std::vector<std::pair<std::uint32_t, std::uint32_t>> MarkedRuns(const std::vector<char>& marked) {
  std::vector<std::pair<std::uint32_t, std::uint32_t>> out;
  for (std::uint32_t i = 0; i < marked.size(); ++i) {
    if (!marked[i]) continue;
    if (!out.empty() && out.back().second == i) {
      out.back().second = i + 1;
    } else {
      out.emplace_back(i, i + 1);
    }
  }
  return out;
}

}  // namespace

lang::Diagnostic& ReportAtStatement(lang::DiagnosticSink& diags, lang::DiagCode code,
                                    const StatementInfo& s, std::string message) {
  lang::Diagnostic& d = diags.report(code, s.span, std::move(message));
  if (s.expanded_at.loc.valid()) d.notes.push_back(lang::DiagNote{s.expanded_at, "in the expansion used here"});
  return d;
}

// A run [first, end) of slots is [first * width, end * width) of the
// interleaved array: one loop over consecutive values, as FirstNonFinite's.
bool LanesFinite(const double* v, std::size_t width, std::span<const std::pair<std::uint32_t, std::uint32_t>> runs) {
  std::uint64_t carries = 0;
  for (const auto& [first, end] : runs) {
    for (std::size_t i = first * width; i < end * width; ++i) carries |= NonFiniteCarry(v[i]);
  }
  return (carries >> 63) == 0;
}

FaultCheck::FaultCheck(const Program& program)
    : program_(program),
      phases_{&program.initial, &program.ic, &program.step_start, &program.derivative, &program.terminal} {
  named_.assign(program.slot_count, 0);
  for (std::uint32_t i = 0; i < program.slot_count; ++i) {
    named_[i] = program.named(i);
    if (named_[i] && program.slots[i].integer) fixed_.push_back(i);
  }
  warned_.assign(fixed_.size(), 0);
}

// A phase can make only the slots it assigns non-finite, so after DYNAMIC
// and DERIVATIVE only those and the states are scanned (a few dozen,
// against every PARAM and CONST of the listing). After INITIAL, at a run's
// first point, every named variable is: a data value may come in
// non-finite from --set.
std::vector<char> FaultCheck::ScanMarks(unsigned mask, const std::vector<char>& named) const {
  if (mask & 1u) return named;  // INITIAL ran
  std::vector<char> marked(program_.slot_count, 0);
  for (std::uint32_t i = 0; i < program_.state_count; ++i) marked[i] = 1;
  for (std::size_t k = 0; k < phases_.size(); ++k) {
    if (mask & (1u << k)) MarkWrittenNamed(program_, *phases_[k], marked);
  }
  return marked;
}

const FaultCheck::Scan& FaultCheck::SlotsAfter(std::span<const Code* const> phases) {
  unsigned mask = 0;
  for (const Code* code : phases) {
    for (std::size_t k = 0; k < phases_.size(); ++k) {
      if (phases_[k] == code) mask |= 1u << k;
    }
  }
  if (!scan_made_[mask]) {
    const std::vector<char> marked = ScanMarks(mask, named_);
    scan_[mask].runs = MarkedRuns(marked);
    for (std::uint32_t k = 0; k < fixed_.size(); ++k) {
      if (marked[fixed_[k]]) scan_[mask].fixed.push_back(k);
    }
    scan_made_[mask] = true;
  }
  return scan_[mask];
}

bool FaultCheck::Check(const ModelState& model, std::span<const Code* const> phases, const Scan& scan,
                       double time, int run, lang::DiagnosticSink& diags) {
  const double* v = model.slots();
  if (!scan.fixed.empty()) CheckIntegers(model, scan.fixed, time, run, diags);
  const std::uint32_t bad = FirstNonFinite(v, scan.runs);
  if (bad == UINT32_MAX && !fp_flags::Raised()) return true;
  // Replay on a copy: the run's own slots and block messages stay as they are.
  return !Locate(model, std::vector<double>(v, v + program_.slot_count), phases, bad, time, run, diags);
}

bool FaultCheck::CheckTerminal(const ModelState& model, std::span<const double> before, double time,
                               int run, lang::DiagnosticSink& diags) {
  const Code* terminal[] = {&program_.terminal};
  const Scan& scan = SlotsAfter(terminal);
  if (!scan.fixed.empty()) CheckIntegers(model, scan.fixed, time, run, diags);
  const std::uint32_t bad = FirstNonFinite(model.slots(), scan.runs);
  if (bad == UINT32_MAX && !fp_flags::Raised()) return true;
  return !Locate(model, std::vector<double>(before.begin(), before.end()), terminal, bad, time, run, diags);
}

bool FaultCheck::Locate(const ModelState& model, std::vector<double> start,
                        std::span<const Code* const> phases, std::uint32_t bad, double time, int run,
                        lang::DiagnosticSink& diags) const {
  std::vector<stdlib::Table> tables = model.tables();
  std::vector<stdlib::BlockEvent> events;
  ExecEnv env{&tables, &events};
  for (const Code* code : phases) {
    Site s = Replay(program_, *code, start, env);
    if (!s.found) continue;
    ReportSite(program_, s, *code, model.slots(), time, run, diags);
    return true;
  }
  fp_flags::Clear();
  // Flags raised with every variable finite, and no instruction of the
  // replay raising one: they came from the integrator's own arithmetic or
  // from code the JIT ran ahead of a branch, not from the model.
  if (bad == UINT32_MAX) return false;
  ReportUnlocated(model, bad, time, run, diags);
  return true;
}

// A variable that is not finite without a statement that made it so in this
// evaluation: an integrator output, or a value carried from before.
void FaultCheck::ReportUnlocated(const ModelState& model, std::uint32_t slot, double time, int run,
                                 lang::DiagnosticSink& diags) const {
  diags.report(lang::DiagCode::NonFiniteValue, SpanOfSlot(program_, slot),
               fmt::format("{} became {} at {} = {} in run {}; the run stops", program_.slot_name(slot),
                           FormatRoundTrip(model.slots()[slot]), program_.system_name(SystemSlot::Time),
                           FormatRoundTrip(time), run));
}

void FaultCheck::CheckIntegers(const ModelState& model, const std::vector<std::uint32_t>& fixed, double time,
                               int run, lang::DiagnosticSink& diags) {
  for (std::uint32_t k : fixed) {
    const double x = model.slots()[fixed_[k]];
    if (warned_[k] || !std::isfinite(x) || (x >= kIntegerMin && x <= kIntegerMax)) continue;
    warned_[k] = 1;
    diags.report(lang::DiagCode::IntegerOverflow, SpanOfSlot(program_, fixed_[k]),
                 fmt::format("the FIXED variable {} = {} at {} = {} in run {} is beyond INTEGER*4 "
                             "(-2147483648 to 2147483647); S/360 FORTRAN would have wrapped it "
                             "around, intgrl keeps the exact value and goes on",
                             program_.slot_name(fixed_[k]), FormatRoundTrip(x),
                             program_.system_name(SystemSlot::Time), FormatRoundTrip(time), run));
  }
}

}  // namespace intgrl::runtime
