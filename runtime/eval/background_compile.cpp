#include "runtime/eval/background_compile.h"

#include <system_error>

namespace intgrl::runtime {

BackgroundCompile::BackgroundCompile(const Program& program, JitOptions options, const Tableau* step) {
  try {
    // `options` is copied, not moved: the catch below still needs it.
    thread_ = std::thread([this, &program, options, step] { Compile(program, options, step); });
  } catch (const std::system_error&) {
    Compile(program, options, step);  // no second thread: the run waits for LLVM once
  }
}

BackgroundCompile::~BackgroundCompile() { Wait(); }

void BackgroundCompile::Compile(const Program& program, const JitOptions& options, const Tableau* step) {
  std::unique_ptr<NativeCode> native = NativeCode::Compile(program, options);
  // The step is compiled at its first use otherwise, on the run's thread.
  if (step != nullptr) native->StepFor(*step);
  result_ = std::move(native);
  ready_.store(true, std::memory_order_release);
}

void BackgroundCompile::Wait() {
  if (thread_.joinable()) thread_.join();
}

std::unique_ptr<NativeCode> BackgroundCompile::Take() {
  Wait();
  return std::move(result_);
}

}  // namespace intgrl::runtime
