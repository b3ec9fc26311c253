// Helpers for tests that run listings through intgrl's public API.
#pragma once

#include <map>
#include <string>

#include <gtest/gtest.h>

#include "tests/support/paths.h"
#include "runtime/api/interpreter.h"

namespace intgrl::testing {

inline std::string SourcePath(const std::string& relative) {
  return std::string(intgrl::test::SourceDir()) + "/" + relative;
}

struct RunOutput {
  bool loaded = false;
  runtime::RunStatus status = runtime::RunStatus::InputError;
  std::vector<runtime::Series> runs;
  std::string diagnostics;
};

// Runs a loaded listing (if `loaded`) into a RunOutput; its RunStats into
// `stats` if given.
inline RunOutput RunInterpreter(Interpreter& in, bool loaded, runtime::RunStats* stats = nullptr) {
  RunOutput out;
  out.loaded = loaded;
  if (loaded) {
    runtime::SeriesRecorder recorder;
    out.status = in.Run(recorder, stats);
    out.runs = std::move(recorder.runs());
  }
  out.diagnostics = in.RenderDiagnostics();
  return out;
}

// Runs a listing file with --set style overrides and an optional method.
inline RunOutput RunFile(const std::string& relative, std::map<std::string, double> overrides = {},
                         const std::string& method = "") {
  Options options;
  options.overrides = std::move(overrides);
  options.method = method;
  Interpreter in(options);
  bool loaded = in.LoadFile(SourcePath(relative));
  return RunInterpreter(in, loaded);
}

// Runs listing text.
inline RunOutput RunText(const std::string& text, std::map<std::string, double> overrides = {},
                         const std::string& method = "") {
  Options options;
  options.overrides = std::move(overrides);
  options.method = method;
  Interpreter in(options);
  bool loaded = in.LoadString("test.csmp", text);
  return RunInterpreter(in, loaded);
}

// Expects `in` to have reported `code` with `severity` at line:col (the
// first report of that code is the one checked).
inline void ExpectDiagnosticAt(const Interpreter& in, lang::DiagCode code, lang::Severity severity,
                               std::uint32_t line, std::uint32_t col) {
  const lang::Diagnostic* d = nullptr;
  for (const lang::Diagnostic& x : in.diagnostics().all()) {
    if (x.code == code && d == nullptr) d = &x;
  }
  ASSERT_NE(d, nullptr) << "expected " << lang::DiagCodeName(code) << ", got:\n" << in.RenderDiagnostics();
  EXPECT_EQ(d->severity, severity);
  EXPECT_EQ(d->span.loc.line, line) << in.RenderDiagnostics();
  EXPECT_EQ(d->span.loc.col, col) << in.RenderDiagnostics();
}

// The value of `name` at the last sample (a failure if it is not recorded).
inline double Last(const runtime::Series& s, const std::string& name) {
  int c = s.column(name);
  EXPECT_GE(c, 0) << name << " is not recorded";
  return c < 0 || s.rows.empty() ? 0.0 : s.rows.back()[c];
}

inline bool Has(const std::string& text, const std::string& part) { return text.find(part) != std::string::npos; }

// The value of `name` at the sample whose time is closest to `t`.
inline double ValueAt(const runtime::Series& s, const std::string& name, double t) {
  int c = s.column(name);
  EXPECT_GE(c, 0) << name << " is not recorded";
  if (c < 0) return 0.0;
  std::size_t best = 0;
  for (std::size_t k = 1; k < s.times.size(); ++k) {
    if (std::abs(s.times[k] - t) < std::abs(s.times[best] - t)) best = k;
  }
  return s.rows[best][c];
}

}  // namespace intgrl::testing
