// Where NativeCode::Compile's native code comes from (jit.h): the JIT linked
// into the program (the tests, the benchmarks, the Python module link the
// JIT's objects), or the module intgrl_jit.so, loaded at the first compile
// (the intgrl executable: a run that never compiles never maps LLVM,
// docs/performance.md, "Start-up"); without either, code that interprets
// every phase and says why.
#include "runtime/eval/jit.h"

#include "runtime/common/module_loader.h"
#include "runtime/eval/jit_entry.h"

// Defined when the program links the JIT's objects itself.
#pragma weak intgrl_jit_compile_v5

namespace intgrl::runtime {
namespace {

// No native code: every phase interpreted, for `why`.
class InterpretedCode final : public NativeCode {
 public:
  explicit InterpretedCode(const std::string& why) : why_(why) { fallbacks_.push_back("every phase: " + why); }
  NativeFn For(const Code&) const override { return nullptr; }
  NativeStepFn StepFor(const Tableau&, const double*) override { return nullptr; }
  NativeFn StepDerivative(const Tableau&) override { return nullptr; }
  const LaneStep& LaneStepFor(const Tableau&, int width) override {
    std::lock_guard lock(mutex_);
    for (const auto& step : lane_steps_) {
      if (step->width == width) return *step;
    }
    auto step = std::make_unique<LaneStep>();
    step->width = width;
    step->why_not = why_;
    lane_steps_.push_back(std::move(step));
    return *lane_steps_.back();
  }
  int native_phases() const override { return 0; }
  std::vector<std::string> native_steps() const override { return {}; }

 private:
  std::string why_;
  std::mutex mutex_;  // lane_steps_: a sweep's threads share one NativeCode
  std::vector<std::unique_ptr<LaneStep>> lane_steps_;  // one per width asked for, none with a function
};

using CompileEntry = decltype(&intgrl_jit_compile_v5);

struct Jit {
  CompileEntry compile = nullptr;
  std::string error;  // compile == nullptr: why there is no JIT
};

Jit FindJit() {
  if (&intgrl_jit_compile_v5 != nullptr) return {&intgrl_jit_compile_v5, ""};
#ifdef INTGRL_JIT_MODULE
  ModuleSymbol entry = LoadModuleSymbol(kJitModuleFile, kJitModuleEntry);
  return {reinterpret_cast<CompileEntry>(entry.address), entry.error};
#else
  return {nullptr, "this build has no JIT (INTGRL_JIT=OFF)"};
#endif
}

// The JIT, found once per process: the module, once loaded, stays for the
// process's life (as LLVM linked in would), so the one handle to it is all
// the state there is; a function-local static is initialized once even
// when a sweep's threads compile together.
const Jit& TheJit() {
  static const Jit jit = FindJit();
  return jit;
}

}  // namespace

std::unique_ptr<NativeCode> NativeCode::Compile(const Program& program, const JitOptions& options) {
  const Jit& jit = TheJit();
  if (jit.compile == nullptr) return std::make_unique<InterpretedCode>(jit.error);
  return std::unique_ptr<NativeCode>(jit.compile(program, options));
}

bool JitAvailable() { return TheJit().compile != nullptr; }

const std::string& JitUnavailableReason() { return TheJit().error; }

}  // namespace intgrl::runtime
