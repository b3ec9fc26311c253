// reference_run: the hand-written program that the whole-run benchmark
// times `intgrl run` against (tests/bench/run_all.sh, docs/performance.md).
//
// It runs the thesis's Appendix B model (sine input, RK5, DELT = 0.0001)
// through the hand-written reference simulation (tests/reference) to FINTIM
// with rows every PRDEL, and prints the rows, as
//   intgrl run examples/thesis/appendix_b_sine.csmp --set FINTIM=... --set PRDEL=...
// does with its PRINT table. Usage: reference_run [FINTIM [PRDEL]]
// (defaults 100 and 10: about six million derivative evaluations).
#include <cstdio>
#include <cstdlib>

#include "gimbal_reference.h"

int main(int argc, char** argv) {
  using namespace intgrl::reference;
  RunControl run = RunControl::AppendixB();
  run.fintim = argc > 1 ? std::atof(argv[1]) : 100.0;
  run.prdel = argc > 2 ? std::atof(argv[2]) : 10.0;
  std::vector<Sample> rows = SimulateAppendixB(GimbalParams{}, Input::kSine, Method::kRk5, run);
  for (const Sample& s : rows) {
    std::printf("%12.5f %14.6e %14.6e %14.6e %14.6e %14.6e\n", s.time, s.tx, s.txpred, s.f, s.thcom,
                s.th);
  }
  return 0;
}
