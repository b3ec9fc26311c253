// gimbal_reference.cpp: the hand-written reference simulation of the thesis
// gimbal models (Appendix A: PD/PID; Appendix B: model reference). It is an
// independent check on intgrl's output and a baseline for benchmarks, so it
// spells the listings out statement by statement rather than parsing them.
// Each model is a class whose data members stand for the listing's
// variables. They keep their values between evaluations, as FORTRAN COMMON
// does. Each class has three methods: Initial() (the INITIAL section, run
// once), Dynamic(t) (the statements of DYNAMIC outside DERIVATIVE, run once
// per step) and Derivative(t, y, dydt) (the NOSORT DERIVATIVE section, run at
// every Runge-Kutta stage). A single driver, Integrate(), steps any model
// with any Butcher tableau. Every expression keeps the FORTRAN association of
// the listing: left to right, with ** tighter than * and /. X**2 is written
// as X*X. The parenthesised comments quote the listing line being coded.

#include "gimbal_reference.h"
#include "gimbal_models.h"

#include <algorithm>
#include <cmath>
#include <cstddef>
#include <limits>
#include <vector>

namespace intgrl::reference {
namespace {

// The fixed-step driver. For each step n (t_n = n*h, computed from n and
// never accumulated):
//   DYNAMIC at t_n;
//   for each stage i: Y_i = y_n + h*sum_{j<i} a_ij*k_j (the sum is taken
//     left to right with every term, zeros included), TIME = t_n + c_i*h,
//     k_i = DERIVATIVE(Y_i);
//   y_{n+1} = y_n + h*sum_i b_i*k_i (left to right).
// A row is recorded right after stage 0 on steps whose index is a multiple of
// round(prdel/h). At t = FINTIM there is one more DYNAMIC + DERIVATIVE pass
// at y_N, and that is recorded as the last row.
template <typename Model>
std::vector<Sample> Integrate(Model& model, const ButcherTableau& tableau,
                              const RunControl& run) {
  const double h = run.delt;
  const long n_steps = std::lround(run.fintim / h);
  const long print_every = std::max(1L, std::lround(run.prdel / h));
  const int stages = tableau.Stages();

  std::vector<double> y = model.Initial();
  const std::size_t m = y.size();
  std::vector<std::vector<double>> k(stages, std::vector<double>(m, 0.0));
  std::vector<double> stage_y(m, 0.0);

  std::vector<Sample> samples;
  samples.reserve(static_cast<std::size_t>(n_steps / print_every + 2));

  for (long n = 0; n < n_steps; ++n) {
    const double t_n = static_cast<double>(n) * h;
    model.Dynamic(t_n);
    for (int i = 0; i < stages; ++i) {
      const std::vector<double>& a_i = tableau.a[i];
      for (std::size_t q = 0; q < m; ++q) {
        double acc = 0.0;
        for (int j = 0; j < i; ++j) acc += a_i[j] * k[j][q];
        stage_y[q] = y[q] + h * acc;
      }
      model.Derivative(t_n + tableau.c[i] * h, stage_y.data(), k[i].data());
      if (i == 0 && n % print_every == 0) samples.push_back(model.Record());
    }
    for (std::size_t q = 0; q < m; ++q) {
      double acc = 0.0;
      for (int i = 0; i < stages; ++i) acc += tableau.b[i] * k[i][q];
      y[q] = y[q] + h * acc;
    }
  }

  // The final point, t = FINTIM.
  const double t_end = static_cast<double>(n_steps) * h;
  model.Dynamic(t_end);
  model.Derivative(t_end, y.data(), k[0].data());
  samples.push_back(model.Record());
  return samples;
}

}  // namespace

ButcherTableau TableauFor(Method method) {
  switch (method) {
    case Method::kRect:
      return ButcherTableau{{0.0}, {{}}, {1.0}};
    case Method::kRk4:
      return ButcherTableau{
          {0.0, 1.0 / 2.0, 1.0 / 2.0, 1.0},
          {{}, {1.0 / 2.0}, {0.0, 1.0 / 2.0}, {0.0, 0.0, 1.0}},
          {1.0 / 6.0, 1.0 / 3.0, 1.0 / 3.0, 1.0 / 6.0}};
    case Method::kRk5:
    default:
      // Butcher's 6-stage fifth-order formula.
      return ButcherTableau{
          {0.0, 1.0 / 4.0, 1.0 / 4.0, 1.0 / 2.0, 3.0 / 4.0, 1.0},
          {{},
           {1.0 / 4.0},
           {1.0 / 8.0, 1.0 / 8.0},
           {0.0, -1.0 / 2.0, 1.0},
           {3.0 / 16.0, 0.0, 0.0, 9.0 / 16.0},
           {-3.0 / 7.0, 2.0 / 7.0, 12.0 / 7.0, -12.0 / 7.0, 8.0 / 7.0}},
          {7.0 / 90.0, 0.0, 32.0 / 90.0, 12.0 / 90.0, 32.0 / 90.0,
           7.0 / 90.0}};
  }
}

std::vector<Sample> SimulateAppendixA(const GimbalParams& params,
                                      Control control, Input input,
                                      Method method, const RunControl& run) {
  AppendixAModel model(params, control, input);
  return Integrate(model, TableauFor(method), run);
}

std::vector<Sample> SimulateAppendixB(const GimbalParams& params, Input input,
                                      Method method, const RunControl& run) {
  AppendixBModel model(params, input);
  return Integrate(model, TableauFor(method), run);
}

double MaxAbsError(const std::vector<Sample>& samples) {
  double worst = 0.0;
  for (const Sample& s : samples) worst = std::max(worst, std::abs(s.thcom - s.th));
  return worst;
}

double SteadyStateError(const std::vector<Sample>& samples) {
  if (samples.empty()) return std::numeric_limits<double>::quiet_NaN();
  return samples.back().thcom - samples.back().th;
}

double RiseTime95(const std::vector<Sample>& samples, double command) {
  const double target = 0.95 * command;
  for (const Sample& s : samples) {
    if (s.th >= target) return s.time;
  }
  return std::numeric_limits<double>::quiet_NaN();
}

double RiseTime95Interpolated(const std::vector<Sample>& samples,
                              double command) {
  const double target = 0.95 * command;
  for (std::size_t i = 0; i < samples.size(); ++i) {
    if (samples[i].th >= target) {
      if (i == 0) return samples[0].time;
      const Sample& lo = samples[i - 1];
      const Sample& hi = samples[i];
      const double frac = (target - lo.th) / (hi.th - lo.th);
      return lo.time + frac * (hi.time - lo.time);
    }
  }
  return std::numeric_limits<double>::quiet_NaN();
}

double Overshoot(const std::vector<Sample>& samples, double command) {
  double peak = -std::numeric_limits<double>::infinity();
  for (const Sample& s : samples) peak = std::max(peak, s.th);
  return peak - command;
}

}  // namespace intgrl::reference
