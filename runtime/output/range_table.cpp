// RANGE tables (csmp-language.md 6.2).
#include "runtime/output/range_table.h"

#include <fmt/format.h>

#include <cmath>

#include "runtime/common/number_format.h"
#include "runtime/compile/program.h"

namespace intgrl::runtime {

std::string FormatE11_4(double v) {
  if (!std::isfinite(v)) return fmt::format("{:>11}", std::isnan(v) ? "NaN" : v > 0 ? "Inf" : "-Inf");
  return fmt::format("{:>11}", FormatFortranE(v, 4));
}

std::string FormatRangeTable(double t0, double t1, const std::vector<RangeEntry>& entries,
                             const std::string& time_name) {
  std::string out = fmt::format("PROBLEM DURATION {} TO {}\n", FormatE11_4(t0), FormatE11_4(t1));
  out += fmt::format("{:<10}{:>13}{:>13}{:>13}{:>13}\n", "VARIABLE", "MINIMUM", time_name, "MAXIMUM",
                     time_name);
  for (const RangeEntry& e : entries) {
    if (!e.seen) {
      out += fmt::format("{:<10}  NOT A VARIABLE OF THE MODEL\n", e.name);
      continue;
    }
    out += fmt::format("{:<10}  {}  {}  {}  {}\n", e.name, FormatE11_4(e.min),
                       FormatE11_4(e.min_time), FormatE11_4(e.max), FormatE11_4(e.max_time));
  }
  return out;
}

void RangeTable::BeginRun(const RunHeader& run) {
  entries_.clear();
  any_ = false;
  if (run.spec_index >= names_.size()) return;
  for (const std::string& name : names_[run.spec_index]) {
    RangeEntry e;
    e.name = name;
    e.slot = program_.find(name);
    entries_.push_back(std::move(e));
  }
}

void RangeTable::Sample(const RunHeader&, double time, const double* slots, bool, bool) {
  if (entries_.empty()) return;
  if (!any_) t0_ = time;
  t1_ = time;
  any_ = true;
  for (RangeEntry& e : entries_) {
    if (e.slot >= program_.slot_count) continue;
    double v = slots[e.slot];
    if (!e.seen) {
      e.min = e.max = v;
      e.min_time = e.max_time = time;
      e.seen = true;
      continue;
    }
    if (v < e.min) {
      e.min = v;
      e.min_time = time;
    }
    if (v > e.max) {
      e.max = v;
      e.max_time = time;
    }
  }
}

void RangeTable::EndRun(const RunHeader& run) {
  if (entries_.empty() || !any_) return;
  out_ << '\n' << FormatRangeTable(t0_, t1_, entries_, run.time_name());
}

}  // namespace intgrl::runtime
