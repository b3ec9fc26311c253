// Start-up cost of the intgrl process (docs/performance.md, "Start-up"):
// `intgrl --help` and a short run without plots (Appendix B to FINTIM =
// 0.01, interpreted), CPU time of the child (user + system from wait4's
// rusage, which counts in microseconds where /usr/bin/time shows 10 ms
// steps), median and minimum of REPS.
//
//   startup_bench INTGRL SOURCE_DIR [REPS]
#include <algorithm>
#include <cstdio>
#include <cstdlib>
#include <string>
#include <vector>

#include "tests/bench/child_cost.h"

namespace {

double ChildCpu(const std::vector<std::string>& args) { return intgrl::bench::RunChild(args).cpu; }

void Report(const char* what, const std::vector<std::string>& args, int reps) {
  std::vector<double> cpu;
  for (int r = 0; r < reps; ++r) cpu.push_back(ChildCpu(args));
  std::sort(cpu.begin(), cpu.end());
  std::printf("%-44s median %6.2f ms, min %6.2f ms CPU (%d runs)\n", what, cpu[cpu.size() / 2] * 1e3,
              cpu.front() * 1e3, reps);
}

}  // namespace

int main(int argc, char** argv) {
  if (argc < 3) {
    std::fprintf(stderr, "usage: startup_bench INTGRL SOURCE_DIR [REPS]\n");
    return 64;
  }
  const std::string intgrl = argv[1];
  const std::string listing = std::string(argv[2]) + "/examples/thesis/appendix_b_sine.csmp";
  const int reps = argc > 3 ? std::max(1, std::atoi(argv[3])) : 40;
  Report("intgrl --help", {intgrl, "--help"}, reps);
  Report("intgrl run appendix_b_sine FINTIM=0.01 interp",
         {intgrl, "run", listing, "--tier", "interp", "--quiet", "--set", "FINTIM=0.01"}, reps);
  return 0;
}
