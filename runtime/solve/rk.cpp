// Fixed-step explicit Runge-Kutta integration, driven by a Butcher tableau.
//
// Stage i sets the states to y + h * sum_j a[i][j] k[j] (summed from zero
// in j order, so a hand-written loop gives the same bits) and TIME to
// t + c[i] h. Values set by DYNAMIC at the step's start stay as they are for
// all stages; every other variable keeps whatever the last stage left in it
// (CSMP's COMMON storage: a memory variable such as THS is updated by every
// stage, in order).
#include "runtime/solve/rk.h"

#include <algorithm>

namespace intgrl::runtime {
namespace {

// y[q] = y0[q] + h * (w[0]*k_0[q] + ... + w[count-1]*k_{count-1}[q]), each
// state's sum from zero in j order: the arithmetic of a hand-written loop
// over j, so the same bits. With the number of terms a template argument
// the sum over j is unrolled and held in a register, and the loop over the
// states, whose rows are contiguous, is left to the compiler to vectorise:
// a model has a few states, so the loop overheads of a general loop nest
// (an accumulator array to clear, a pass per term) cost more than the sums.
template <int Count>
void CombineTerms(const double* w, const double* __restrict k, std::size_t n,
                  const double* __restrict y0, double h, double* __restrict y) {
  double weight[Count];
  for (int j = 0; j < Count; ++j) weight[j] = w[j];
  for (std::size_t q = 0; q < n; ++q) {
    double acc = 0.0;
    for (int j = 0; j < Count; ++j) acc += weight[j] * k[static_cast<std::size_t>(j) * n + q];
    y[q] = y0[q] + h * acc;
  }
}

// The same for any number of terms (a tableau with more stages than the
// unrolled forms cover).
void CombineAny(const double* w, int count, const double* k, std::size_t n, const double* y0,
                double h, double* y) {
  for (std::size_t q = 0; q < n; ++q) {
    double acc = 0.0;
    for (int j = 0; j < count; ++j) acc += w[j] * k[static_cast<std::size_t>(j) * n + q];
    y[q] = y0[q] + h * acc;
  }
}

using CombineFn = void (*)(const double*, const double*, std::size_t, const double*, double, double*);

// The unrolled form for `count` terms, or nullptr.
CombineFn UnrolledCombine(int count) {
  switch (count) {
    case 1: return &CombineTerms<1>;
    case 2: return &CombineTerms<2>;
    case 3: return &CombineTerms<3>;
    case 4: return &CombineTerms<4>;
    case 5: return &CombineTerms<5>;
    case 6: return &CombineTerms<6>;
    case 7: return &CombineTerms<7>;
    default: return nullptr;
  }
}

// A copy of a few doubles: a loop the compiler keeps inline, where
// std::copy of a run-time length calls memmove.
void CopyStates(const double* __restrict from, std::size_t n, double* __restrict to) {
  for (std::size_t q = 0; q < n; ++q) to[q] = from[q];
}

}  // namespace

ExplicitRungeKutta::ExplicitRungeKutta(const Tableau& tableau, std::uint32_t state_count)
    : tableau_(tableau),
      n_(state_count),
      y0_(state_count),
      k_(static_cast<std::size_t>(tableau.stages()) * state_count) {}

void ExplicitRungeKutta::Combine(const double* w, int count, double h, double* y) {
  if (CombineFn f = UnrolledCombine(count)) {
    f(w, k_.data(), n_, y0_.data(), h, y);
  } else {
    CombineAny(w, count, k_.data(), n_, y0_.data(), h, y);
  }
}

// A method that watches switches (RKS, MILNE) sees every stage evaluation,
// so its steps stay in C++.
NativeStepFn ExplicitRungeKutta::NativeStep(StepModel& model) {
  if (!native_looked_up_ && model.model().native() != nullptr) {
    native_looked_up_ = true;
    if (model.switches() == nullptr) native_step_ = model.model().NativeStepFor(tableau_);
  }
  return native_step_;
}

bool ExplicitRungeKutta::Advance(StepModel& model, double t, double h, const EvalWindow& window) {
  if (NativeStepFn step = NativeStep(model)) {
    return model.model().RunNativeStep(step, t, h, window.lo, window.hi, y0_.data(), k_.data());
  }
  double* y = model.y();
  const double* dydt = model.f();
  const std::size_t n = n_;
  CopyStates(y, n, y0_.data());
  CopyStates(dydt, n, k_.data());
  const int stages = tableau_.stages();
  for (int i = 1; i < stages; ++i) {
    Combine(tableau_.a[i].data(), i, h, y);
    if (!model.Eval(window.At(t + tableau_.c[i] * h))) return false;
    CopyStates(dydt, n, k_.data() + static_cast<std::size_t>(i) * n);
  }
  Combine(tableau_.b.data(), stages, h, y);
  return true;
}

StepResult ExplicitRungeKutta::Step(StepModel& model, const StepRequest& request) {
  StepResult r;
  r.h = request.h_fixed;
  r.t = request.t_end;
  // A run in a lane group steps with the other lanes (lane_group.h); a
  // method watching switches sees every stage, so it is not handed over.
  ModelState& state = model.model();
  if (state.lanes_allowed() && model.switches() == nullptr) {
    const LaneHook::Done done = state.lanes()->Step(state, tableau_, request.t, request.h_fixed, request.window.lo,
                                                    request.window.hi, request.lane);
    if (done.stepped) {
      r.lane = done;
      if (done.steps > 1) r.t = request.lane.further[static_cast<std::size_t>(done.steps) - 2];
      return r;
    }
  }
  if (!Advance(model, request.t, request.h_fixed, request.window)) r.status = StepResult::Status::Fault;
  return r;
}

}  // namespace intgrl::runtime
