// The public Model (intgrl/model.h) over the Interpreter's pipeline.
//
// A Model owns one loaded Interpreter and never changes it: a Run makes a
// copy of the run specifications when it has overrides, and all per-run
// state (slots, integrator, JIT code, diagnostics) lives in that Run's call.
#include "intgrl/model.h"

#include "runtime/api/check_overrides.h"
#include "runtime/api/interpreter.h"
#include "runtime/api/model_impl.h"
#include "runtime/api/public_diagnostics.h"
#include "runtime/compile/report.h"
#include "runtime/methods/method_names.h"
#include "runtime/methods/method_table.h"

namespace intgrl {
namespace {

lang::Dialect InternalDialect(Dialect d) {
  switch (d) {
    case Dialect::Auto: return lang::Dialect::Auto;
    case Dialect::Csmp3: return lang::Dialect::Csmp3;
    case Dialect::DslVs: return lang::Dialect::DslVs;
    case Dialect::Fst: return lang::Dialect::Fst;
  }
  return lang::Dialect::Auto;
}

runtime::Tier InternalTier(Tier t) {
  switch (t) {
    case Tier::Auto: return runtime::Tier::Auto;
    case Tier::Jit: return runtime::Tier::Jit;
    case Tier::Interp: return runtime::Tier::Interp;
  }
  return runtime::Tier::Auto;
}

}  // namespace

Options ToInterpreterOptions(const LoadOptions& o, const RunOptions& run) {
  Options options;
  options.tier = InternalTier(run.tier);
  options.code_cache = run.code_cache;
  options.limits = run.limits;
  options.dialect = InternalDialect(o.dialect);
  options.truncate_at_72 = o.cols72;
  options.ibm_float = o.ibm_float;
  options.float32 = o.float32;
  options.nstar = o.nstar == NStar::Repeat ? lang::NStarReading::Repeat : lang::NStarReading::Increment;
  options.overrides = o.set;
  options.method = o.method;
  options.werror = o.werror;
  return options;
}

namespace {

LoadResult Finish(std::unique_ptr<Model::Impl> impl, bool loaded, std::string name) {
  LoadResult result;
  result.diagnostics = runtime::ToPublic(impl->in.diagnostics(), impl->in.sources());
  result.unreadable = impl->in.file_unreadable();
  if (!loaded) return result;
  impl->name = std::move(name);
  impl->diagnostics = result.diagnostics;
  impl->system_names = impl->in.program().system_names();
  result.model = std::make_shared<const Model>(std::move(impl));
  return result;
}

// The load's overrides with the run's on top; the run's --method wins.
runtime::RunOverrides Merged(const Options& load, const RunOptions& run) {
  runtime::RunOverrides o{load.overrides, load.method};
  for (const auto& [name, value] : run.set) o.values[name] = value;
  if (!run.method.empty()) o.method = run.method;
  return o;
}

bool HasRunOverrides(const RunOptions& o) { return !o.set.empty() || !o.method.empty(); }

}  // namespace

LoadResult LoadFile(const std::string& path, const LoadOptions& options) {
  auto impl = std::make_unique<Model::Impl>(ToInterpreterOptions(options));
  bool loaded = impl->in.LoadFile(path);
  return Finish(std::move(impl), loaded, path);
}

LoadResult LoadString(const std::string& name, const std::string& text, const LoadOptions& options) {
  auto impl = std::make_unique<Model::Impl>(ToInterpreterOptions(options));
  bool loaded = impl->in.LoadString(name, text);
  return Finish(std::move(impl), loaded, name);
}

bool JitAvailable() { return runtime::JitAvailable(); }
std::string JitUnavailableReason() { return runtime::JitUnavailableReason(); }

std::string MethodNames() { return runtime::KnownMethods(); }
std::string MethodNameProblem(const std::string& name) {
  if (name.empty() || !runtime::WhyNotRun(name).empty() || runtime::FindMethod(name) != nullptr) return "";
  return runtime::UnknownMethodMessage(name);
}

Model::Model(std::unique_ptr<Impl> impl) : impl_(std::move(impl)) {}
Model::~Model() = default;

const std::vector<Diagnostic>& Model::diagnostics() const { return impl_->diagnostics; }
bool Model::fst() const { return impl_->in.fst() != nullptr; }
const std::string& Model::name() const { return impl_->name; }

std::uint32_t Model::slot(const std::string& name) const {
  std::uint32_t s = impl_->in.program().find(name);
  return s < impl_->in.program().slot_count ? s : kNoSlot;
}

std::uint32_t Model::slot_count() const { return impl_->in.program().slot_count; }

std::vector<std::string> Model::variable_names() const {
  std::vector<std::string> names;
  const runtime::Program& program = impl_->in.program();
  for (std::uint32_t s = 0; s < program.slots.size(); ++s) {
    if (program.named(s)) names.push_back(program.slot_name(s));
  }
  return names;
}

const SystemNames& Model::system_names() const { return impl_->system_names; }

std::vector<std::pair<std::string, double>> Model::parameters() const {
  std::vector<std::pair<std::string, double>> out;
  const std::vector<runtime::RunSpec>& specs = impl_->in.run_specs();
  std::vector<double> slots(slot_count(), 0.0);
  if (!specs.empty()) {
    for (const runtime::SlotValue& v : specs.front().data) slots[v.slot] = v.value;
  }
  for (const OutputVariable& p : impl_->in.parameters()) out.emplace_back(p.name, slots[p.slot]);
  if (!specs.empty()) {
    const runtime::TimerValues& t = specs.front().plan.values;
    const SystemNames& n = impl_->system_names;
    // SystemNames order: TIME, DELT, DELMIN, DELMAX, FINTIM, PRDEL, OUTDEL, KEEP.
    out.emplace_back(n[4], t.fintim);
    out.emplace_back(n[1], t.delt);
    out.emplace_back(n[2], t.delmin);
    out.emplace_back(n[3], t.delmax);
    out.emplace_back(n[5], t.prdel);
    out.emplace_back(n[6], t.outdel);
  }
  return out;
}

const std::vector<OutputVariable>& Model::parameter_slots() const { return impl_->in.parameters(); }

int Model::planned_runs() const { return impl_->in.planned_runs(); }

std::vector<Diagnostic> Model::CheckOptions(const RunOptions& options) const {
  lang::DiagnosticSink sink;
  impl_->SpecsFor(options, sink);
  return runtime::ToPublic(sink, impl_->in.sources());
}

RunOutcome Model::Run(const RunOptions& options, Observer& observer) const {
  return impl_->Run(options, observer, nullptr, nullptr);
}

RunOutcome Model::Impl::Run(const RunOptions& options, Observer& observer,
                            std::shared_ptr<runtime::NativeCode> native, runtime::LaneHook* lanes) const {
  RunOutcome outcome;
  lang::DiagnosticSink sink;
  std::vector<runtime::RunSpec> own;
  const std::vector<runtime::RunSpec>* specs = SpecsFor(options, sink, own);
  if (specs == nullptr) {
    outcome.status = RunStatus::InputError;
    outcome.diagnostics = runtime::ToPublic(sink, in.sources());
    return outcome;
  }
  runtime::RunRequest request = in.MakeRequest();
  request.native = std::move(native);
  request.lanes = lanes;
  request.tier = InternalTier(options.tier);
  request.jit.code_cache = options.code_cache;
  request.limits = options.limits;
  request.keep_going = options.keep_going;
  outcome.status = runtime::RunSpecs(in.program(), *specs, request, observer, sink, &outcome.stats);
  outcome.diagnostics = runtime::ToPublic(sink, in.sources());
  return outcome;
}

std::string Model::DumpSorted() const { return impl_->in.DumpSorted(); }
std::string Model::TranslatorReport() const { return runtime::TranslatorReport(impl_->in.model()); }

Model::Impl::Impl(Options options) : in(std::move(options)) {}

void Model::Impl::SpecsFor(const RunOptions& options, lang::DiagnosticSink& sink) const {
  std::vector<runtime::RunSpec> own;
  SpecsFor(options, sink, own);
}

const std::vector<runtime::RunSpec>* Model::Impl::SpecsFor(const RunOptions& options, lang::DiagnosticSink& sink,
                                                          std::vector<runtime::RunSpec>& own) const {
  if (!HasRunOverrides(options)) return &in.run_specs();
  const runtime::RunOverrides merged = Merged(in.options(), options);
  runtime::CheckOverrides(merged.values, in.listing(), in.model(), sink);
  if (sink.has_errors()) return nullptr;
  own = runtime::FinishRunSpecs(in.card_specs(), merged, in.program(), sink);
  return sink.has_errors() ? nullptr : &own;
}

}  // namespace intgrl
