// A loaded model: a listing parsed, checked, sorted and compiled once, with
// the checked specification of each of its runs; immutable, so one Model
// may be run any number of times, from any number of threads at once.
//
//   intgrl::LoadResult loaded = intgrl::LoadFile("examples/thesis/appendix_b_sine.csmp");
//   if (!loaded) { std::cerr << intgrl::RenderAll(loaded.diagnostics); return 65; }
//   intgrl::ResultsRecorder results;                       // results.h
//   intgrl::RunOutcome outcome = loaded.model->Run({.set = {{"G1", 500.0}}}, results);
//
// Each Run makes its own state (slots, integrator, observers' data) from the
// model; --set values, --method and timer values given to a Run apply to a
// copy of the run specifications, without compiling again. docs/api.md
// describes the whole interface.
#pragma once

#include <cstdint>
#include <map>
#include <memory>
#include <string>
#include <utility>
#include <vector>

#include "intgrl/diagnostic.h"
#include "intgrl/observer.h"
#include "intgrl/stats.h"
#include "intgrl/status.h"

namespace intgrl {

enum class Dialect {
  Auto,   // FST for a .fst file or FST-only cards; else DSL/VS if the deck has a
          // DERIVATIVE, CONTRL or SAVE card, CSMP III otherwise
  Csmp3,
  DslVs,
  Fst,    // Wageningen's FORTRAN Simulation Translator (docs/fst.md)
};

// `n*v` in a PARAM list: Stenstrom's increments (n more values, each v more
// than the last) or the S/360 reading (v, n times).
enum class NStar { Increment, Repeat };

// The evaluator: interpret, compile to native code with LLVM before the run,
// or (Auto) once a run turns out long.
enum class Tier { Auto, Jit, Interp };

struct LoadOptions {
  Dialect dialect = Dialect::Auto;
  bool cols72 = false;     // ignore card columns 73-80 (sequence numbers)
  bool ibm_float = false;  // S/360 short hexadecimal REALs (docs/ibm-float.md)
  bool float32 = false;    // IEEE single REALs, rounded after every operation (FST on a PC; docs/fst.md)
  NStar nstar = NStar::Increment;
  // Overrides checked with the listing and in force for every Run: --set
  // NAME=VALUE (CONST/PARAM/INCON, a name read but never set, or a timer
  // value) and --method NAME.
  std::map<std::string, double> set;
  std::string method;
  // Every warning about the listing is an error: the load fails (--werror).
  bool werror = false;
};

struct RunOptions {
  // More overrides, on top of the load's (the same rules; a name given in
  // both takes this value).
  std::map<std::string, double> set;
  std::string method;  // replaces the METHOD cards (and the load's --method)
  Tier tier = Tier::Auto;
  // The JIT loads the code it compiled for the same listing in an earlier
  // process from $XDG_CACHE_HOME/intgrl, and stores what it compiles there
  // (docs/performance.md, "The code cache"); false: it neither reads nor
  // writes it (--no-cache). INTGRL_NO_CACHE in the environment, or a
  // directory that cannot be written, turns it off too.
  bool code_cache = true;
  RunLimits limits;
  // A run that fails part-way is reported, its output so far kept, and the
  // runs after it still made; the outcome is then RuntimeError.
  bool keep_going = false;
};

struct RunOutcome {
  RunStatus status = RunStatus::Ok;
  RunStats stats;
  // What the runs reported: warnings, and the error that ended a run.
  std::vector<Diagnostic> diagnostics;
};

// A variable slot that no variable has.
inline constexpr std::uint32_t kNoSlot = UINT32_MAX;

class Model {
 public:
  struct Impl;
  explicit Model(std::unique_ptr<Impl> impl);
  ~Model();
  Model(const Model&) = delete;
  Model& operator=(const Model&) = delete;

  // The load's warnings and notes (a listing with errors makes no Model).
  const std::vector<Diagnostic>& diagnostics() const;
  const std::string& name() const;  // the file, or the name given to LoadString
  // An FST listing (docs/fst.md): its printed output is FST's RES.DAT table
  // (MakeResDatWriter, writers.h) instead of the PRINT table.
  bool fst() const;

  // Where each variable's value is in the slot array an Observer is given.
  std::uint32_t slot(const std::string& name) const;  // kNoSlot if the listing has none
  std::uint32_t slot_count() const;
  std::vector<std::string> variable_names() const;
  const SystemNames& system_names() const;  // TIME, DELT, ... as this listing calls them

  // The data values (CONST, PARAM, INCON; every run's names) as the first
  // run starts with them, then the first run's timer values, by the
  // listing's names.
  std::vector<std::pair<std::string, double>> parameters() const;
  // The slots of the data names and of the load's --set names (the JSON
  // writer reports their values at each run's first point).
  const std::vector<OutputVariable>& parameter_slots() const;

  // The runs planned (family members included); 0 when CALL RERUN may add
  // runs at run time.
  int planned_runs() const;

  // The problems `options` would stop a Run with before it starts (a --set
  // name the listing cannot take, an unknown METHOD, a timer that cannot be
  // planned), as Run would report them; empty if it can start.
  std::vector<Diagnostic> CheckOptions(const RunOptions& options) const;

  // Runs every run of the listing, handing each output point to `observer`.
  RunOutcome Run(const RunOptions& options, Observer& observer) const;

  // The statements of every phase in the order they run; the translator's
  // OUTPUT VARIABLE SEQUENCE report.
  std::string DumpSorted() const;
  std::string TranslatorReport() const;

  const Impl& impl() const { return *impl_; }

 private:
  std::unique_ptr<Impl> impl_;
};

struct LoadResult {
  std::shared_ptr<const Model> model;    // null if the listing has errors or cannot be read
  std::vector<Diagnostic> diagnostics;   // every message of the load, warnings included
  bool unreadable = false;               // the file could not be read
  explicit operator bool() const { return model != nullptr; }
};

LoadResult LoadFile(const std::string& path, const LoadOptions& options = {});
// Whether this process has the LLVM JIT tier: built (INTGRL_JIT) and linked
// in, or its module intgrl_jit.so loaded (the first call loads it); without
// it every tier interprets. JitUnavailableReason() says why not: "this build
// has no JIT (INTGRL_JIT=OFF)", or the paths the module was looked for at
// and the loader's answer for each.
bool JitAvailable();
std::string JitUnavailableReason();
// The METHOD names intgrl runs (docs/methods.md), the default (RKS) first:
// "RKS, RECT, TRAPZ, ...".
std::string MethodNames();

// "" when `name` is a METHOD intgrl knows (or CENTRL, which a load
// refuses with its reason); otherwise why not, with the nearest names:
// "RK4 is not an integration method intgrl knows; did you mean RKS, RK5 or
// RKSFX? (intgrl runs ...)".
std::string MethodNameProblem(const std::string& name);
LoadResult LoadString(const std::string& name, const std::string& text, const LoadOptions& options = {});

}  // namespace intgrl
