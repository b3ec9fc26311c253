// The benchmarks' main: Google Benchmark's, after registering the front-end
// benchmarks, one per thesis listing (frontend_bench.cpp).
#include <benchmark/benchmark.h>

namespace intgrl::bench {
void RegisterFrontEndBenchmarks();
}

int main(int argc, char** argv) {
  intgrl::bench::RegisterFrontEndBenchmarks();
  benchmark::Initialize(&argc, argv);
  if (benchmark::ReportUnrecognizedArguments(argc, argv)) return 1;
  benchmark::RunSpecifiedBenchmarks();
  benchmark::Shutdown();
  return 0;
}
