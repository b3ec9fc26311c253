// Tier::Auto's compile on a second thread: the interpreter goes on while
// LLVM compiles the program's phases (and the native step of the run's
// method), and the model switches to the native code when it is ready
// (ModelState). Native and interpreted code give the same bits, so where
// the switch falls changes nothing in the results.
//
// Before it interprets, the model asks whether the code cache has the
// phases' object (FoundInCache): the answer comes before any compile, and
// a hit is loaded in milliseconds, so the model waits for it and runs
// native code from the start instead of interpreting meanwhile.
#pragma once

#include <atomic>
#include <condition_variable>
#include <memory>
#include <mutex>
#include <thread>

#include "runtime/eval/jit.h"

namespace intgrl::runtime {

class BackgroundCompile {
 public:
  // Starts compiling `program` (which must outlive this object) and, if
  // `step` is given, the native step of that fixed-step method. If no
  // thread can be started, compiles here and now instead.
  BackgroundCompile(const Program& program, JitOptions options, const Tableau* step);
  // Waits for the compile: LLVM's work cannot be abandoned half-way.
  ~BackgroundCompile();
  BackgroundCompile(const BackgroundCompile&) = delete;
  BackgroundCompile& operator=(const BackgroundCompile&) = delete;

  bool Ready() const { return ready_.load(std::memory_order_acquire); }
  // Blocks until the code cache has been asked for the phases' object
  // (at once when the cache is off): true if it had it.
  bool FoundInCache();
  // The compiled code, once Ready(); the thread is joined first.
  std::unique_ptr<NativeCode> Take();
  // Blocks until the compile is done (tests, and a caller that wants the
  // native code now).
  void Wait();

 private:
  void Compile(const Program& program, JitOptions options, const Tableau* step);
  // The first call says what the cache lookup found; later ones are ignored.
  void TellLookup(bool found);

  std::unique_ptr<NativeCode> result_;
  std::atomic<bool> ready_{false};
  std::mutex lookup_mutex_;
  std::condition_variable lookup_done_;
  bool looked_up_ = false;  // under lookup_mutex_
  bool found_ = false;      // under lookup_mutex_
  std::thread thread_;      // last: started once the members above exist
};

}  // namespace intgrl::runtime
