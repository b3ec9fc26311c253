// Run-time faults: a statement that makes a variable NaN or Inf (division by
// zero, SQRT or ALOG of a negative number, a negative base to a real power,
// overflow), and integer overflow in FIXED arithmetic. docs/diagnostics.md
// lists which stop the run and which warn.
//
// Detection stays off the evaluator's hot path and out of the opcodes (the
// optimized and JIT tiers run the same stream): after every KEEP = 1
// evaluation the named variables its phases assign are scanned once, and
// the IEEE exception flags, cleared before it (fp_flags.h), are read. Only
// when a variable is not finite or a flag is raised is the fault located,
// by running the phases again on a copy of the slots with the reference
// tier one instruction at a time; the first instruction whose operands are
// finite and whose result is not (or that raised a flag) is the statement
// to blame. So a NaN that only reaches a comparison (IF (SQRT(X) .GT. 0.))
// or that AMAX1 drops stops the run too. Flags the replay does not
// reproduce came from the integrator or from code the JIT speculated, and
// are ignored. TERMINAL is checked the same way once it has run, replayed
// from the slots it started with.
#pragma once

#include <array>
#include <cstdint>
#include <span>
#include <utility>
#include <vector>

#include "lang/diagnostic.h"
#include "runtime/eval/model_state.h"

namespace intgrl::runtime {

// Reports a run-time message at statement `s`, with a note at the macro use
// whose expansion made the statement (as the checker's messages have).
lang::Diagnostic& ReportAtStatement(lang::DiagnosticSink& diags, lang::DiagCode code,
                                    const StatementInfo& s, std::string message);

// Whether the slots `runs` (FaultCheck::Scan::runs) hold finite values in
// every lane of a lane-interleaved array (slot s of lane l at
// v[s * width + l]): the scan Check makes, for a lane group's lanes at once.
bool LanesFinite(const double* v, std::size_t width, std::span<const std::pair<std::uint32_t, std::uint32_t>> runs);

class FaultCheck {
 public:
  // What Check scans after a set of phases: the slots, as ascending runs
  // [first, end) of consecutive slots (a loop over each, with no index per
  // slot), and the FIXED variables among them, as indices into fixed_.
  struct Scan {
    std::vector<std::pair<std::uint32_t, std::uint32_t>> runs;
    std::vector<std::uint32_t> fixed;
  };

  explicit FaultCheck(const Program& program);

  // After a KEEP = 1 evaluation that ran `phases` in order: false, with the
  // fault reported, if a variable is not finite; warns (W1031, once per
  // variable and run) about a FIXED variable beyond INTEGER*4.
  bool Check(const ModelState& model, std::span<const Code* const> phases, double time, int run,
             lang::DiagnosticSink& diags) {
    return Check(model, phases, SlotsAfter(phases), time, run, diags);
  }
  // The same with `scan`, what to scan after `phases`, looked up once
  // (SlotsAfter) by a caller that checks after the same phases at every step.
  bool Check(const ModelState& model, std::span<const Code* const> phases, const Scan& scan, double time,
             int run, lang::DiagnosticSink& diags);
  // The slots Check scans after `phases` ran: the states and the named
  // slots they assign (every named slot after INITIAL). Made at the first
  // request for these phases, not for every combination up front (at
  // 100,000 cells the 32 lists took 265 M instructions, 5 % of a CVODE run
  // of 51 steps, and the 16 with INITIAL each held every named slot). Only
  // the FIXED variables among them are checked against INTEGER*4: the
  // others keep the value the check before saw (the first point's scans
  // every named slot).
  const Scan& SlotsAfter(std::span<const Code* const> phases);
  // After TERMINAL, which started from the slots `before`: the same check,
  // the fault located by replaying TERMINAL from `before` (its statements
  // may read what they write, so the slots it left would replay wrongly).
  bool CheckTerminal(const ModelState& model, std::span<const double> before, double time, int run,
                     lang::DiagnosticSink& diags);

 private:
  // Replays `phases` on `start` and reports the fault there, or else the
  // variable `bad` itself (UINT32_MAX: none, only a flag was raised). False
  // if nothing was reported.
  bool Locate(const ModelState& model, std::vector<double> start, std::span<const Code* const> phases,
              std::uint32_t bad, double time, int run, lang::DiagnosticSink& diags) const;
  std::vector<char> ScanMarks(unsigned mask, const std::vector<char>& named) const;
  void CheckIntegers(const ModelState& model, const std::vector<std::uint32_t>& fixed, double time, int run,
                     lang::DiagnosticSink& diags);
  void ReportUnlocated(const ModelState& model, std::uint32_t slot, double time, int run,
                       lang::DiagnosticSink& diags) const;

  const Program& program_;
  // INITIAL, the ICs, DYNAMIC, DERIVATIVE, TERMINAL: bit k of a mask is phases_[k].
  std::array<const Code*, 5> phases_;
  // What to scan after the phases of each mask ran, once made.
  std::array<Scan, 32> scan_;
  std::array<bool, 32> scan_made_{};
  std::vector<char> named_;             // by slot: it has a name
  std::vector<std::uint32_t> fixed_;    // the FIXED variables
  std::vector<char> warned_;            // parallel to fixed_
};

}  // namespace intgrl::runtime
