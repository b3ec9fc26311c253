// The pipeline from a listing to its runs, with every stage's product in
// view: the engine behind the public intgrl::Model (intgrl/model.h), and
// what the unit tests look into.
//
// An Interpreter owns one session: its source files, its diagnostics, the
// compiled model and the checked specification of every run. Nothing here
// prints or exits; diagnostics are rendered on request.
//
//   intgrl::Interpreter in(options);
//   if (!in.LoadFile("model.csmp")) { std::cerr << in.RenderDiagnostics(); }
//   intgrl::runtime::SeriesRecorder series;
//   in.Run(series);
#pragma once

#include <map>
#include <memory>
#include <string>

#include "intgrl/model.h"
#include "lang/ast.h"
#include "lang/ast_util.h"
#include "lang/diagnostic.h"
#include "lang/fst/fst_setup.h"
#include "lang/sema.h"
#include "lang/source.h"
#include "runtime/compile/program.h"
#include "runtime/output/output.h"
#include "runtime/output/print_plot.h"
#include "runtime/plot/plot_writer.h"
#include "runtime/run/debug_dump.h"
#include "runtime/run/run.h"
#include "runtime/run/run_plan.h"
#include "runtime/run/run_specs.h"

namespace intgrl {

struct Options {
  lang::Dialect dialect = lang::Dialect::Auto;
  bool truncate_at_72 = false;                // ignore columns 73-80
  std::map<std::string, double> overrides;    // --set NAME=VALUE
  std::string method;                         // --method NAME
  bool ibm_float = false;                     // --ibm-float: S/360 short REALs (runtime/common/ibm_float.h)
  bool float32 = false;                       // --float32: IEEE single REALs, as FST on a PC
  runtime::Tier tier = runtime::Tier::Auto;   // --tier: the evaluator (runtime/eval/jit.h)
  bool code_cache = false;                    // the JIT's code cache (RunOptions::code_cache)
  runtime::RunLimits limits;                  // --max-steps, --timeout, SIGINT
  // --nstar: `n*v` in PARAM lists, Stenstrom's increments (default) or repeats.
  lang::NStarReading nstar = lang::NStarReading::Increment;
  // --werror: every warning found while loading is an error (nothing runs).
  bool werror = false;
  // Expressions compiled into the model as the variables ZZT001, ZZT002, ...
  // (lang/probe_parser.h): `intgrl trim`'s targets. Each is a source file of
  // its own, named `probe_source`, for its diagnostics.
  std::vector<std::string> probes;
  std::string probe_source = "--target";
};

// The Interpreter's options for a public load and run (intgrl/model.h).
Options ToInterpreterOptions(const LoadOptions& load, const RunOptions& run = {});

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
  const Options& options() const { return options_; }
  std::string RenderDiagnostics() const;
  const lang::SourceManager& sources() const { return sources_; }

  // Valid after a successful load.
  const lang::Listing& listing() const { return *listing_; }
  const lang::CheckedModel& model() const { return *model_; }
  const runtime::Program& program() const { return *program_; }
  // An FST listing's driver, start time, weather, ... (lang/fst/); null for
  // CSMP III and DSL/VS.
  const lang::fst::FstSetup* fst() const { return fst_.get(); }

  // The runs planned (family members included); 0 when CALL RERUN may add
  // runs, so the count is not known before they are made.
  int planned_runs() const;
  const std::vector<runtime::PlannedRun>& run_plan() const { return plan_; }

  // One checked specification per planned run, the options' overrides
  // applied (runtime/run/run_spec.h), and what the writers need of each
  // (index: RunInfo::spec_index).
  const std::vector<runtime::RunSpec>& run_specs() const { return specs_; }
  const std::vector<runtime::RunSpec>& card_specs() const { return card_specs_; }
  const std::vector<std::vector<runtime::OutputRequest>>& print_plots() const { return print_plots_; }
  const std::vector<std::vector<std::string>>& ranges() const { return ranges_; }
  const runtime::GraphsBySpec& graphs() const { return graphs_; }
  // The names on the listing's CONST, PARAM and INCON cards (every run's)
  // and the --set names that are not timer values, with their slots.
  const std::vector<runtime::OutputVariable>& parameters() const { return parameters_; }

  // The run request of this session's options (tier, limits, dialect).
  runtime::RunRequest MakeRequest() const;

  // Whether the listing got as far as a checked model: true after a load
  // that failed only in sorting (an algebraic loop), which `intgrl graph`
  // still draws.
  bool has_model() const { return model_ != nullptr; }
  // The variable names of Options::probes, in their order.
  const std::vector<std::string>& probe_names() const { return probe_names_; }

  // The statements of every phase in the order they run, one per line.
  std::string DumpSorted() const;

 private:
  bool Build(std::uint32_t file_id);
  void ParseListing(std::uint32_t file_id);
  void CheckMethodCards();
  void CheckOverrides();
  void FindHeldPerDelt();
  void ReadOutputSpecs();

  Options options_;
  lang::SourceManager sources_;
  lang::DiagnosticSink diags_;
  lang::NameGenerator names_;
  std::unique_ptr<lang::Listing> listing_;
  std::unique_ptr<lang::fst::FstSetup> fst_;  // an FST listing (lang/fst/)
  // A CSMP III or DSL/VS listing's FORTRAN WRITE and PRINT statements
  // (lang/fst/csmp_subprograms.h); an FST listing's are in fst_.
  std::vector<lang::fst::OutputStatement> csmp_writes_;
  std::unique_ptr<lang::CheckedModel> model_;
  std::unique_ptr<runtime::Program> program_;
  std::unique_ptr<runtime::DebugLayout> debug_;  // the model has CALL DEBUG
  std::vector<runtime::PlannedRun> plan_;
  std::vector<runtime::RunSpec> card_specs_;  // from the cards alone
  std::vector<runtime::RunSpec> specs_;       // with the options' overrides
  std::vector<std::vector<runtime::OutputRequest>> print_plots_;
  std::vector<std::vector<std::string>> ranges_;
  runtime::GraphsBySpec graphs_;
  std::vector<runtime::OutputVariable> parameters_;
  bool file_unreadable_ = false;
  lang::SourceSpan held_per_delt_;  // the first DYNAMIC statement DERIVATIVE reads (W1085)
  int held_count_ = 0;
  std::vector<std::string> probe_names_;
};

}  // namespace intgrl
