// intgrl's public interface: load a listing, check it, run it.
//
// The CLI uses nothing else, and neither do the tests above the unit level.
// An Interpreter owns one session: its source files, its diagnostics and the
// compiled model. Nothing here prints or exits; diagnostics are rendered on
// request.
//
//   intgrl::Interpreter in(options);
//   if (!in.LoadFile("model.csmp")) { std::cerr << in.RenderDiagnostics(); }
//   intgrl::runtime::SeriesRecorder series;
//   in.Run(series);
#pragma once

#include <map>
#include <memory>
#include <string>

#include "lang/ast.h"
#include "lang/ast_util.h"
#include "lang/diagnostic.h"
#include "lang/sema.h"
#include "lang/source.h"
#include "runtime/run/debug_dump.h"
#include "runtime/output/output.h"
#include "runtime/compile/program.h"
#include "runtime/run/run.h"

namespace intgrl {

struct Options {
  lang::Dialect dialect = lang::Dialect::Auto;
  bool truncate_at_72 = false;                // ignore columns 73-80
  std::map<std::string, double> overrides;    // --set NAME=VALUE
  std::string method;                         // --method NAME
  bool ibm_float = false;                     // --ibm-float: S/360 short REALs (runtime/common/ibm_float.h)
  runtime::Tier tier = runtime::Tier::Auto;   // --tier: the evaluator (runtime/eval/jit.h)
  runtime::RunLimits limits;                  // --max-steps, --timeout, SIGINT
  // --nstar: `n*v` in PARAM lists, Stenstrom's increments (default) or repeats.
  lang::NStarReading nstar = lang::NStarReading::Increment;
};

class Interpreter {
 public:
  explicit Interpreter(Options options = {});
  ~Interpreter();
  Interpreter(const Interpreter&) = delete;
  Interpreter& operator=(const Interpreter&) = delete;

  // Parses, checks, sorts and compiles a listing. False if it has errors;
  // warnings alone do not fail. A file that cannot be read is an error with
  // no location.
  bool LoadFile(const std::string& path);
  bool LoadString(const std::string& name, const std::string& text);
  bool file_unreadable() const { return file_unreadable_; }

  // Runs every run of the loaded listing, handing output to `observer`.
  runtime::RunStatus Run(runtime::Observer& observer, runtime::RunStats* stats = nullptr);

  const lang::DiagnosticSink& diagnostics() const { return diags_; }
  std::string RenderDiagnostics() const;
  const lang::SourceManager& sources() const { return sources_; }

  // Valid after a successful load.
  const lang::Listing& listing() const { return *listing_; }
  const lang::CheckedModel& model() const { return *model_; }
  const runtime::Program& program() const { return *program_; }

  // The runs planned (family members included); 0 when CALL RERUN may add
  // runs, so the count is not known before they are made.
  int planned_runs() const;
  const std::vector<runtime::PlannedRun>& run_plan() const { return plan_; }

  // The statements of every phase in the order they run, one per line.
  std::string DumpSorted() const;

 private:
  bool Build(std::uint32_t file_id);
  void CheckOverrides();
  const lang::RenameItem* RenameOf(const std::string& name) const;

  Options options_;
  lang::SourceManager sources_;
  lang::DiagnosticSink diags_;
  lang::NameGenerator names_;
  std::unique_ptr<lang::Listing> listing_;
  std::unique_ptr<lang::CheckedModel> model_;
  std::unique_ptr<runtime::Program> program_;
  std::unique_ptr<runtime::DebugLayout> debug_;  // the model has CALL DEBUG
  std::vector<runtime::PlannedRun> plan_;
  bool file_unreadable_ = false;
};

}  // namespace intgrl
