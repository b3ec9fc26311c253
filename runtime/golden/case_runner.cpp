// One test case, in-process (runtime/golden/case_runner.h).
#include "runtime/golden/case_runner.h"

#include "runtime/api/interpreter.h"

#include <chrono>
#include <fstream>
#include <memory>
#include <sstream>

#include <fmt/format.h>

#include "runtime/golden/compare.h"
#include "runtime/golden/csv_reader.h"
#include "runtime/golden/printout_reader.h"
#include "runtime/golden/recorder.h"
#include "runtime/golden/res_dat_reader.h"
#include "lang/fst/fst_front_end.h"
#include "runtime/output/print_plot.h"
#include "runtime/output/res_dat_writer.h"
#include "runtime/output/range_table.h"

namespace intgrl::golden {
namespace {

bool IsCsv(const std::string& path) { return path.size() >= 4 && path.compare(path.size() - 4, 4, ".csv") == 0; }

bool ReadWhole(const std::string& path, std::string& text) {
  std::ifstream in(path, std::ios::binary);
  if (!in) return false;
  std::ostringstream s;
  s << in.rdbuf();
  text = s.str();
  return static_cast<bool>(in) || in.eof();
}

void AddLines(std::vector<std::string>& details, const std::string& text) {
  std::istringstream in(text);
  std::string line;
  while (std::getline(in, line)) details.push_back(line);
}

// The run-time errors reported since diagnostic `from`.
std::string RunErrors(const Interpreter& in, std::size_t from) {
  std::string text;
  const auto& all = in.diagnostics().all();
  for (std::size_t k = from; k < all.size(); ++k) {
    if (all[k].severity == lang::Severity::Error) text += lang::Render(all[k], in.sources());
  }
  return text;
}

// An expected file by its extension: NAME.csv, NAME.res (FST's RES.DAT) or
// NAME.out (a printout).
ExpectedRead ReadExpected(const std::string& path, const std::string& text, const std::string& time_name) {
  if (IsCsv(path)) return ReadExpectedCsv(text, time_name);
  if (IsResDatPath(path)) return ReadResDat(text, time_name);
  return ReadPrintout(text, time_name);
}

// An expected file read for the listing's TIME name.
struct ExpectedFile {
  std::string path;
  ExpectedRead read;
  std::unique_ptr<ValueRecorder> recorder;
};

// Reads every expected file of the case; false, with the case marked
// unreadable (exit 66), if one cannot be read or holds no values.
bool ReadExpectedFiles(const CaseInput& input, const Interpreter& in, const Tolerance& tolerance,
                       std::vector<ExpectedFile>& files, CaseResult& result) {
  const std::string& time_name = in.program().system_name(runtime::SystemSlot::Time);
  for (const std::string& path : input.test.expected) {
    std::string text;
    if (!ReadWhole(path, text)) {
      result.outcome = Outcome::Unreadable;
      result.summary = "cannot read " + path;
      return false;
    }
    ExpectedFile file{path, ReadExpected(path, text, time_name), {}};
    if (!file.read.errors.empty()) {
      result.outcome = Outcome::Unreadable;
      result.summary = "cannot read the values of " + path;
      for (const std::string& e : file.read.errors) result.details.push_back(path + ": " + e);
      return false;
    }
    files.push_back(std::move(file));
  }
  // The recorders refer to the expected values, so they are made once the
  // files have their places.
  for (ExpectedFile& f : files) f.recorder = std::make_unique<ValueRecorder>(in.program(), f.read.expected, tolerance);
  return true;
}

// Runs the listing with a recorder per expected file and compares. The
// rows before a run-time failure are still compared: a case whose run
// fails at TIME 7 is judged on what it printed, and fails in any case.
void Check(const CaseInput& input, const CaseSettings& settings, Interpreter& in, CaseResult& result) {
  if (input.test.expected.empty()) {
    result.outcome = Outcome::Unreadable;
    result.summary = "no expected file " + input.test.name + ".out, " + input.test.name + ".res or " +
                     input.test.name + ".csv (--update writes one)";
    return;
  }
  std::vector<ExpectedFile> files;
  if (!ReadExpectedFiles(input, in, settings.tolerance, files, result)) return;
  runtime::ObserverList observers;
  for (ExpectedFile& f : files) observers.Add(f.recorder.get());
  const std::size_t before = in.diagnostics().all().size();
  const runtime::RunStatus status = in.Run(observers);
  const std::string time_name = in.program().system_name(runtime::SystemSlot::Time);
  std::vector<std::string> differences;
  for (ExpectedFile& f : files) {
    Comparison c = Compare(f.read.expected, *f.recorder, settings.tolerance);
    result.compared += c.compared;
    result.differing += c.differing;
    for (const std::string& name : c.unknown_names) {
      result.details.push_back(f.path + ": " + name + " is not a variable of the listing");
    }
    for (const Difference& d : c.differences) {
      const std::string prefix = files.size() > 1 ? f.path + ": " : "";
      if (differences.size() < kReportedDifferences) differences.push_back(prefix + Describe(d, time_name));
    }
  }
  result.details.insert(result.details.end(), differences.begin(), differences.end());
  if (status != runtime::RunStatus::Ok) AddLines(result.details, RunErrors(in, before));
  if (result.differing == 0 && status == runtime::RunStatus::Ok) {
    result.outcome = Outcome::Passed;
    return;
  }
  result.outcome = Outcome::Failed;
  result.summary = result.differing > 0
                       ? fmt::format("{} of {} values differ", result.differing, result.compared)
                       : "the run failed part-way";
  if (result.differing > 0 && status != runtime::RunStatus::Ok) result.summary += "; the run failed part-way";
}

// The columns --vars names for a CSV; false (with the case failed) if one is unknown.
bool CsvColumns(const CaseInput& input, const Interpreter& in, std::vector<runtime::OutputVariable>& columns,
                CaseResult& result) {
  const std::string& time_name = in.program().system_name(runtime::SystemSlot::Time);
  for (const std::string& name : input.csv_vars) {
    if (name == time_name) continue;
    std::uint32_t slot = in.program().find(name);
    if (slot >= in.program().slot_count) {
      result.outcome = Outcome::ListingError;
      result.summary = input.test.args + ": --vars: " + name + " is not a variable of the listing";
      return false;
    }
    columns.push_back(runtime::OutputVariable{name, slot});
  }
  return true;
}

// Writes `text` to `path` unless it already holds it; false if it cannot.
bool WriteIfChanged(const std::string& path, const std::string& text, CaseResult& result) {
  std::string old;
  if (ReadWhole(path, old) && old == text) return true;
  std::ofstream out(path, std::ios::binary);
  out << text;
  out.close();
  if (!out) {
    result.outcome = Outcome::Failed;
    result.summary = "cannot write " + path;
    return false;
  }
  result.written.push_back(path);
  return true;
}

// --update: one run writes every form (the printout as `intgrl run` prints
// it, the CSV as `--csv` writes it, an FST listing's RES.DAT table); each
// expected file gets its own. A case without one gets NAME.csv, or NAME.res
// for an FST listing (the table FST users compare). Nothing is written from
// a run that failed, so a fault cannot replace good expectations with a
// truncated table.
void Update(const CaseInput& input, Interpreter& in, CaseResult& result) {
  std::vector<std::string> paths = input.test.expected;
  if (paths.empty()) paths.push_back(input.test.name + (in.fst() != nullptr ? ".res" : ".csv"));
  std::vector<runtime::OutputVariable> columns;
  if (!CsvColumns(input, in, columns, result)) return;
  std::ostringstream printout, csv, res;
  runtime::PrintTableWriter table(printout);
  runtime::PrintPlotWriter print_plots(in.print_plots(), in.program(), printout);
  runtime::RangeTable ranges(in.ranges(), in.program(), printout);
  runtime::CsvWriter csv_writer(csv, in.planned_runs() != 1, columns);
  runtime::ObserverList observers;
  observers.Add(&table);
  observers.Add(&print_plots);
  observers.Add(&ranges);
  observers.Add(&csv_writer);
  // An FST listing's NAME.res: its RES.DAT table as `intgrl run` prints it.
  std::unique_ptr<runtime::ResDatWriter> res_writer;
  if (in.fst() != nullptr) {
    res_writer = std::make_unique<runtime::ResDatWriter>(res, in.fst()->ipform,
                                                         lang::fst::InitiallyKnown(in.listing(), *in.fst()));
    observers.Add(res_writer.get());
  }
  const std::size_t before = in.diagnostics().all().size();
  if (in.Run(observers) != runtime::RunStatus::Ok) {
    result.outcome = Outcome::Failed;
    result.summary = "the run failed part-way; no expected file written";
    AddLines(result.details, RunErrors(in, before));
    return;
  }
  for (const std::string& path : paths) {
    const std::string text = IsCsv(path) ? csv.str() : IsResDatPath(path) && res_writer ? res.str() : printout.str();
    if (!WriteIfChanged(path, text, result)) return;
  }
  result.outcome = result.written.empty() ? Outcome::Unchanged : Outcome::Updated;
}

}  // namespace

CaseResult RunCase(const CaseInput& input, const CaseSettings& settings) {
  const auto start = std::chrono::steady_clock::now();
  CaseResult result;
  result.name = input.test.name;
  if (!input.input_error.empty()) {
    result.outcome = Outcome::ListingError;
    result.summary = input.input_error;
  } else {
    Interpreter in(ToInterpreterOptions(input.load, input.run));
    if (!in.LoadFile(input.test.listing)) {
      result.outcome = in.file_unreadable() ? Outcome::Unreadable : Outcome::ListingError;
      result.summary = in.file_unreadable() ? "cannot read " + input.test.listing : "the listing has errors";
      AddLines(result.details, in.RenderDiagnostics());
    } else if (settings.update) {
      Update(input, in, result);
    } else {
      Check(input, settings, in, result);
    }
  }
  result.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  return result;
}

}  // namespace intgrl::golden
