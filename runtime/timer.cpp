// Timer defaults and adjustments, after csmp-language.md section 5.1.
//
// A value the user gave that already fits is kept bit for bit: DELT=0.0001
// with PRDEL=0.01 stays 0.0001, rather than becoming 0.001/10, which differs
// in the last bit. Only values that do not fit are adjusted, with a warning.
#include "runtime/timer.h"

#include <cmath>

#include <fmt/format.h>

namespace intgrl::runtime {
namespace {

// How close a ratio must be to a whole number to count as one.
constexpr double kRatioTolerance = 1e-9;

bool IsWhole(double ratio) { return std::fabs(ratio - std::round(ratio)) <= kRatioTolerance * ratio; }

double* Field(TimerValues& t, const std::string& name) {
  if (name == "FINTIM") return &t.fintim;
  if (name == "DELT") return &t.delt;
  if (name == "DELMIN") return &t.delmin;
  if (name == "DELMAX") return &t.delmax;
  if (name == "PRDEL") return &t.prdel;
  if (name == "OUTDEL") return &t.outdel;
  return nullptr;
}

void Warn(lang::DiagnosticSink& diags, lang::SourceSpan where, const std::string& message) {
  diags.report(lang::DiagCode::TimerAdjusted, where, message);
}

// Rule 3: the smaller interval becomes a submultiple of the larger.
void FitIntervals(TimerValues& t, lang::SourceSpan where, lang::DiagnosticSink& diags) {
  double& small = t.prdel <= t.outdel ? t.prdel : t.outdel;
  double large = t.prdel <= t.outdel ? t.outdel : t.prdel;
  double ratio = large / small;
  if (IsWhole(ratio)) return;
  double fitted = large / std::trunc(ratio + 0.5);
  Warn(diags, where, fmt::format("{} changed from {:g} to {:g} to divide {:g}",
                                 &small == &t.prdel ? "PRDEL" : "OUTDEL", small, fitted, large));
  small = fitted;
}

// Rule 5: DELT defaults to H/16 and is made a submultiple of H.
void FitStep(TimerValues& t, double h, lang::SourceSpan where, lang::DiagnosticSink& diags) {
  if (t.delt <= 0.0) {
    t.delt = h / 16.0;
    return;
  }
  if (t.delt > h) {
    Warn(diags, where, fmt::format("DELT changed from {:g} to the output interval {:g}", t.delt, h));
    t.delt = h;
    return;
  }
  double ratio = h / t.delt;
  if (IsWhole(ratio)) return;
  double fitted = h / std::trunc(ratio + 0.9);
  Warn(diags, where, fmt::format("DELT changed from {:g} to {:g} to divide the output interval {:g}",
                                 t.delt, fitted, h));
  t.delt = fitted;
}

}  // namespace

bool IsTimerName(const std::string& name) {
  TimerValues t;
  return Field(t, name) != nullptr;
}

TimerValues ReadTimer(const std::vector<const lang::RunDeck*>& decks,
                      const std::map<std::string, double>& overrides, lang::DiagnosticSink& diags) {
  TimerValues t;
  for (const lang::RunDeck* deck : decks) {
    for (const lang::TimerCard& card : deck->timers) {
      for (const lang::DataItem& item : card.items) {
        double* f = Field(t, item.name);
        if (f == nullptr) {
          diags.report(lang::DiagCode::BadTimerName, item.span,
                       item.name + " is not a timer variable (FINTIM, DELT, DELMIN, DELMAX, PRDEL, "
                                   "OUTDEL); it is ignored");
          continue;
        }
        if (!item.values.empty()) *f = item.values.front();
      }
    }
    for (const lang::OutputCard& card : deck->outputs) {
      if (!card.interval) continue;
      if (card.kind == lang::OutputKind::Print) t.prdel = *card.interval;
      if (card.kind == lang::OutputKind::Save) t.outdel = *card.interval;
    }
  }
  for (const auto& [name, value] : overrides) {
    if (double* f = Field(t, name)) *f = value;
  }
  return t;
}

bool PlanTimer(const TimerValues& in, lang::SourceSpan where, TimerPlan& plan,
               lang::DiagnosticSink& diags, double tlast) {
  TimerValues t = in;
  if (!(t.fintim > 0.0) || !std::isfinite(t.fintim)) {
    diags.report(lang::DiagCode::FintimZero, where,
                 t.fintim == 0.0 ? "FINTIM is zero or missing; give it on a CONTRL or TIMER card"
                                 : "FINTIM must be a positive number");
    return false;
  }
  if (!(t.fintim > tlast)) {
    diags.report(lang::DiagCode::FintimZero, where,
                 fmt::format("FINTIM = {:g} is not after TIME = {:g}, where the continued run "
                             "stopped; on a CONTINUE run FINTIM is the absolute end time",
                             t.fintim, tlast));
    return false;
  }
  for (double v : {t.delt, t.prdel, t.outdel, t.delmin, t.delmax}) {
    if (v < 0.0 || !std::isfinite(v)) {
      diags.report(lang::DiagCode::BadDataValue, where, "timer values must not be negative");
      return false;
    }
  }
  const double span = t.fintim - tlast;
  if (t.delmin <= 0.0) t.delmin = t.fintim * 1.0e-7;                     // rule 1
  if (t.prdel <= 0.0 && t.outdel <= 0.0) t.prdel = t.outdel = t.fintim / 100.0;  // rule 2
  if (t.prdel <= 0.0) t.prdel = t.outdel;
  if (t.outdel <= 0.0) t.outdel = t.prdel;
  FitIntervals(t, where, diags);                                         // rule 3
  double h = std::min(t.prdel, t.outdel);
  double intervals = span / h;                                           // rule 4
  if (!IsWhole(intervals)) {
    double fitted = h * std::trunc(intervals + 0.0001);
    if (fitted <= 0.0) fitted = h;
    Warn(diags, where, fmt::format("FINTIM changed from {:g} to {:g}, a whole number of output "
                                   "intervals", t.fintim, fitted + tlast));
    t.fintim = fitted + tlast;
  }
  FitStep(t, h, where, diags);                                           // rule 5
  if (t.delmax <= 0.0) t.delmax = h;                                     // rule 6
  plan.values = t;
  plan.start_time = tlast;
  plan.steps = std::llround((t.fintim - tlast) / t.delt);
  plan.print_every = std::max(1LL, std::llround(t.prdel / t.delt));
  plan.save_every = std::max(1LL, std::llround(t.outdel / t.delt));
  return true;
}

}  // namespace intgrl::runtime
