// Running small FST listings in the tests of the FST dialect (tests/unit/fst_*)
// and of FORTRAN after STOP (tests/unit/csmp_fortran_subprograms_test.cpp).
#pragma once

#include <cmath>
#include <string>
#include <utility>
#include <vector>

#include "tests/support/run_helpers.h"

namespace intgrl::testing {

struct FstRun {
  bool loaded = false;
  runtime::RunStatus status = runtime::RunStatus::InputError;
  std::vector<runtime::Series> runs;
  runtime::RunStats stats;
  std::string diagnostics;
  std::vector<lang::Diagnostic> all;
  bool has(lang::DiagCode code) const {
    for (const lang::Diagnostic& d : all) {
      if (d.code == code) return true;
    }
    return false;
  }
};

inline FstRun RunFst(const std::string& text, const std::string& name = "model.fst",
                     runtime::Tier tier = runtime::Tier::Interp) {
  Options options;
  options.tier = tier;
  Interpreter in(options);
  FstRun out;
  out.loaded = in.LoadString(name, text);
  if (out.loaded) {
    runtime::SeriesRecorder r;
    out.status = in.Run(r, &out.stats);
    out.runs = std::move(r.runs());
  }
  out.diagnostics = in.RenderDiagnostics();
  out.all = in.diagnostics().all();
  return out;
}

// The value of `name` at the sample of TIME `time`.
inline double At(const runtime::Series& s, const std::string& name, double time) {
  std::vector<double> v = s.values(name);
  for (std::size_t k = 0; k < s.times.size(); ++k) {
    if (std::fabs(s.times[k] - time) < 1e-9) return v.at(k);
  }
  ADD_FAILURE() << "no sample of " << name << " at " << time;
  return NAN;
}

// `text` with each (from, to) replaced once, in order (a failure if a
// `from` is not there).
inline std::string Edited(std::string text, const std::vector<std::pair<std::string, std::string>>& edits) {
  for (const auto& [from, to] : edits) {
    std::size_t at = text.find(from);
    EXPECT_NE(at, std::string::npos) << from;
    if (at != std::string::npos) text.replace(at, from.size(), to);
  }
  return text;
}

// `text` is refused (nothing runs) with diagnostics holding each of
// `parts` (a location such as "model.fst:15:9", a code, the message).
inline void ExpectRefused(const std::string& text, const std::vector<std::string>& parts,
                          const std::string& name = "model.fst") {
  FstRun r = RunFst(text, name);
  EXPECT_FALSE(r.loaded);
  for (const std::string& part : parts) EXPECT_TRUE(Has(r.diagnostics, part)) << part << " in\n" << r.diagnostics;
}

}  // namespace intgrl::testing
