// The JIT tier (jit.h): one LLVM module per program, a function per phase,
// the passes of LLVM's O1 pipeline (jit_pipeline.h), ORC's LLJIT for the host
// CPU.
//
// The target is set up so that no value changes against the interpreter:
// FP operation fusion is Strict (no multiply-add is formed, even where the
// CPU has FMA), no unsafe-math option is on, and the IR has no fast-math
// flags (jit_codegen.cpp).
//
// With JitOptions::code_cache the objects go through the code cache
// (jit_object_cache.h): the phases' module and each step's are looked up by
// the hash of their IR before LLVM does any work, and stored once compiled.
// The code calls the interpreter's C++ functions by name, each defined at
// its address in this process, so an object is the same in every process.
#include "runtime/eval/jit.h"

#include <chrono>
#include <cmath>
#include <cstdio>
#include <functional>
#include <mutex>
#include <system_error>
#include <thread>

#include <llvm/ExecutionEngine/Orc/CompileUtils.h>
#include <llvm/ExecutionEngine/Orc/ExecutionUtils.h>
#include <llvm/ExecutionEngine/Orc/JITTargetMachineBuilder.h>
#include <llvm/ExecutionEngine/Orc/LLJIT.h>
#include <llvm/ExecutionEngine/Orc/ThreadSafeModule.h>
#include <llvm/Support/TargetSelect.h>
#include <llvm/Target/TargetMachine.h>

#include "runtime/eval/jit_codegen.h"
#include "runtime/eval/jit_entry.h"
#include "runtime/eval/jit_object_cache.h"
#include "runtime/eval/jit_pipeline.h"
#include "runtime/methods/tableau.h"

namespace intgrl::runtime {

namespace {

struct Engine {
  std::unique_ptr<JitObjectCache> cache;  // before jit: the JIT's compiler holds it
  std::unique_ptr<llvm::orc::LLJIT> jit;
  llvm::orc::JITTargetMachineBuilder machine;
  // The phases' module defines DERIVATIVE, which a native step calls. Set
  // before the module is compiled, so that a step can be compiled meanwhile.
  bool has_derivative = false;
};

struct Phase {
  const char* symbol;
  const char* name;  // for messages
  const Code Program::*code;
  // Run once a run: interpreted unless JitOptions::once_a_run_phases.
  bool once_a_run;
};

// In the order of LlvmNativeCode::fns_.
constexpr Phase kPhaseTable[] = {
    {"intgrl_initial", "INITIAL", &Program::initial, true},
    {"intgrl_ic", "initial conditions", &Program::ic, true},
    {"intgrl_step_start", "DYNAMIC", &Program::step_start, false},
    {"intgrl_derivative", "DERIVATIVE", &Program::derivative, false},
    {"intgrl_terminal", "TERMINAL", &Program::terminal, true},
    {"intgrl_event_times", "event times", &Program::event_times, false},
};
constexpr int kDerivativePhase = 3;

// LLVM's target registry is the process's; it is filled once.
void InitializeLlvm() {
  static std::once_flag once;
  std::call_once(once, [] {
    llvm::InitializeNativeTarget();
    llvm::InitializeNativeTargetAsmPrinter();
  });
}

llvm::Expected<llvm::orc::JITTargetMachineBuilder> HostMachine() {
  auto machine = llvm::orc::JITTargetMachineBuilder::detectHost();
  if (!machine) return machine.takeError();
  llvm::TargetOptions& options = machine->getOptions();
  options.AllowFPOpFusion = llvm::FPOpFusion::Strict;
  options.UnsafeFPMath = false;
  options.NoInfsFPMath = false;
  options.NoNaNsFPMath = false;
  options.NoSignedZerosFPMath = false;
  machine->setCodeGenOptLevel(llvm::CodeGenOpt::Default);
  return machine;
}

std::string Message(llvm::Error error) { return llvm::toString(std::move(error)); }

// The module flag that asks for the optimizing passes (OptimizeModule) when the
// module is compiled: set after its cache key is taken, and only when the
// code cache does not hold its object.
constexpr const char* kOptimizeFlag = "intgrl.optimize";

void AskToOptimize(llvm::Module& module) { module.addModuleFlag(llvm::Module::Warning, kOptimizeFlag, 1); }

// The JIT's compiler: a target machine per module, made on the thread that
// compiles it, so that the phases' module and a native step compile on two
// threads at once (as ORC's ConcurrentIRCompiler), and used both for the
// module's optimizing passes, when it asks for them, and for its code: a
// target machine and its subtarget cost about 2.7 M instructions to make,
// a tenth of a step's compile. `cache` is asked first and told what was
// compiled.
class OptimizingCompiler : public llvm::orc::IRCompileLayer::IRCompiler {
 public:
  OptimizingCompiler(llvm::orc::JITTargetMachineBuilder machine, JitObjectCache* cache)
      : IRCompiler(llvm::orc::irManglingOptionsFromTargetOptions(machine.getOptions())),
        machine_(std::move(machine)),
        cache_(cache) {}

  llvm::Expected<std::unique_ptr<llvm::MemoryBuffer>> operator()(llvm::Module& module) override {
    llvm::orc::JITTargetMachineBuilder builder = machine_;  // a copy per call: two threads may be here
    auto target = builder.createTargetMachine();
    if (!target) return target.takeError();
    if (module.getModuleFlag(kOptimizeFlag) != nullptr) OptimizeModule(module, **target);
    return llvm::orc::SimpleCompiler(**target, cache_)(module);
  }

 private:
  const llvm::orc::JITTargetMachineBuilder machine_;
  JitObjectCache* cache_;
};

llvm::Expected<std::unique_ptr<llvm::orc::LLJIT>> MakeJit(const llvm::orc::JITTargetMachineBuilder& machine,
                                                         JitObjectCache* cache) {
  using Compiler = llvm::orc::IRCompileLayer::IRCompiler;
  auto jit = llvm::orc::LLJITBuilder()
      .setJITTargetMachineBuilder(machine)
      .setCompileFunctionCreator(
          [cache](llvm::orc::JITTargetMachineBuilder builder) -> llvm::Expected<std::unique_ptr<Compiler>> {
            return std::make_unique<OptimizingCompiler>(std::move(builder), cache);
          })
      .create();
  if (!jit) return jit;
  // A module that fails to link (a cached object LLVM refuses) fails its
  // lookup, which says why; the session need not print it as well.
  (*jit)->getExecutionSession().setErrorReporter([](llvm::Error error) { llvm::consumeError(std::move(error)); });
  return jit;
}

// Defines the C++ functions the code calls (ExternalSymbols) at their
// addresses here, and libm's for what the CPU has no instruction for.
llvm::Error DefineExternals(llvm::orc::LLJIT& jit, const Program& program) {
  llvm::orc::MangleAndInterner mangle(jit.getExecutionSession(), jit.getDataLayout());
  llvm::orc::SymbolMap symbols;
  for (const auto& [name, address] : ExternalSymbols(program)) {
    symbols[mangle(name)] = llvm::JITEvaluatedSymbol(
        llvm::pointerToJITTargetAddress(address), llvm::JITSymbolFlags::Exported | llvm::JITSymbolFlags::Callable);
  }
  if (auto error = jit.getMainJITDylib().define(llvm::orc::absoluteSymbols(std::move(symbols)))) return error;
  auto process = llvm::orc::DynamicLibrarySearchGenerator::GetForCurrentProcess(jit.getDataLayout().getGlobalPrefix());
  if (!process) return process.takeError();
  jit.getMainJITDylib().addGenerator(std::move(*process));
  return llvm::Error::success();
}

// The address of `symbol`, or an error.
llvm::Expected<std::uintptr_t> Address(llvm::orc::LLJIT& jit, const std::string& symbol) {
  auto found = jit.lookup(symbol);
  if (!found) return found.takeError();
  return static_cast<std::uintptr_t>(found->getAddress());
}

// What EmitAndLink did: the symbol's address (0 if there is none, `why`
// says why), whether the object came from the code cache, and whether the
// emitter made a module at all (when it refuses, the reason is its own).
struct LinkedModule {
  std::uintptr_t address = 0;
  bool cached = false;
  bool emitted = false;
  std::string why;
};

// A module of its own (a native step, a lane step): made by `emit`, which
// may refuse it; looked up in the code cache by its key; if not found, run
// through `pipeline` (kOptimizingPipeline or "none") and compiled; added to `jit`, and
// `symbol` looked up, which compiles it on this thread. A cached object
// LLVM cannot link is removed, from the JIT and from the cache, and the
// module made and compiled again.
LinkedModule EmitAndLink(llvm::orc::LLJIT& jit, JitObjectCache& cache, llvm::orc::JITTargetMachineBuilder& machine,
                         const char* module_name, const std::string& symbol, const std::string& kind,
                         const std::string& pipeline, const std::function<bool(llvm::Module&)>& emit) {
  LinkedModule out;
  for (bool read_cache : {true, false}) {
    auto context = std::make_unique<llvm::LLVMContext>();
    auto module = std::make_unique<llvm::Module>(module_name, *context);
    module->setDataLayout(jit.getDataLayout());
    module->setTargetTriple(jit.getTargetTriple().str());
    if (!emit(*module)) return out;
    out.emitted = true;
    const std::string key = CacheKey(*module, machine, kind, pipeline);
    module->setModuleIdentifier(key);
    out.cached = read_cache && cache.Find(key);
    if (!out.cached && pipeline == kOptimizingPipeline) AskToOptimize(*module);
    llvm::orc::ResourceTrackerSP tracker = jit.getMainJITDylib().createResourceTracker();
    llvm::Error error = jit.addIRModule(tracker, llvm::orc::ThreadSafeModule(std::move(module), std::move(context)));
    if (!error) {
      auto address = Address(jit, symbol);
      if (address) {
        out.address = *address;
        return out;
      }
      error = address.takeError();
    }
    out.why = Message(std::move(error));
    llvm::consumeError(tracker->remove());
    if (!out.cached) break;
    cache.Remove(key);
  }
  return out;
}

// Compiles `native`'s step of `step` (if any) on a thread of its own; an
// empty thread if there is none, or if no thread could be started (the
// step is then compiled at its first use, as without JitOptions::step).
std::thread StartStepCompile(NativeCode& native, const Tableau* step) {
  if (step == nullptr) return {};
  try {
    return std::thread([&native, step] { native.StepFor(*step, nullptr); });
  } catch (const std::system_error&) {
    return {};
  }
}

constexpr int kPhases = sizeof kPhaseTable / sizeof kPhaseTable[0];

// NativeCode's implementation: the native functions and the LLVM JIT that
// owns them.
class LlvmNativeCode final : public NativeCode {
 public:
  static std::unique_ptr<LlvmNativeCode> Compile(const Program& program, const JitOptions& options,
                                                 bool read_cache);
  NativeFn For(const Code& code) const override;
  NativeStepFn StepFor(const Tableau& tableau, const double* slots) override;
  NativeFn StepDerivative(const Tableau& tableau) override;
  const LaneStep& LaneStepFor(const Tableau& tableau, int width) override;
  int native_phases() const override;
  std::vector<std::string> native_steps() const override;

 private:
  LlvmNativeCode() = default;
  // A native step and the DERIVATIVE it calls.
  struct StepEntry {
    const Tableau* tableau;
    NativeStepFn step;
    NativeFn derivative;
  };
  StepEntry CompileStep(const Tableau& tableau, const double* slots);
  std::pair<std::string, NativeFn> CompileRunDerivative(const std::string& method, const double* slots);
  LaneStep CompileLaneStep(const Tableau& tableau, int width);
  const Program* program_ = nullptr;
  JitOptions options_;  // the phases' options, which a run's DERIVATIVE is made with too
  std::array<NativeFn, kPhases> fns_{};
  std::vector<StepEntry> steps_;
  struct LaneEntry {
    const Tableau* tableau;
    std::unique_ptr<LaneStep> step;
  };
  std::vector<LaneEntry> lane_steps_;
  std::mutex steps_mutex_;  // steps_ and lane_steps_: a sweep's threads share one NativeCode
  std::unique_ptr<Engine> engine_;
};

NativeFn LlvmNativeCode::For(const Code& code) const {
  for (int p = 0; p < kPhases; ++p) {
    if (&(program_->*kPhaseTable[p].code) == &code) return fns_[p];
  }
  return nullptr;
}

NativeStepFn LlvmNativeCode::StepFor(const Tableau& tableau, const double* slots) {
  std::lock_guard lock(steps_mutex_);
  for (const StepEntry& e : steps_) {
    if (e.tableau == &tableau) return e.step;
  }
  auto start = std::chrono::steady_clock::now();
  steps_.push_back(CompileStep(tableau, slots));
  compile_seconds_ += std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  return steps_.back().step;
}

NativeFn LlvmNativeCode::StepDerivative(const Tableau& tableau) {
  std::lock_guard lock(steps_mutex_);
  for (const StepEntry& e : steps_) {
    if (e.tableau == &tableau) return e.step != nullptr ? e.derivative : nullptr;
  }
  return nullptr;
}

// The DERIVATIVE the step of `method` calls, made for the run constants'
// values in `slots` (jit_codegen.h's RunConstants), in a module of its own
// through the phases' passes; its symbol, or DERIVATIVE's if the program
// has no run constant, no values were given or the module could not be
// made. The values are in the IR, so the code cache keeps one object per
// set of values. The function is returned with its symbol, nullptr for
// DERIVATIVE's own.
std::pair<std::string, NativeFn> LlvmNativeCode::CompileRunDerivative(const std::string& method,
                                                                      const double* slots) {
  const std::string any_run = kPhaseTable[kDerivativePhase].symbol;
  const std::pair<std::string, NativeFn> generic(any_run, nullptr);
  if (slots == nullptr) return generic;
  RunConstants run;
  run.fallback = any_run;
  // A value not finite stays a load: a comparison with a NaN raises the
  // invalid flag at run time, which LLVM's folding would not.
  for (std::uint32_t s : RunConstantSlots(*program_)) {
    if (std::isfinite(slots[s])) run.values.emplace_back(s, slots[s]);
  }
  if (run.values.empty()) return generic;
  const std::string symbol = any_run + "_run_" + method;
  const std::vector<bool> fixed_constants = FixedConstantSlots(*program_);
  std::string why;
  auto emit = [&](llvm::Module& module) {
    return EmitPhaseForRun(module, symbol, program_->derivative, *program_, fixed_constants, options_, run, why);
  };
  const LinkedModule linked = EmitAndLink(*engine_->jit, *engine_->cache, engine_->machine, "intgrl_derivative_run",
                                          symbol, "derivative-run-" + method, kOptimizingPipeline, emit);
  if (!linked.emitted || linked.address == 0) {
    fallbacks_.push_back("DERIVATIVE for this run's values: " + (linked.emitted ? linked.why : why));
    return generic;
  }
  (linked.cached ? objects_loaded_ : objects_compiled_) += 1;
  if (step_made_for_.empty()) {
    for (const auto& [slot, value] : run.values) {
      char text[32];
      std::snprintf(text, sizeof text, "%.17g", value);  // a FIXED value: 10, not 10.000
      step_made_for_ += (step_made_for_.empty() ? "" : ", ") + program_->slot_name(slot) + " = " + text;
    }
  }
  return {symbol, reinterpret_cast<NativeFn>(linked.address)};
}

// A step is compiled when a run first asks for it, in a module of its own
// that calls the DERIVATIVE already in the JIT (or one made for the run's
// values): a program is mostly run with one method, and the straight-line
// step code of all six would cost several times the phases' compile time.
LlvmNativeCode::StepEntry LlvmNativeCode::CompileStep(const Tableau& tableau, const double* slots) {
  if (engine_ == nullptr || !engine_->has_derivative) return {&tableau, nullptr, nullptr};
  const std::string method(tableau.name);
  const std::string symbol = "intgrl_step_" + method;
  const std::pair<std::string, NativeFn> run_derivative = CompileRunDerivative(method, slots);
  const std::string& callee = run_derivative.first;
  // No IR pipeline: the emitter writes SSA values with no memory traffic
  // but the slots', which is what the pipeline would make of it, and it
  // costs more than a quarter of the step's compile time. A large
  // model's loops over the states are vectors already (jit_step.cpp).
  auto emit = [&](llvm::Module& module) {
    llvm::LLVMContext& context = module.getContext();
    auto* derivative_type = llvm::FunctionType::get(
        llvm::Type::getInt64Ty(context), {llvm::Type::getDoublePtrTy(context), llvm::Type::getInt8PtrTy(context)},
        false);
    auto* derivative = llvm::Function::Create(derivative_type, llvm::Function::ExternalLinkage, callee, module);
    return EmitRungeKuttaStep(module, symbol, tableau, *program_, derivative);
  };
  const LinkedModule linked = EmitAndLink(*engine_->jit, *engine_->cache, engine_->machine, "intgrl_step", symbol,
                                          "step-" + method, "none", emit);
  if (!linked.emitted) return {&tableau, nullptr, nullptr};
  if (linked.address == 0) {
    fallbacks_.push_back("step of METHOD " + method + ": " + linked.why);
    return {&tableau, nullptr, nullptr};
  }
  (linked.cached ? objects_loaded_ : objects_compiled_) += 1;
  return {&tableau, reinterpret_cast<NativeStepFn>(linked.address), run_derivative.second};
}

const LaneStep& LlvmNativeCode::LaneStepFor(const Tableau& tableau, int width) {
  std::lock_guard lock(steps_mutex_);
  for (const LaneEntry& e : lane_steps_) {
    if (e.tableau == &tableau && e.step->width == width) return *e.step;
  }
  auto start = std::chrono::steady_clock::now();
  auto step = std::make_unique<LaneStep>(CompileLaneStep(tableau, width));
  compile_seconds_ += std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  lane_steps_.push_back(LaneEntry{&tableau, std::move(step)});
  return *lane_steps_.back().step;
}

// The lane step's module holds its own DERIVATIVE over vectors (it calls
// nothing of the phases' module) and goes through the optimizing passes: the masks of IF
// branches are simplified there (lane_codegen.cpp).
LaneStep LlvmNativeCode::CompileLaneStep(const Tableau& tableau, int width) {
  LaneStep step;
  step.width = width;
  if (engine_ == nullptr) {
    step.why_not = "the JIT is not available";
    return step;
  }
  const std::string method(tableau.name);
  const std::string symbol = "intgrl_lanes_" + method + "_" + std::to_string(width);
  LaneLayout layout;
  auto emit = [&](llvm::Module& module) {
    layout = LaneLayout{};
    return EmitLaneStep(module, symbol, tableau, *program_, width, layout, step.why_not);
  };
  const LinkedModule linked = EmitAndLink(*engine_->jit, *engine_->cache, engine_->machine, "intgrl_lanes", symbol,
                                          "lanes-" + method, kOptimizingPipeline, emit);
  if (!linked.emitted) return step;
  if (linked.address == 0) {
    step.why_not = linked.why;
    return step;
  }
  (linked.cached ? objects_loaded_ : objects_compiled_) += 1;
  step.fn = reinterpret_cast<LaneStepFn>(linked.address);
  step.slots = std::move(layout.slots);
  step.varying = std::move(layout.varying);
  step.written = std::move(layout.written);
  if (layout.keep) {
    // In the module just linked: found, or the lanes make their breakpoint
    // evaluations alone.
    auto keep = Address(*engine_->jit, symbol + "_keep");
    if (keep) {
      step.keep = reinterpret_cast<LaneKeepFn>(*keep);
      step.keep_written = std::move(layout.keep_written);
    } else {
      llvm::consumeError(keep.takeError());
    }
  }
  return step;
}

std::vector<std::string> LlvmNativeCode::native_steps() const {
  std::vector<std::string> names;
  for (const StepEntry& e : steps_) {
    if (e.step != nullptr) names.emplace_back(e.tableau->name);
  }
  return names;
}

int LlvmNativeCode::native_phases() const {
  int n = 0;
  for (NativeFn f : fns_) n += f != nullptr ? 1 : 0;
  return n;
}

// `read_cache` false: a cached object of these phases failed to link, so
// they are compiled (and the entry stored again).
//
// With JitOptions::step the method's native step is compiled on a second
// thread while this one compiles the phases: the two modules take about as
// long each (Appendix B: 48 M instructions each under callgrind), and the
// step's module only needs DERIVATIVE's symbol, which the phases' module
// defines as soon as it is added; ORC links the step once DERIVATIVE is
// compiled.
std::unique_ptr<LlvmNativeCode> LlvmNativeCode::Compile(const Program& program, const JitOptions& options,
                                                        bool read_cache) {
  auto start = std::chrono::steady_clock::now();
  std::unique_ptr<LlvmNativeCode> native(new LlvmNativeCode);
  native->program_ = &program;
  native->options_ = options;
  native->options_.on_cache_lookup = nullptr;  // the compile's caller's, called during it only
  auto fail = [&](std::string why) {
    native->fns_ = {};
    native->fallbacks_.push_back("every phase: " + why);
    native->compile_seconds_ = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
    return std::move(native);
  };
  InitializeLlvm();
  auto machine = HostMachine();
  if (!machine) return fail(Message(machine.takeError()));
  auto cache = std::make_unique<JitObjectCache>(options.code_cache ? CodeCache::FromEnvironment() : std::nullopt);
  native->cache_directory_ = cache->directory();
  auto jit = MakeJit(*machine, cache.get());
  if (!jit) return fail(Message(jit.takeError()));
  if (auto error = DefineExternals(**jit, program)) return fail(Message(std::move(error)));

  auto context = std::make_unique<llvm::LLVMContext>();
  auto module = std::make_unique<llvm::Module>("intgrl", *context);
  module->setDataLayout((*jit)->getDataLayout());
  module->setTargetTriple((*jit)->getTargetTriple().str());
  bool emitted[kPhases] = {};
  const std::vector<bool> fixed_constants = FixedConstantSlots(program);
  for (int p = 0; p < kPhases; ++p) {
    if (kPhaseTable[p].once_a_run && !options.once_a_run_phases) continue;
    std::string why;
    emitted[p] = EmitPhase(*module, kPhaseTable[p].symbol, program.*kPhaseTable[p].code, program, fixed_constants,
                           options, why);
    if (!emitted[p]) native->fallbacks_.push_back(std::string(kPhaseTable[p].name) + ": " + why);
  }
  const std::string key = CacheKey(*module, *machine, "phases", kOptimizingPipeline);
  module->setModuleIdentifier(key);
  const bool cached = read_cache && cache->Find(key);
  if (options.on_cache_lookup) options.on_cache_lookup(cached);
  if (!cached) AskToOptimize(*module);
  if (auto error = (*jit)->addIRModule(llvm::orc::ThreadSafeModule(std::move(module), std::move(context)))) {
    if (!cached) return fail(Message(std::move(error)));
    llvm::consumeError(std::move(error));
    cache->Remove(key);
    return Compile(program, options, false);
  }
  llvm::orc::LLJIT& engine_jit = **jit;
  native->engine_ = std::make_unique<Engine>(Engine{std::move(cache), std::move(*jit), std::move(*machine),
                                                    emitted[kDerivativePhase]});
  // A program with run constants has its step made after INITIAL, at its
  // first use, for the run's values (CompileRunDerivative).
  std::thread step_compile = StartStepCompile(*native, RunConstantSlots(program).empty() ? options.step : nullptr);
  llvm::Error error = llvm::Error::success();
  for (int p = 0; p < kPhases && !error; ++p) {
    if (!emitted[p]) continue;
    auto address = Address(engine_jit, kPhaseTable[p].symbol);
    if (address) native->fns_[p] = reinterpret_cast<NativeFn>(*address);
    else error = address.takeError();
  }
  if (step_compile.joinable()) step_compile.join();
  if (error) {
    if (!cached) return fail(Message(std::move(error)));
    // The cached object did not link: compile the phases (and the step,
    // which waited for them) again, in a JIT of their own.
    llvm::consumeError(std::move(error));
    native->engine_->cache->Remove(key);
    return Compile(program, options, false);
  }
  (cached ? native->objects_loaded_ : native->objects_compiled_) += 1;
  native->compile_seconds_ = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  return native;
}

}  // namespace

}  // namespace intgrl::runtime

extern "C" intgrl::runtime::NativeCode* intgrl_jit_compile_v5(const intgrl::runtime::Program& program,
                                                             const intgrl::runtime::JitOptions& options) {
  return intgrl::runtime::LlvmNativeCode::Compile(program, options, true).release();
}
