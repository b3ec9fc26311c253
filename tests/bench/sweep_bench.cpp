// sweep_bench: what `intgrl sweep` costs per run against the same runs
// written by hand (docs/performance.md, "Sweeps").
//
//   A. 1,000 short runs: Appendix A PD step (RK5, DELT 0.001, FINTIM 1:
//      1,000 steps), K1 from 5 to 30, metric max|THE|.
//   B. 100 long runs: Appendix B sine (RK5, DELT 1e-4, FINTIM 1: 10,000
//      steps), G1 from 30 to 3000, metric max|THE|.
//
// Each is timed three ways, wall clock, best of `reps`: the sweep engine
// (runtime/sweep: the listing compiled once, RunPoint + MetricObserver per
// point) on 1 and on 2 threads, and the hand-written simulation
// (tests/reference) called once per point in a loop, computing the same
// metric. The per-run overhead is measured as the time of a sweep of
// 1-step runs (FINTIM = DELT) divided by that of 1,000-step runs.
//
// Usage: sweep_bench SOURCE_DIR [REPS]
#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <map>
#include <sstream>
#include <string>

#include "gimbal_reference.h"
#include "intgrl/intgrl.h"
#include "intgrl/model.h"
#include "runtime/sweep/metric.h"
#include "runtime/sweep/run_list.h"
#include "runtime/sweep/run_point.h"
#include "runtime/sweep/sweep_runner.h"

namespace {

using Clock = std::chrono::steady_clock;
namespace sw = intgrl::sweep;

class Discard : public sw::RowSink {
 public:
  void Write(const std::vector<sw::ResultRow>& rows) override { count += static_cast<long long>(rows.size()); }
  long long count = 0;
};

struct Study {
  std::string listing;
  std::string axis;  // --grid text
  std::map<std::string, double> set;
};

template <typename F>
double Best(int reps, F f) {
  double best = 1e300;
  for (int i = 0; i < reps; ++i) {
    auto t0 = Clock::now();
    f();
    best = std::min(best, std::chrono::duration<double>(Clock::now() - t0).count());
  }
  return best;
}

// Seconds for the whole sweep on `jobs` threads (load and compile included).
double SweepSeconds(const Study& s, int jobs, int reps) {
  return Best(reps, [&] {
    intgrl::LoadOptions load;
    load.set = s.set;
    sw::SweepAxis axis;
    std::string error;
    if (!sw::ParseGrid(s.axis, axis, error)) std::abort();
    sw::RunList list({axis}, {});
    intgrl::LoadResult loaded = intgrl::LoadFile(s.listing, load);
    if (!loaded) {
      std::fprintf(stderr, "%s", intgrl::RenderAll(loaded.diagnostics).c_str());
      std::exit(1);
    }
    auto metrics = sw::ParseMetrics({"MAXE=max(abs(THE))"}, {"RUN", axis.name}, *loaded.model, error);
    std::vector<long long> points(static_cast<std::size_t>(list.size()));
    for (long long i = 0; i < list.size(); ++i) points[static_cast<std::size_t>(i)] = i;
    intgrl::RunOptions base;
    base.tier = intgrl::Tier::Interp;
    sw::RunPoint engine(loaded.model, base);
    sw::SweepSettings settings;
    settings.jobs = jobs;
    Discard sink;
    std::ostringstream quiet;
    sw::Progress progress(quiet, sw::Progress::Style::Quiet, list.size());
    sw::RunSweep(list, points, engine, *metrics, settings, sink, progress);
    if (sink.count != list.size()) std::abort();
  });
}

double MaxAbs(const std::vector<intgrl::reference::Sample>& rows) {
  double m = 0;
  for (const auto& r : rows) m = std::max(m, std::fabs(r.the));
  return m;
}

}  // namespace

int main(int argc, char** argv) {
  using namespace intgrl::reference;
  if (argc < 2) {
    std::fprintf(stderr, "usage: sweep_bench SOURCE_DIR [REPS]\n");
    return 64;
  }
  std::string src = argv[1];
  int reps = argc > 2 ? std::atoi(argv[2]) : 3;
  // The reference samples at the listing's output points: SAVE 0.001 for
  // Appendix A (every step), PRINT 0.01 for B's sine file (SAVE 0.001 too).
  Study a{src + "/examples/thesis/appendix_a_pd_step.csmp", "K1=5:30:1000", {}};
  Study b{src + "/examples/thesis/appendix_b_sine.csmp", "G1=30:3000:100", {}};
  volatile double sink = 0;
  double hand_a = Best(reps, [&] {
    for (int i = 0; i < 1000; ++i) {
      GimbalParams p;
      p.k1 = (5.0 * (999 - i) + 30.0 * i) / 999;
      RunControl run = RunControl::AppendixA();
      run.prdel = 0.001;
      sink = sink + MaxAbs(SimulateAppendixA(p, Control::kPD, Input::kStep, Method::kRk5, run));
    }
  });
  double hand_b = Best(reps, [&] {
    for (int i = 0; i < 100; ++i) {
      GimbalParams p;
      p.g1 = (30.0 * (99 - i) + 3000.0 * i) / 99;
      RunControl run = RunControl::AppendixB();
      run.prdel = 0.001;
      sink = sink + MaxAbs(SimulateAppendixB(p, Input::kSine, Method::kRk5, run));
    }
  });
  double a1 = SweepSeconds(a, 1, reps), a2 = SweepSeconds(a, 2, reps);
  double b1 = SweepSeconds(b, 1, reps), b2 = SweepSeconds(b, 2, reps);
  // Per-run overhead: 1,000 runs of one step against 1,000 runs of 1,000.
  Study one = a;
  one.set = {{"FINTIM", 0.001}};
  double a_one = SweepSeconds(one, 1, reps);

  std::printf("| measurement | sweep -j 1 | sweep -j 2 | hand-written loop | -j 1 / hand | -j 1 / -j 2 |\n");
  std::printf("| --- | --- | --- | --- | --- | --- |\n");
  std::printf("| A: 1,000 PD step runs, 1,000 RK5 steps each | %.3f s (%.0f runs/s) | %.3f s (%.0f runs/s) | %.3f s (%.0f runs/s) | %.2fx | %.2fx |\n",
              a1, 1000 / a1, a2, 1000 / a2, hand_a, 1000 / hand_a, a1 / hand_a, a1 / a2);
  std::printf("| B: 100 model-reference sine runs, 10,000 RK5 steps each | %.3f s (%.1f runs/s) | %.3f s (%.1f runs/s) | %.3f s (%.1f runs/s) | %.2fx | %.2fx |\n",
              b1, 100 / b1, b2, 100 / b2, hand_b, 100 / hand_b, b1 / hand_b, b1 / b2);
  std::printf("\nper-run overhead: 1,000 one-step runs take %.4f s = %.1f us a run, %.2f %% of a 1,000-step run (%.1f us)\n",
              a_one, a_one * 1e3, 100 * a_one / a1, a1 * 1e3);
  return 0;
}
