// SIGINT for the commands that run listings: the first SIGINT sets a flag
// that the run loop polls between steps (RunLimits::interrupted), so a run
// stops at a step boundary with its output complete; a second one kills the
// process as usual.
#pragma once

#include <csignal>

namespace intgrl::cli {

// Installs the handler and returns the flag it sets.
volatile std::sig_atomic_t* InstallInterruptHandler();

}  // namespace intgrl::cli
