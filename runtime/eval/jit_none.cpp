// The JIT tier in a build without LLVM (INTGRL_JIT=OFF): nothing is
// compiled, every phase is interpreted.
#include "runtime/eval/jit.h"

namespace intgrl::runtime {

struct NativeCode::Engine {};

NativeCode::~NativeCode() = default;

NativeFn NativeCode::For(const Code&) const { return nullptr; }

NativeStepFn NativeCode::StepFor(const Tableau&) { return nullptr; }

const LaneStep& NativeCode::LaneStepFor(const Tableau&, int width) {
  std::lock_guard lock(steps_mutex_);
  if (lane_steps_.empty()) {
    auto step = std::make_unique<LaneStep>();
    step->width = width;
    step->why_not = "this build has no JIT (INTGRL_JIT=OFF)";
    lane_steps_.push_back(LaneEntry{nullptr, std::move(step)});
  }
  return *lane_steps_.front().step;
}

int NativeCode::native_phases() const { return 0; }

std::vector<std::string> NativeCode::native_steps() const { return {}; }

std::unique_ptr<NativeCode> NativeCode::Compile(const Program& program, const JitOptions&) {
  std::unique_ptr<NativeCode> native(new NativeCode);
  native->program_ = &program;
  native->fallbacks_.push_back("every phase: this build has no JIT (INTGRL_JIT=OFF)");
  return native;
}

bool JitAvailable() { return false; }

}  // namespace intgrl::runtime
