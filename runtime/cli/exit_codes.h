// The exit statuses of the intgrl command (sysexits.h style, as clox and
// Wren use):
//   0  success            64  usage error (bad command line)
//   65 the listing has errors (nothing was run, or a run could not start)
//   66 the listing cannot be read
//   69 --tier jit, and the JIT cannot be loaded (EX_UNAVAILABLE)
//   70 a run failed part-way (output written until then is kept)
//   74 an output file cannot be written
//   75 --max-steps or --max-evaluations stopped a run (EX_TEMPFAIL: try again with more)
//   124 --timeout stopped a run (as timeout(1) does)
//   130 SIGINT stopped a run (128 + SIGINT, the shell's convention)
// In the last four cases the output written so far is complete and flushed.
#pragma once

namespace intgrl::cli {

constexpr int kExitOk = 0;
constexpr int kExitUsage = 64;
constexpr int kExitDataError = 65;
constexpr int kExitNoInput = 66;
constexpr int kExitUnavailable = 69;
constexpr int kExitRuntime = 70;
constexpr int kExitIoError = 74;
constexpr int kExitStepLimit = 75;
constexpr int kExitTimeout = 124;
constexpr int kExitInterrupted = 130;

}  // namespace intgrl::cli
