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

void BackgroundCompile::Compile(const Program& program, JitOptions options, const Tableau* step) {
  options.on_cache_lookup = [this](bool found) { TellLookup(found); };
  // The step is compiled at its first use otherwise, on the run's thread;
  // given here, it compiles beside the phases on a thread of its own.
  options.step = step;
  std::unique_ptr<NativeCode> native = NativeCode::Compile(program, options);
  // A compile that failed before its lookup has found nothing.
  TellLookup(false);
  result_ = std::move(native);
  ready_.store(true, std::memory_order_release);
}

void BackgroundCompile::TellLookup(bool found) {
  {
    std::lock_guard lock(lookup_mutex_);
    if (looked_up_) return;
    looked_up_ = true;
    found_ = found;
  }
  lookup_done_.notify_all();
}

bool BackgroundCompile::FoundInCache() {
  std::unique_lock lock(lookup_mutex_);
  lookup_done_.wait(lock, [this] { return looked_up_; });
  return found_;
}

void BackgroundCompile::Wait() {
  if (thread_.joinable()) thread_.join();
}

std::unique_ptr<NativeCode> BackgroundCompile::Take() {
  Wait();
  return std::move(result_);
}

}  // namespace intgrl::runtime
