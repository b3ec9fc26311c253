// OUTPUT / PRTPLT print-plots and tables after a run (csmp-language.md 6.2).
#include "runtime/output/print_plot.h"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>
#include <limits>

#include "runtime/common/number_format.h"
#include "runtime/compile/program.h"

namespace intgrl::runtime {
namespace {

constexpr std::uint32_t kTimeSlot = std::numeric_limits<std::uint32_t>::max();
constexpr std::uint32_t kNoSlot = kTimeSlot - 1;
constexpr std::size_t kPlotUpTo = 5;     // variables for a print-plot
constexpr std::size_t kColumnsUpTo = 9;  // for a column table; more: rows

void TrimRight(std::string& s) {
  while (!s.empty() && s.back() == ' ') s.pop_back();
}

std::vector<std::string> Names(const std::vector<lang::NameRef>& refs) {
  std::vector<std::string> out;
  for (const lang::NameRef& n : refs) out.push_back(n.name);
  return out;
}

// The LABEL (without ids) that heads the OUTPUT card at `index` of `deck`:
// the first one between it and the next OUTPUT card, else the last one
// before it.
std::string LabelFor(const lang::RunDeck& deck, std::size_t index) {
  std::uint32_t line = deck.outputs[index].span.loc.line;
  std::uint32_t next = std::numeric_limits<std::uint32_t>::max();
  for (std::size_t i = index + 1; i < deck.outputs.size(); ++i) {
    if (deck.outputs[i].kind == lang::OutputKind::Output) {
      next = deck.outputs[i].span.loc.line;
      break;
    }
  }
  std::string before, after;
  bool found_after = false;
  for (const lang::LabelCard& l : deck.labels) {
    if (!l.ids.empty()) continue;
    std::uint32_t at = l.span.loc.line;
    if (at < line) before = l.text;
    if (at > line && at < next && !found_after) {
      after = l.text;
      found_after = true;
    }
  }
  return found_after ? after : before;
}

// The limits of the values of `column` of `values` (NaNs skipped).
bool MinMax(const std::vector<std::vector<double>>& values, std::size_t column, double& lo,
            double& hi) {
  bool any = false;
  for (const std::vector<double>& row : values) {
    double v = row[column];
    if (!std::isfinite(v)) continue;
    if (!any) lo = hi = v;
    lo = std::min(lo, v);
    hi = std::max(hi, v);
    any = true;
  }
  return any;
}

}  // namespace

PlotLimits NiceLimits(double min, double max) {
  if (!std::isfinite(min) || !std::isfinite(max)) return {0.0, 1.0};
  if (min > max) std::swap(min, max);
  double span = max - min;
  if (span <= 0.0) span = min != 0.0 ? std::fabs(min) * 0.1 : 1.0;
  double raw = span / 10.0;
  double mag = std::pow(10.0, std::floor(std::log10(raw)));
  double f = raw / mag;
  double nice = 10.0;
  for (double c : {1.0, 2.0, 2.5, 5.0, 10.0}) {
    if (f <= c * (1.0 + 1e-9)) {
      nice = c;
      break;
    }
  }
  double step = nice * mag;
  PlotLimits l;
  l.low = std::floor(min / step + 1e-9) * step;
  l.high = std::ceil(max / step - 1e-9) * step;
  if (l.high <= l.low) l.high = l.low + step;
  // Drop the rounding noise of k*step (0.6000000000000001).
  auto clean = [](double v) {
    return v == 0.0 ? 0.0 : std::stod(fmt::format("{:.12g}", v));
  };
  l.low = clean(l.low);
  l.high = clean(l.high);
  return l;
}

int PlotColumn(double v, const PlotLimits& limits) {
  double range = limits.high - limits.low;
  if (!(range > 0.0)) return 0;
  double c = std::round((v - limits.low) / range * kPlotColumns);
  if (c < 0.0) return 0;
  if (c > kPlotColumns) return kPlotColumns;
  return static_cast<int>(c);
}

std::string FormatPrintPlot(const PrintPlot& p) {
  std::string out;
  if (!p.label.empty()) out += p.label + "\n";
  const std::size_t n = p.names.size();
  const int symbol_width = static_cast<int>(n) + 2;
  for (std::size_t j = 0; j < n; ++j) {
    std::string mid = fmt::format("'{}'={}", kPlotSymbols[j], p.names[j]);
    std::string line = fmt::format("{:<24}{:<15}{:<21}{:>15}", "", FormatCsmp(p.limits[j].low, 4),
                                   mid, FormatCsmp(p.limits[j].high, 4));
    TrimRight(line);
    out += line + "\n";
  }
  std::string head = fmt::format("{:<12}{:<12}{:<{}}  {:<{}}", p.x_name, n > 0 ? p.names[0] : "",
                                 "", kPlotColumns + 1, "", symbol_width);
  for (std::size_t j = 1; j < n; ++j) head += fmt::format("{:<13}", p.names[j]);
  for (const std::string& b : p.beside_names) head += fmt::format("{:<13}", b);
  TrimRight(head);
  out += head + "\n";
  std::string symbols(kPlotSymbols, std::min<std::size_t>(n, 5));
  for (std::size_t k = 0; k < p.x.size(); ++k) {
    std::string bar(kPlotColumns + 1, ' ');
    bar.front() = bar.back() = 'I';
    for (int c = 10; c < kPlotColumns; c += 10) bar[c] = '-';
    for (std::size_t j = n; j-- > 0;) {
      double v = p.plotted[j][k];
      if (std::isfinite(v)) bar[PlotColumn(v, p.limits[j])] = kPlotSymbols[j];
    }
    std::string row = fmt::format("{:<12}{:<12}{}  {:<{}}", FormatCsmp(p.x[k], 5),
                                  n > 0 ? FormatCsmp(p.plotted[0][k]) : "", bar, symbols,
                                  symbol_width);
    for (std::size_t j = 1; j < n; ++j) row += fmt::format("{:<13}", FormatCsmp(p.plotted[j][k]));
    for (const std::vector<double>& b : p.beside) row += fmt::format("{:<13}", FormatCsmp(b[k]));
    TrimRight(row);
    out += row + "\n";
  }
  return out;
}

PageOptions PageOptionsFor(const lang::RunDeck& deck, std::size_t index) {
  PageOptions options;
  for (const lang::PageCard& p : deck.pages) {
    std::size_t last = deck.outputs.size();
    for (std::size_t k = 0; k < p.output_count && k < deck.outputs.size(); ++k) {
      if (deck.outputs[k].kind == lang::OutputKind::Output) last = k;
    }
    if (last != index) continue;
    options.xyplot = options.xyplot || p.xyplot;
    options.group = options.group || p.group;
  }
  return options;
}

std::vector<OutputRequest> OutputRequests(const std::vector<const lang::RunDeck*>& decks,
                                          const std::string& time_name) {
  std::vector<OutputRequest> out;
  for (const lang::RunDeck* d : decks) {
    for (std::size_t i = 0; i < d->outputs.size(); ++i) {
      const lang::OutputCard& c = d->outputs[i];
      if (c.kind != lang::OutputKind::Output || c.names.empty()) continue;
      OutputRequest r;
      r.time_name = time_name;
      r.names = Names(c.names);
      PageOptions page = PageOptionsFor(*d, i);
      r.xyplot = page.xyplot;
      r.group = page.group;
      std::size_t curves = r.names.size() - (r.xyplot && r.names.size() > 1 ? 1 : 0);
      r.kind = curves <= kPlotUpTo     ? OutputRequest::Kind::Plot
               : r.names.size() <= kColumnsUpTo ? OutputRequest::Kind::Columns
                                                : OutputRequest::Kind::Rows;
      if (r.kind != OutputRequest::Kind::Plot) r.xyplot = false;
      r.fixed.assign(curves, std::nullopt);
      r.label = LabelFor(*d, i);
      out.push_back(std::move(r));
    }
    for (const lang::PrtpltCard& card : d->prtplts) {
      for (const lang::PrtpltItem& item : card.items) {
        OutputRequest r;
        r.time_name = time_name;
        r.names = {item.variable.name};
        if (item.low && item.high) {
          r.fixed.push_back(PlotLimits{*item.low, *item.high});
        } else {
          r.fixed.push_back(std::nullopt);
        }
        r.beside = Names(item.beside);
        out.push_back(std::move(r));
      }
    }
  }
  return out;
}

std::string FormatOutput(const OutputRequest& r, const std::vector<double>& times,
                         const std::vector<std::vector<double>>& values) {
  std::string head = r.label.empty() ? "" : r.label + "\n";
  if (r.kind == OutputRequest::Kind::Columns) {
    return head + FormatColumnTable(r.names, times, values, r.time_name);
  }
  if (r.kind == OutputRequest::Kind::Rows) return head + FormatRowTable(r.names, times, values, r.time_name);
  PrintPlot p;
  p.label = r.label;
  p.x_name = r.time_name;
  std::size_t first = 0;
  if (r.xyplot && r.names.size() > 1) {
    p.x_name = r.names[0];
    for (const std::vector<double>& row : values) p.x.push_back(row[0]);
    first = 1;
  } else {
    p.x = times;
  }
  for (std::size_t j = first; j < r.names.size(); ++j) {
    p.names.push_back(r.names[j]);
    std::vector<double> curve;
    for (const std::vector<double>& row : values) curve.push_back(row[j]);
    p.plotted.push_back(std::move(curve));
  }
  // Limits: fixed ones, else nice ones around each curve's (or, with GROUP,
  // every curve's) minimum and maximum.
  double group_lo = 0.0, group_hi = 0.0;
  bool group_any = false;
  for (std::size_t j = first; j < r.names.size(); ++j) {
    double lo = 0.0, hi = 0.0;
    if (!MinMax(values, j, lo, hi)) continue;
    group_lo = group_any ? std::min(group_lo, lo) : lo;
    group_hi = group_any ? std::max(group_hi, hi) : hi;
    group_any = true;
  }
  for (std::size_t j = first; j < r.names.size(); ++j) {
    std::size_t c = j - first;
    if (c < r.fixed.size() && r.fixed[c]) {
      p.limits.push_back(*r.fixed[c]);
      continue;
    }
    double lo = 0.0, hi = 0.0;
    if (r.group) {
      lo = group_lo;
      hi = group_hi;
    } else if (!MinMax(values, j, lo, hi)) {
      lo = 0.0;
      hi = 1.0;
    }
    p.limits.push_back(NiceLimits(lo, hi));
  }
  for (std::size_t b = 0; b < r.beside.size(); ++b) {
    p.beside_names.push_back(r.beside[b]);
    std::vector<double> col;
    for (const std::vector<double>& row : values) col.push_back(row[r.names.size() + b]);
    p.beside.push_back(std::move(col));
  }
  return FormatPrintPlot(p);
}

void PrintPlotWriter::BeginRun(const RunHeader& run) {
  stored_.clear();
  if (run.spec_index >= requests_.size()) return;
  for (OutputRequest r : requests_[run.spec_index]) {
    Stored s;
    std::vector<std::string> all = r.names;
    all.insert(all.end(), r.beside.begin(), r.beside.end());
    for (const std::string& n : all) {
      std::uint32_t slot = n == run.time_name() ? kTimeSlot : program_.find(n);
      if (slot != kTimeSlot && slot >= program_.slot_count) slot = kNoSlot;
      s.slots.push_back(slot);
    }
    s.request = std::move(r);
    stored_.push_back(std::move(s));
  }
}

void PrintPlotWriter::Sample(const RunHeader&, double time, const double* slots, bool,
                             bool save_point) {
  if (!save_point) return;
  for (Stored& s : stored_) {
    s.times.push_back(time);
    std::vector<double> row;
    row.reserve(s.slots.size());
    for (std::uint32_t slot : s.slots) {
      row.push_back(slot == kTimeSlot ? time
                    : slot == kNoSlot ? std::numeric_limits<double>::quiet_NaN()
                                      : slots[slot]);
    }
    s.values.push_back(std::move(row));
  }
}

void PrintPlotWriter::EndRun(const RunHeader&) {
  for (const Stored& s : stored_) {
    if (s.times.empty()) continue;
    out_ << '\n' << FormatOutput(s.request, s.times, s.values);
  }
  stored_.clear();
}

}  // namespace intgrl::runtime
