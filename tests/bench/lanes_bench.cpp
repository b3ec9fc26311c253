// lanes_bench: issue 16's sweep targets (docs/performance.md, "Lanes: the
// sweep targets"), intgrl's lanes against the same runs written by hand.
//
//   B64. 64 runs of Appendix B (sine input, RK5, DELT = 1e-4, FINTIM = 1:
//        10,000 steps each) over an 8 x 8 grid of MU (0.05 to 0.4) and K1
//        (5 to 40), metric max|THE|.
//   A1000. 1,000 runs of Appendix A PD (step input, RK5, DELT = 0.001,
//        FINTIM = 1: 1,000 steps each), K1 from 5 to 30, metric max|THE|.
//
// "Hand" is tests/reference compiled g++ -O2 -march=native
// (intgrl_reference_native, tests/bench/CMakeLists.txt), the runs one
// after another on one thread, computing the same metric at the same output
// points. "Lanes -j N" is the public sweep (intgrl/sweep.h: the listing
// loaded and compiled, SweepOptions::lanes = 0: the width chosen for N
// threads) on N threads, load and compile included. The measurements are
// interleaved (hand, -j 1, -j 2, hand, ...) so that a change in the
// machine's load falls on all of them; each is the median of `reps`, wall
// clock, with the process's CPU time beside it, and the load and compile of
// the listing (in the sweep's times; the JIT's code cache,
// $XDG_CACHE_HOME/intgrl, is warm after the first repetition) apart.
//
// Usage: lanes_bench SOURCE_DIR [REPS]
#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <ctime>
#include <memory>
#include <string>
#include <tuple>
#include <vector>

#include "gimbal_reference.h"
#include "intgrl/intgrl.h"
#include "intgrl/model.h"
#include "intgrl/sweep.h"

namespace {

struct Cost {
  double wall = 0;
  double cpu = 0;
};

double CpuSeconds() {
  timespec t{};
  clock_gettime(CLOCK_PROCESS_CPUTIME_ID, &t);
  return static_cast<double>(t.tv_sec) + 1e-9 * static_cast<double>(t.tv_nsec);
}

template <typename F>
Cost Measure(F f) {
  const auto t0 = std::chrono::steady_clock::now();
  const double c0 = CpuSeconds();
  f();
  return {std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count(), CpuSeconds() - c0};
}

double Median(std::vector<double> v) {
  std::sort(v.begin(), v.end());
  return v[v.size() / 2];
}

double MaxAbsThe(const std::vector<intgrl::reference::Sample>& rows) {
  double m = 0;
  for (const auto& r : rows) m = std::max(m, std::fabs(r.the));
  return m;
}

// The grid's value i of `count` from `from` to `to`, as --grid computes it.
double GridValue(double from, double to, int count, int i) {
  return (from * (count - 1 - i) + to * i) / (count - 1);
}

struct Study {
  std::string listing;
  std::vector<intgrl::SweepAxisOption> axes;
  long long runs;
};

// The whole sweep on `jobs` threads with the lanes chosen for them; its lane text,
// and in `prepare` the seconds (wall) of loading and compiling.
std::string Sweep(const Study& s, int jobs, double& prepare) {
  const auto t0 = std::chrono::steady_clock::now();
  intgrl::LoadOptions load;
  intgrl::LoadResult loaded = intgrl::LoadFile(s.listing, load);
  if (!loaded) {
    std::fprintf(stderr, "%s", intgrl::RenderAll(loaded.diagnostics).c_str());
    std::exit(1);
  }
  intgrl::SweepOptions o;
  o.axes = s.axes;
  o.metrics = {"MAXE=max(abs(THE))"};
  intgrl::SweepProblem problem;
  std::unique_ptr<intgrl::Sweep> sweep = intgrl::Sweep::Prepare(loaded.model, o, problem);
  if (!sweep) {
    std::fprintf(stderr, "lanes_bench: %s\n", problem.message.c_str());
    std::exit(1);
  }
  prepare = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  intgrl::SweepResults r = sweep->Run(jobs);
  if (r.status != intgrl::RunStatus::Ok || static_cast<long long>(r.rows.size()) != s.runs) std::abort();
  return sweep->lanes(jobs);
}

volatile double g_sink = 0;

void HandB64() {
  using namespace intgrl::reference;
  for (int m = 0; m < 8; ++m) {
    for (int k = 0; k < 8; ++k) {
      GimbalParams p;
      p.mu = GridValue(0.05, 0.4, 8, m);
      p.k1 = GridValue(5, 40, 8, k);
      RunControl run = RunControl::AppendixB();
      run.prdel = 0.001;  // the listing's SAVE 0.001: the metric's points
      g_sink = g_sink + MaxAbsThe(SimulateAppendixB(p, Input::kSine, Method::kRk5, run));
    }
  }
}

void HandA1000() {
  using namespace intgrl::reference;
  for (int i = 0; i < 1000; ++i) {
    GimbalParams p;
    p.k1 = GridValue(5, 30, 1000, i);
    RunControl run = RunControl::AppendixA();
    run.prdel = 0.001;  // SAVE 0.001
    g_sink = g_sink + MaxAbsThe(SimulateAppendixA(p, Control::kPD, Input::kStep, Method::kRk5, run));
  }
}

struct Row {
  explicit Row(const char* n) : name(n) {}
  const char* name;
  std::vector<double> hand_wall, hand_cpu, j1_wall, j1_cpu, j2_wall, j2_cpu, prepare;
};

void Print(const Row& r) {
  const double hand = Median(r.hand_wall), j1 = Median(r.j1_wall), j2 = Median(r.j2_wall);
  std::printf("| %s | %.3f s (CPU %.3f) | %.3f s (CPU %.3f) | %.3f s (CPU %.3f) | %.3f s | %.2fx | %.2fx |\n", r.name,
              hand, Median(r.hand_cpu), j1, Median(r.j1_cpu), j2, Median(r.j2_cpu), Median(r.prepare), j1 / hand,
              j2 / hand);
}

}  // namespace

int main(int argc, char** argv) {
  using Kind = intgrl::SweepAxisOption::Kind;
  if (argc < 2) {
    std::fprintf(stderr, "usage: lanes_bench SOURCE_DIR [REPS]\n");
    return 64;
  }
  const std::string src = argv[1];
  const int reps = argc > 2 ? std::max(1, std::atoi(argv[2])) : 5;
  const Study b64{src + "/examples/thesis/appendix_b_sine.csmp",
                  {{Kind::Grid, "MU=0.05:0.4:8", false, ""}, {Kind::Grid, "K1=5:40:8", false, ""}},
                  64};
  const Study a1000{src + "/examples/thesis/appendix_a_pd_step.csmp", {{Kind::Grid, "K1=5:30:1000", false, ""}}, 1000};
  std::string lanes_one, lanes_two;
  Row rb("B64: 64 Appendix B runs (MU x K1, 10,000 RK5 steps each)");
  Row ra("A1000: 1,000 Appendix A PD runs (1,000 RK5 steps each)");
  for (int i = 0; i < reps; ++i) {
    for (auto [row, study, hand] : {std::tuple{&rb, &b64, &HandB64}, std::tuple{&ra, &a1000, &HandA1000}}) {
      Cost h = Measure(hand);
      double prepare = 0;
      Cost one = Measure([&] { lanes_one = Sweep(*study, 1, prepare); });
      Cost two = Measure([&] { lanes_two = Sweep(*study, 2, prepare); });
      row->prepare.push_back(prepare);
      row->hand_wall.push_back(h.wall);
      row->hand_cpu.push_back(h.cpu);
      row->j1_wall.push_back(one.wall);
      row->j1_cpu.push_back(one.cpu);
      row->j2_wall.push_back(two.wall);
      row->j2_cpu.push_back(two.cpu);
    }
  }
  std::printf("-j 1: %s; -j 2: %s; medians of %d, interleaved, wall clock (the process's CPU time beside it)\n\n",
              lanes_one.c_str(), lanes_two.c_str(), reps);
  std::printf("| study | hand-written, one after another | lanes -j 1 | lanes -j 2 | of which load + compile | -j 1 / hand | -j 2 / hand |\n");
  std::printf("| --- | --- | --- | --- | --- | --- | --- |\n");
  Print(rb);
  Print(ra);
  return 0;
}
