// Timer defaults and adjustments, after csmp-language.md section 5.1.
//
// A value the user gave that already fits is kept bit for bit: DELT=0.0001
// with PRDEL=0.01 stays 0.0001, rather than becoming 0.001/10, which differs
// in the last bit. Only values that do not fit are adjusted, with a warning.
#include "runtime/run/timer.h"

#include <cmath>

#include <fmt/format.h>

namespace intgrl::runtime {
namespace {

// How close a ratio must be to a whole number to count as one.
constexpr double kRatioTolerance = 1e-9;

bool IsWhole(double ratio) { return std::fabs(ratio - std::round(ratio)) <= kRatioTolerance * ratio; }

using lang::NameOf;
using lang::SystemName;

// The timer value a system variable holds, or null (TIME and KEEP).
double* Field(TimerValues& t, SystemName n) {
  switch (n) {
    case SystemName::Fintim: return &t.fintim;
    case SystemName::Delt: return &t.delt;
    case SystemName::Delmin: return &t.delmin;
    case SystemName::Delmax: return &t.delmax;
    case SystemName::Prdel: return &t.prdel;
    case SystemName::Outdel: return &t.outdel;
    case SystemName::Time:
    case SystemName::Keep: return nullptr;
  }
  return nullptr;
}

// The timer value the listing calls `name`, or null.
double* Field(TimerValues& t, const std::string& name, const lang::SystemNames& names) {
  int k = lang::SystemNameIndex(names, name);
  return k < 0 ? nullptr : Field(t, static_cast<SystemName>(k));
}

// Where the value of a timer variable was given, or null (DELMIN, DELMAX:
// no message is about them).
lang::SourceSpan* FieldSpan(TimerValues& t, SystemName n) {
  switch (n) {
    case SystemName::Fintim: return &t.fintim_at;
    case SystemName::Delt: return &t.delt_at;
    case SystemName::Prdel: return &t.prdel_at;
    case SystemName::Outdel: return &t.outdel_at;
    default: return nullptr;
  }
}

lang::SourceSpan* FieldSpan(TimerValues& t, const std::string& name, const lang::SystemNames& names) {
  int k = lang::SystemNameIndex(names, name);
  return k < 0 ? nullptr : FieldSpan(t, static_cast<SystemName>(k));
}

// The card that gave a value, or the deck's closing card for a default.
lang::SourceSpan At(lang::SourceSpan given, lang::SourceSpan where) {
  return given.loc.valid() ? given : where;
}

void Warn(lang::DiagnosticSink& diags, lang::SourceSpan where, const std::string& message) {
  diags.report(lang::DiagCode::TimerAdjusted, where, message);
}

// Rule 3: the smaller interval becomes a submultiple of the larger.
void FitIntervals(TimerValues& t, lang::SourceSpan where, lang::DiagnosticSink& diags,
                  const lang::SystemNames& names) {
  double& small = t.prdel <= t.outdel ? t.prdel : t.outdel;
  double large = t.prdel <= t.outdel ? t.outdel : t.prdel;
  double ratio = large / small;
  if (IsWhole(ratio)) return;
  double fitted = large / std::trunc(ratio + 0.5);
  const bool print_interval = &small == &t.prdel;
  Warn(diags, At(print_interval ? t.prdel_at : t.outdel_at, where),
       fmt::format("{} changed from {:g} to {:g} to divide {:g}",
                   NameOf(names, print_interval ? SystemName::Prdel : SystemName::Outdel), small, fitted,
                   large));
  small = fitted;
}

// Rule 5: DELT defaults to H/16 and is made a submultiple of H.
void FitStep(TimerValues& t, double h, lang::SourceSpan where, lang::DiagnosticSink& diags,
             const lang::SystemNames& names) {
  const std::string& delt = NameOf(names, SystemName::Delt);
  if (t.delt <= 0.0) {
    t.delt = h / 16.0;
    return;
  }
  if (t.delt > h) {
    Warn(diags, At(t.delt_at, where),
         fmt::format("{} changed from {:g} to the output interval {:g}", delt, t.delt, h));
    t.delt = h;
    return;
  }
  double ratio = h / t.delt;
  if (IsWhole(ratio)) return;
  double fitted = h / std::trunc(ratio + 0.9);
  Warn(diags, At(t.delt_at, where),
       fmt::format("{} changed from {:g} to {:g} to divide the output interval {:g}", delt, t.delt, fitted, h));
  t.delt = fitted;
}

}  // namespace

bool IsTimerName(const std::string& name, const lang::SystemNames& names) {
  TimerValues t;
  return Field(t, name, names) != nullptr;
}

TimerValues ReadTimer(const std::vector<const lang::RunDeck*>& decks,
                      const std::map<std::string, double>& overrides,
                      const lang::SystemNames& names, lang::DiagnosticSink& diags) {
  TimerValues t;
  for (const lang::RunDeck* deck : decks) {
    for (const lang::TimerCard& card : deck->timers) {
      for (const lang::DataItem& item : card.items) {
        double* f = Field(t, item.name, names);
        if (f == nullptr) {
          diags.report(lang::DiagCode::BadTimerName, item.span,
                       fmt::format("{} is not a timer variable ({}, {}, {}, {}, {}, {}); it is ignored",
                                   item.name, NameOf(names, SystemName::Fintim),
                                   NameOf(names, SystemName::Delt), NameOf(names, SystemName::Delmin),
                                   NameOf(names, SystemName::Delmax), NameOf(names, SystemName::Prdel),
                                   NameOf(names, SystemName::Outdel)));
          continue;
        }
        if (!item.values.empty()) *f = item.values.front();
        if (lang::SourceSpan* at = FieldSpan(t, item.name, names)) *at = item.span;
      }
    }
    for (const lang::OutputCard& card : deck->outputs) {
      if (!card.interval) continue;
      if (card.kind == lang::OutputKind::Print) {
        t.prdel = *card.interval;
        t.prdel_at = card.interval_span;
      }
      if (card.kind == lang::OutputKind::Save) {
        t.outdel = *card.interval;
        t.outdel_at = card.interval_span;
      }
    }
  }
  ApplyTimerOverrides(t, overrides, names);
  return t;
}

void ApplyTimerOverrides(TimerValues& t, const std::map<std::string, double>& overrides,
                         const lang::SystemNames& names) {
  for (const auto& [name, value] : overrides) {
    if (double* f = Field(t, name, names)) *f = value;
    if (lang::SourceSpan* at = FieldSpan(t, name, names)) *at = {};
  }
}

bool PlanTimer(const TimerValues& in, lang::SourceSpan where, TimerPlan& plan,
               lang::DiagnosticSink& diags, const lang::SystemNames& names, double tlast) {
  TimerValues t = in;
  const std::string& fintim = NameOf(names, SystemName::Fintim);
  if (!(t.fintim > 0.0) || !std::isfinite(t.fintim)) {
    diags.report(lang::DiagCode::FintimZero, At(t.fintim_at, where),
                 t.fintim == 0.0 ? fintim + " is zero or missing; give it on a CONTRL or TIMER card"
                                 : fintim + " must be a positive number");
    return false;
  }
  if (!(t.fintim > tlast)) {
    diags.report(lang::DiagCode::FintimZero, where,
                 fmt::format("{0} = {1:g} is not after {2} = {3:g}, where the continued run "
                             "stopped; on a CONTINUE run {0} is the absolute end time",
                             fintim, t.fintim, NameOf(names, SystemName::Time), tlast));
    return false;
  }
  for (double v : {t.delt, t.prdel, t.outdel, t.delmin, t.delmax}) {
    if (v < 0.0 || !std::isfinite(v)) {
      diags.report(lang::DiagCode::BadDataValue, where, "timer values must not be negative");
      return false;
    }
  }
  const double span = t.fintim - tlast;
  // Rule 1, from the FINTIM as given, before rule 4 rounds it (the order of
  // the rules in csmp-language.md 5.1; GD-PORT's order is not known, and
  // Stenstrom's banners, FINTIM 15 and 60, cannot tell the two apart).
  if (t.delmin <= 0.0) t.delmin = t.fintim * 1.0e-7;
  // Rule 2. The sources disagree when only one interval is given: Stenstrom
  // says the other is FINTIM/100, GD-PORT sets it equal to the one given.
  // intgrl follows GD-PORT (csmp-language.md 5.1 recommends it; 11 item 6).
  if (t.prdel <= 0.0 && t.outdel <= 0.0) t.prdel = t.outdel = t.fintim / 100.0;
  if (t.prdel <= 0.0) t.prdel = t.outdel;
  if (t.outdel <= 0.0) t.outdel = t.prdel;
  FitIntervals(t, where, diags, names);                                   // rule 3
  double h = std::min(t.prdel, t.outdel);
  double intervals = span / h;                                           // rule 4
  if (!IsWhole(intervals)) {
    double fitted = h * std::trunc(intervals + 0.0001);
    if (fitted <= 0.0) fitted = h;
    Warn(diags, At(t.fintim_at, where),
         fmt::format("{} changed from {:g} to {:g}, a whole number of output intervals", fintim, t.fintim,
                     fitted + tlast));
    t.fintim = fitted + tlast;
  }
  FitStep(t, h, where, diags, names);                                    // rule 5
  if (t.delmax <= 0.0) t.delmax = h;                                     // rule 6
  plan.values = t;
  plan.start_time = tlast;
  plan.steps = std::llround((t.fintim - tlast) / t.delt);
  plan.print_every = std::max(1LL, std::llround(t.prdel / t.delt));
  plan.save_every = std::max(1LL, std::llround(t.outdel / t.delt));
  return true;
}

}  // namespace intgrl::runtime
