// The cost of one more run of a model already loaded (docs/performance.md,
// "Per-run setup"): what a sweep or the Python module pays per point.
//
// Appendix A's PD controller (step input; RK5, DELT = 0.001, FINTIM = 1 on
// its cards), run through the public Model::Run, the output recorded in
// memory:
//   Run1000       the listing as loaded: a 1,000-step run;
//   Run1000Set    the same with an override (--set K1=15., the card's own
//                 value), so the run specifications are copied and
//                 re-planned for the run;
//   Run1          --set FINTIM=0.001: one step, so nearly all of it is the
//                 setup (the specifications with the override applied, the
//                 slots, the integrator, INITIAL and TERMINAL) and two rows.
// Setup per run is Run1 against Run1000, measured in one process.
#include <benchmark/benchmark.h>

#include <string>

#include "intgrl/intgrl.h"

namespace intgrl::bench {
namespace {

const Model& PdStep() {
  static const LoadResult loaded = LoadFile(std::string(INTGRL_SOURCE_DIR) + "/examples/thesis/appendix_a_pd_step.csmp",
                                            {});
  return *loaded.model;
}

void RunWith(benchmark::State& state, const RunOptions& options) {
  const Model& model = PdStep();
  for (auto _ : state) {
    ResultsRecorder results;
    RunOutcome outcome = model.Run(options, results);
    benchmark::DoNotOptimize(outcome.stats.steps);
    if (outcome.status != RunStatus::Ok) state.SkipWithError("run failed");
  }
}

RunOptions Interpreted(std::map<std::string, double> set = {}) {
  RunOptions o;
  o.set = std::move(set);
  o.tier = Tier::Interp;
  return o;
}

void Run1000(benchmark::State& state) { RunWith(state, Interpreted()); }
void Run1000Set(benchmark::State& state) { RunWith(state, Interpreted({{"K1", 15.0}})); }
void Run1(benchmark::State& state) { RunWith(state, Interpreted({{"FINTIM", 0.001}})); }

}  // namespace

BENCHMARK(Run1000)->Unit(benchmark::kMicrosecond);
BENCHMARK(Run1000Set)->Unit(benchmark::kMicrosecond);
BENCHMARK(Run1)->Unit(benchmark::kMicrosecond);

}  // namespace intgrl::bench
