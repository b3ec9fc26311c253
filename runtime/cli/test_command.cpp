// The test subcommand (runtime/cli/test_command.h): finds the cases, reads
// each NAME.args as `intgrl run` options, runs the cases in-process (on -j
// threads), prints the report as the cases finish, in order, and writes the
// JUnit file.
#include "runtime/cli/test_command.h"

#include <cmath>
#include <condition_variable>
#include <fstream>
#include <iostream>
#include <mutex>
#include <optional>
#include <sstream>
#include <thread>

#include "intgrl/intgrl.h"
#include "runtime/cli/common_options.h"
#include "runtime/cli/exit_codes.h"
#include "runtime/cli/interrupt.h"
#include "runtime/golden/case_runner.h"
#include "runtime/golden/junit.h"
#include "runtime/golden/report.h"
#include "runtime/golden/test_case.h"

namespace intgrl::cli {
namespace {

struct TestArgs {
  std::vector<std::string> paths;
  int jobs = 1;
  double rtol = NAN;  // unset: 0 for printouts, 1e-12 for CSV
  double atol = 0.0;
  std::string junit;
  bool update = false;
  bool quiet = false;
};

// A case's NAME.args: the `intgrl run` options that change what a run
// computes, defined where `intgrl run` defines them (common_options.h); the
// output options (--csv, --json, --plot, ...) have no place in a test case,
// except --vars, the columns of a CSV --update writes.
struct RunArgs {
  CommonArgs common;  // its file is the case's listing, not an option
  ComputeArgs compute;
  std::vector<std::string> vars;
};

void AddRunOptions(CLI::App& app, RunArgs& a) {
  AddListingOptions(app, a.common);
  AddTier(app, a.common);
  AddComputeOptions(app, a.compute);
  app.add_option("--vars", a.vars)->allow_extra_args(false);
}

std::string Upper(std::string s) {
  for (char& c : s) c = static_cast<char>(std::toupper(static_cast<unsigned char>(c)));
  return s;
}

// Fills input.options from RunArgs; false with input.input_error set.
bool FillCaseOptions(const RunArgs& a, golden::CaseInput& input) {
  input.load = MakeLoadOptions(a.common);
  input.load.method = Upper(a.compute.method);
  input.run.tier = ParseTier(a.common.tier);
  if (std::string why = TierUnavailable(a.common); !why.empty()) {
    input.input_error = why;
    return false;
  }
  input.run.code_cache = !a.common.no_cache;
  input.run.limits = a.compute.limits;
  for (const std::string& s : a.compute.settings) {
    std::string name;
    double value = 0.0;
    if (!ParseSetting(s, name, value)) {
      input.input_error = input.test.args + ": --set wants NAME=VALUE with a number, not '" + s + "'";
      return false;
    }
    input.load.set[name] = value;
  }
  input.csv_vars = Names(a.vars);
  return true;
}

// The case's options: NAME.args, one line of `intgrl run` options.
golden::CaseInput ReadCaseInput(const golden::TestCase& test, const volatile std::sig_atomic_t* interrupted) {
  golden::CaseInput input;
  input.test = test;
  RunArgs run_args;
  if (!test.args.empty()) {
    std::ifstream in(test.args);
    std::ostringstream text;
    text << in.rdbuf();
    if (!in && !in.eof()) {
      input.input_error = "cannot read " + test.args;
      return input;
    }
    std::string line = text.str();
    for (char& c : line) {
      if (c == '\n' || c == '\r' || c == '\t') c = ' ';
    }
    CLI::App app{"the options of a test case"};
    app.set_help_flag();  // --help in NAME.args is a mistake like any other
    AddRunOptions(app, run_args);
    try {
      app.parse(line, false);
    } catch (const CLI::ParseError& e) {
      input.input_error = test.args + ": " + e.what();
      return input;
    }
  }
  if (FillCaseOptions(run_args, input)) input.run.limits.interrupted = interrupted;
  return input;
}

// A case not started because SIGINT came first.
golden::CaseResult NotRun(const golden::CaseInput& input) {
  golden::CaseResult r;
  r.name = input.test.name;
  r.outcome = golden::Outcome::Failed;
  r.summary = "not run: interrupted";
  return r;
}

// Runs the cases on `jobs` threads and hands each result to `report` in
// case order, as soon as it and every case before it are done. After a
// SIGINT the cases not started are not run (the running ones stop at their
// next step).
template <typename Report>
std::vector<golden::CaseResult> RunAll(const std::vector<golden::CaseInput>& inputs,
                                       const golden::CaseSettings& settings, int jobs,
                                       const volatile std::sig_atomic_t* interrupted, Report report) {
  std::vector<std::optional<golden::CaseResult>> results(inputs.size());
  std::mutex mutex;
  std::condition_variable done;
  std::size_t next = 0;
  auto work = [&] {
    for (;;) {
      std::size_t k;
      {
        std::lock_guard lock(mutex);
        if (next == inputs.size()) return;
        k = next++;
      }
      golden::CaseResult r = *interrupted ? NotRun(inputs[k]) : golden::RunCase(inputs[k], settings);
      std::lock_guard lock(mutex);
      results[k] = std::move(r);
      done.notify_all();
    }
  };
  std::vector<std::thread> threads;
  for (int t = 0; t < std::max(1, std::min<int>(jobs, static_cast<int>(inputs.size()))); ++t) threads.emplace_back(work);
  std::vector<golden::CaseResult> ordered;
  for (std::size_t k = 0; k < inputs.size(); ++k) {
    std::unique_lock lock(mutex);
    done.wait(lock, [&] { return results[k].has_value(); });
    ordered.push_back(*results[k]);
    lock.unlock();
    report(ordered.back());
  }
  for (std::thread& t : threads) t.join();
  return ordered;
}

void AddTestOptions(CLI::App* test, TestArgs& args) {
  test->add_option("paths", args.paths, "listings, or folders searched for .csmp, .dsl and .fst listings")
      ->required();
  test->add_option("-j,--jobs", args.jobs, "run this many cases at once")->check(AboveZero());
  test->add_option("--rtol", args.rtol,
                   "also accept a relative difference of R (default 0 for printouts, 1e-12 for CSV)")
      ->check(CLI::Number)
      ->check(ZeroOrAbove());
  test->add_option("--atol", args.atol, "also accept an absolute difference of A (default 0)")
      ->check(CLI::Number)
      ->check(ZeroOrAbove());
  test->add_option("--junit", args.junit, "write a JUnit XML report to this file");
  test->add_flag("--update", args.update,
                 "write or rewrite each expected file from the run (NAME.csv when there is none)");
  test->add_flag("--quiet", args.quiet, "report only the cases that fail, and the summary");
}

int RunTests(const TestArgs& args, const volatile std::sig_atomic_t* interrupted) {
  golden::CaseSearch search = golden::FindCases(args.paths, args.update);
  for (const std::string& path : search.unreadable) std::cerr << "intgrl test: cannot read " << path << "\n";
  if (!search.unreadable.empty()) return kExitNoInput;
  if (search.cases.empty()) {
    std::cerr << "intgrl test: no test cases (a listing with NAME.out, NAME.res or NAME.csv beside it) in";
    for (const std::string& p : args.paths) std::cerr << " " << p;
    std::cerr << (search.without_expected > 0 ? "; --update writes NAME.csv for each listing\n" : "\n");
    return kExitNoInput;
  }
  std::vector<golden::CaseInput> inputs;
  for (const golden::TestCase& c : search.cases) inputs.push_back(ReadCaseInput(c, interrupted));
  golden::CaseSettings settings;
  if (!std::isnan(args.rtol)) settings.tolerance.rtol = args.rtol;
  settings.tolerance.atol = args.atol;
  settings.update = args.update;
  std::vector<golden::CaseResult> results = RunAll(inputs, settings, args.jobs, interrupted, [&](const golden::CaseResult& r) {
    std::cout << golden::FormatCaseReport(r, args.quiet) << std::flush;
  });
  std::cout << golden::FormatSummary(results, search.without_expected);
  if (!args.junit.empty()) {
    std::ofstream junit(args.junit);
    junit << golden::FormatJUnit(results);
    junit.close();
    if (!junit) {
      std::cerr << "intgrl test: cannot write " << args.junit << "\n";
      return kExitIoError;
    }
  }
  if (*interrupted) return kExitInterrupted;
  return golden::ExitStatus(results);
}

class TestCommand : public Command {
 public:
  CLI::App* Register(CLI::App& app) override {
    CLI::App* test = app.add_subcommand(
        "test", "check listings against printouts (NAME.out), FST RES.DAT tables (NAME.res) or CSV files (NAME.csv) beside them");
    AddTestOptions(test, args_);
    return test;
  }
  int Execute() override { return RunTests(args_, InstallInterruptHandler()); }

 private:
  TestArgs args_;
};

}  // namespace

std::unique_ptr<Command> MakeTestCommand() { return std::make_unique<TestCommand>(); }

}  // namespace intgrl::cli
