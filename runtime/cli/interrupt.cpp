#include "runtime/cli/interrupt.h"

namespace intgrl::cli {
namespace {

// The program's one piece of global mutable state, and unavoidably so: a
// signal handler may only communicate through a volatile std::sig_atomic_t
// with static storage ([support.signal]).
volatile std::sig_atomic_t g_interrupted = 0;

extern "C" void OnInterrupt(int) {
  g_interrupted = 1;
  std::signal(SIGINT, SIG_DFL);
}

}  // namespace

volatile std::sig_atomic_t* InstallInterruptHandler() {
  std::signal(SIGINT, OnInterrupt);
  return &g_interrupted;
}

}  // namespace intgrl::cli
