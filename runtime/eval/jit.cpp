// The JIT tier (jit.h): one LLVM module per program, a function per phase,
// LLVM's O1 pipeline, ORC's LLJIT for the host CPU.
//
// The target is set up so that no value changes against the interpreter:
// FP operation fusion is Strict (no multiply-add is formed, even where the
// CPU has FMA), no unsafe-math option is on, and the IR has no fast-math
// flags (jit_codegen.cpp).
#include "runtime/eval/jit.h"

#include <chrono>
#include <mutex>

#include <llvm/ExecutionEngine/Orc/ExecutionUtils.h>
#include <llvm/ExecutionEngine/Orc/JITTargetMachineBuilder.h>
#include <llvm/ExecutionEngine/Orc/LLJIT.h>
#include <llvm/ExecutionEngine/Orc/ThreadSafeModule.h>
#include <llvm/Passes/PassBuilder.h>
#include <llvm/Support/TargetSelect.h>
#include <llvm/Target/TargetMachine.h>

#include "runtime/eval/jit_codegen.h"
#include "runtime/methods/tableau.h"

namespace intgrl::runtime {

struct NativeCode::Engine {
  std::unique_ptr<llvm::orc::LLJIT> jit;
  std::unique_ptr<llvm::TargetMachine> target;  // for the optimizer of later modules
};

namespace {

struct Phase {
  const char* symbol;
  const char* name;  // for messages
  const Code Program::*code;
};

// In the order of NativeCode::fns_.
constexpr Phase kPhaseTable[] = {
    {"intgrl_initial", "INITIAL", &Program::initial},
    {"intgrl_ic", "initial conditions", &Program::ic},
    {"intgrl_step_start", "DYNAMIC", &Program::step_start},
    {"intgrl_derivative", "DERIVATIVE", &Program::derivative},
    {"intgrl_terminal", "TERMINAL", &Program::terminal},
    {"intgrl_event_times", "event times", &Program::event_times},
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

// LLVM's O1 pipeline, for the host's cost model. It does what this code
// needs (promotion to registers, store-to-load forwarding, dead stores,
// branch folding); O2 took half as long again to compile Appendix B (26 ms
// against 17 ms of CPU) and made no faster code (docs/performance.md).
void OptimizeModule(llvm::Module& module, llvm::TargetMachine& machine) {
  llvm::LoopAnalysisManager loops;
  llvm::FunctionAnalysisManager functions;
  llvm::CGSCCAnalysisManager sccs;
  llvm::ModuleAnalysisManager modules;
  llvm::PassBuilder builder(&machine);
  builder.registerModuleAnalyses(modules);
  builder.registerCGSCCAnalyses(sccs);
  builder.registerFunctionAnalyses(functions);
  builder.registerLoopAnalyses(loops);
  builder.crossRegisterProxies(loops, functions, sccs, modules);
  builder.buildPerModuleDefaultPipeline(llvm::OptimizationLevel::O1).run(module, modules);
}

std::string Message(llvm::Error error) { return llvm::toString(std::move(error)); }

}  // namespace

NativeCode::~NativeCode() = default;

NativeFn NativeCode::For(const Code& code) const {
  for (int p = 0; p < kPhases; ++p) {
    if (&(program_->*kPhaseTable[p].code) == &code) return fns_[p];
  }
  return nullptr;
}

NativeStepFn NativeCode::StepFor(const Tableau& tableau) {
  for (const auto& [t, fn] : steps_) {
    if (t == &tableau) return fn;
  }
  auto start = std::chrono::steady_clock::now();
  NativeStepFn fn = CompileStep(tableau);
  steps_.emplace_back(&tableau, fn);
  compile_seconds_ += std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  return fn;
}

// A step is compiled when a run first asks for it, in a module of its own
// that calls the DERIVATIVE already in the JIT: a program is mostly run
// with one method, and the straight-line step code of all six would cost
// several times the phases' compile time.
NativeStepFn NativeCode::CompileStep(const Tableau& tableau) {
  if (engine_ == nullptr || fns_[kDerivativePhase] == nullptr) return nullptr;
  auto context = std::make_unique<llvm::LLVMContext>();
  auto module = std::make_unique<llvm::Module>("intgrl_step", *context);
  module->setDataLayout(engine_->jit->getDataLayout());
  module->setTargetTriple(engine_->jit->getTargetTriple().str());
  auto* derivative_type = llvm::FunctionType::get(
      llvm::Type::getInt64Ty(*context),
      {llvm::Type::getDoublePtrTy(*context), llvm::Type::getInt8PtrTy(*context)}, false);
  auto* derivative = llvm::Function::Create(derivative_type, llvm::Function::ExternalLinkage,
                                            kPhaseTable[kDerivativePhase].symbol, *module);
  const std::string symbol = "intgrl_step_" + std::string(tableau.name);
  if (!EmitRungeKuttaStep(*module, symbol, tableau, *program_, derivative)) return nullptr;
  // No IR pipeline: the emitter writes SSA values with no memory traffic
  // but the slots', which is what the pipeline would make of it, and it
  // costs more than a quarter of the step's compile time.
  if (auto error = engine_->jit->addIRModule(llvm::orc::ThreadSafeModule(std::move(module), std::move(context)))) {
    fallbacks_.push_back("step of METHOD " + std::string(tableau.name) + ": " + Message(std::move(error)));
    return nullptr;
  }
  auto address = engine_->jit->lookup(symbol);
  if (!address) {
    fallbacks_.push_back("step of METHOD " + std::string(tableau.name) + ": " + Message(address.takeError()));
    return nullptr;
  }
  return reinterpret_cast<NativeStepFn>(static_cast<std::uintptr_t>(address->getAddress()));
}

std::vector<std::string> NativeCode::native_steps() const {
  std::vector<std::string> names;
  for (const auto& [tableau, fn] : steps_) {
    if (fn != nullptr) names.emplace_back(tableau->name);
  }
  return names;
}

int NativeCode::native_phases() const {
  int n = 0;
  for (NativeFn f : fns_) n += f != nullptr ? 1 : 0;
  return n;
}

std::unique_ptr<NativeCode> NativeCode::Compile(const Program& program, const JitOptions& options) {
  auto start = std::chrono::steady_clock::now();
  std::unique_ptr<NativeCode> native(new NativeCode);
  native->program_ = &program;
  auto fail = [&](std::string why) {
    native->fns_ = {};
    native->fallbacks_.push_back("every phase: " + why);
    native->compile_seconds_ = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
    return std::move(native);
  };
  InitializeLlvm();
  auto machine = HostMachine();
  if (!machine) return fail(Message(machine.takeError()));
  auto target = machine->createTargetMachine();
  if (!target) return fail(Message(target.takeError()));
  auto jit = llvm::orc::LLJITBuilder().setJITTargetMachineBuilder(*machine).create();
  if (!jit) return fail(Message(jit.takeError()));
  // Code generation may call libm for what the CPU has no instruction for.
  auto process = llvm::orc::DynamicLibrarySearchGenerator::GetForCurrentProcess(
      (*jit)->getDataLayout().getGlobalPrefix());
  if (!process) return fail(Message(process.takeError()));
  (*jit)->getMainJITDylib().addGenerator(std::move(*process));

  auto context = std::make_unique<llvm::LLVMContext>();
  auto module = std::make_unique<llvm::Module>("intgrl", *context);
  module->setDataLayout((*jit)->getDataLayout());
  module->setTargetTriple((*jit)->getTargetTriple().str());
  bool emitted[kPhases] = {};
  for (int p = 0; p < kPhases; ++p) {
    std::string why;
    emitted[p] = EmitPhase(*module, kPhaseTable[p].symbol, program.*kPhaseTable[p].code, program, options, why);
    if (!emitted[p]) native->fallbacks_.push_back(std::string(kPhaseTable[p].name) + ": " + why);
  }
  OptimizeModule(*module, **target);
  if (auto error = (*jit)->addIRModule(llvm::orc::ThreadSafeModule(std::move(module), std::move(context)))) {
    return fail(Message(std::move(error)));
  }
  for (int p = 0; p < kPhases; ++p) {
    if (!emitted[p]) continue;
    auto symbol = (*jit)->lookup(kPhaseTable[p].symbol);
    if (!symbol) return fail(Message(symbol.takeError()));
    native->fns_[p] = reinterpret_cast<NativeFn>(static_cast<std::uintptr_t>(symbol->getAddress()));
  }
  native->engine_ = std::make_unique<Engine>(Engine{std::move(*jit), std::move(*target)});
  native->compile_seconds_ = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  return native;
}

bool JitAvailable() { return true; }

}  // namespace intgrl::runtime
