// CVODE behind the Integrator interface (SUNDIALS 6).
//
// The right-hand side follows the CVODE protocol: 0 when fine; 1
// (recoverable: CVODE retries with a smaller step) when a derivative is not
// finite; -1 (fatal) when the model faulted. Every evaluation CVODE asks for
// (stages, Newton iterates, difference-quotient Jacobian columns, root
// functions) first puts back the memory variables of the last accepted
// point, so a trial state CVODE discards leaves no trace; the run loop's
// KEEP = 1 evaluation after each internal step then commits them
// (docs/methods.md, "Memory variables under implicit methods").
#include "runtime/solve/cvode.h"

#include <algorithm>
#include <bit>
#include <cmath>
#include <cstdint>
#include <stdexcept>

#include <cvode/cvode.h>
#include <nvector/nvector_serial.h>
#include <sundials/sundials_context.h>
#include <sunlinsol/sunlinsol_band.h>
#include <sunlinsol/sunlinsol_dense.h>
#include <sunmatrix/sunmatrix_band.h>
#include <sunmatrix/sunmatrix_dense.h>
#include <sunnonlinsol/sunnonlinsol_fixedpoint.h>

#include <fmt/format.h>

#include "runtime/eval/state_dependencies.h"

namespace intgrl::runtime {
namespace {

// ---- RAII handles ----

struct ContextFree {
  void operator()(SUNContext c) const { SUNContext_Free(&c); }
};
struct VectorFree {
  void operator()(N_Vector v) const { N_VDestroy(v); }
};
struct MatrixFree {
  void operator()(SUNMatrix m) const { SUNMatDestroy(m); }
};
struct LinearSolverFree {
  void operator()(SUNLinearSolver s) const { SUNLinSolFree(s); }
};
struct NonlinearSolverFree {
  void operator()(SUNNonlinearSolver s) const { SUNNonlinSolFree(s); }
};
struct CvodeFree {
  void operator()(void* mem) const { CVodeFree(&mem); }
};

using ContextHandle = std::unique_ptr<std::remove_pointer_t<SUNContext>, ContextFree>;
using VectorHandle = std::unique_ptr<std::remove_pointer_t<N_Vector>, VectorFree>;
using MatrixHandle = std::unique_ptr<std::remove_pointer_t<SUNMatrix>, MatrixFree>;
using LinearSolverHandle = std::unique_ptr<std::remove_pointer_t<SUNLinearSolver>, LinearSolverFree>;
using NonlinearSolverHandle =
    std::unique_ptr<std::remove_pointer_t<SUNNonlinearSolver>, NonlinearSolverFree>;
using CvodeHandle = std::unique_ptr<void, CvodeFree>;

// A SUNDIALS call that failed while setting up; CVode() itself is checked
// where it is called, since its failures are results, not bugs.
struct SundialsError : std::runtime_error {
  using std::runtime_error::runtime_error;
};

void check(int flag, const char* call) {
  if (flag < 0) throw SundialsError(fmt::format("{} failed with flag {}", call, flag));
}

template <typename T>
T* check(T* handle, const char* call) {
  if (handle == nullptr) throw SundialsError(fmt::format("{} returned no object", call));
  return handle;
}

// Below this many states the dense solver costs next to nothing, and a
// model's few states are seldom banded.
constexpr std::uint32_t kMinBandStates = 32;

// The Newton systems' solver: band, with the bandwidths of DERIVATIVE's
// dependencies (state_dependencies.h), when the band holds at most a quarter
// of each row (CVODE's difference-quotient Jacobian then takes lower + upper
// + 1 evaluations instead of one per state, and the factorisation
// n*lower*(lower + upper) operations instead of n^3/3); dense otherwise.
struct LinearSolverChoice {
  bool band = false;
  std::uint32_t lower = 0, upper = 0;
  std::string description;  // for --stats
};

LinearSolverChoice ChooseLinearSolver(StepModel& model, const StepControl& control) {
  const Program& program = model.model().program();
  const std::uint32_t n = program.state_count;
  LinearSolverChoice c;
  if (!control.cvode_band_solver) {
    c.description = "dense (the band solver is off)";
    return c;
  }
  if (n < kMinBandStates) {
    c.description = fmt::format("dense ({} states, fewer than {})", n, kMinBandStates);
    return c;
  }
  StateDependencies d = TraceStateDependencies(program, model.model().slots());
  if (!d.known) {
    c.description = "dense (the Jacobian's structure is not known: " + d.why_unknown + ")";
    return c;
  }
  const std::uint64_t width = std::uint64_t{d.lower} + d.upper + 1;
  if (4 * width > n) {
    c.description = fmt::format("dense (the Jacobian's band, lower bandwidth {}, upper {}, is wider than a "
                                "quarter of its {} columns)", d.lower, d.upper, n);
    return c;
  }
  c.band = true;
  c.lower = d.lower;
  c.upper = d.upper;
  c.description = fmt::format("band, lower bandwidth {}, upper {} (from DERIVATIVE's dependencies; {} states)",
                              d.lower, d.upper, n);
  return c;
}

}  // namespace

struct Cvode::Impl {
  ContextHandle context;
  VectorHandle y;  // aliases the model's state slots
  MatrixHandle matrix;
  LinearSolverHandle linear_solver;
  NonlinearSolverHandle nonlinear_solver;
  CvodeHandle mem;
  std::vector<int> root_directions;
  std::vector<int> roots_found;

  // What the callbacks need, set before every CVode() call.
  const IntegratorSetup* setup = nullptr;
  StepModel* model = nullptr;
  EvalWindow window;
  MemoryBuffer committed;
  std::string last_error;
  std::string setup_error;  // a SUNDIALS call failed while setting up
  bool initialized = false;
  double last_h = 0.0;
  std::string linear_solver_description;  // BDF's, for --stats
  IntegratorStats folded;  // counters of the CVODE runs before the last re-initialisation

  // With the band solver CVODE's vector y is a copy of the model's state
  // slots, not the slots themselves: its difference-quotient Jacobian
  // evaluates at a perturbed copy of y (the dense one perturbs y in place),
  // and that evaluation writes the copy into the state slots, which must
  // not change CVODE's y. The states are copied in before CVODE starts and
  // out after every step.
  // The copies are std::copy (memmove), not loops over m.n() and m.y():
  // the stores might alias the model, so such a loop reloaded both at every
  // element (about 14 instructions per state per step at 10,000 states).
  bool own_states = false;
  void LoadStates(StepModel& m) {
    if (!own_states) return;
    std::copy_n(m.y(), m.n(), N_VGetArrayPointer(y.get()));
  }
  void StoreStates(StepModel& m) {
    if (!own_states) return;
    std::copy_n(N_VGetArrayPointer(y.get()), m.n(), m.y());
  }

  // Evaluates the model at (t, y) from the committed memory; false on a fault.
  bool Evaluate(double t, N_Vector yv) {
    model->RestoreMemory(committed);
    const double* data = N_VGetArrayPointer(yv);
    double* states = model->y();
    if (data != states) std::copy_n(data, model->n(), states);
    return model->Eval(window.At(t));
  }

  static int Rhs(sunrealtype t, N_Vector yv, N_Vector ydot, void* user_data) {
    auto* self = static_cast<Impl*>(user_data);
    if (!self->Evaluate(t, yv)) return -1;
    const std::uint32_t n = self->model->n();
    const double* f = self->model->f();
    std::copy_n(f, n, N_VGetArrayPointer(ydot));
    return AllFinite(f, n) ? 0 : 1;
  }

  // Whether no derivative is a NaN or an infinity (whose exponent bits are
  // all ones), tested on the bits without a branch per element.
  static bool AllFinite(const double* f, std::uint32_t n) {
    constexpr std::uint64_t kExponent = 0x7ff0000000000000ull;
    std::uint64_t bad = 0;
    for (std::uint32_t i = 0; i < n; ++i) bad |= (std::bit_cast<std::uint64_t>(f[i]) & kExponent) == kExponent;
    return bad == 0;
  }

  static int Roots(sunrealtype t, N_Vector yv, sunrealtype* gout, void* user_data) {
    auto* self = static_cast<Impl*>(user_data);
    if (!self->Evaluate(t, yv)) return -1;
    self->setup->roots->Values(self->model->model().slots(), gout);
    return 0;
  }

  // ewt_i = 1 / (RELERR_i*|y_i| + ABSERR_i).
  static int ErrorWeights(N_Vector yv, N_Vector ewt, void* user_data) {
    auto* self = static_cast<Impl*>(user_data);
    const double* y = N_VGetArrayPointer(yv);
    double* w = N_VGetArrayPointer(ewt);
    for (std::uint32_t i = 0; i < self->setup->n; ++i) {
      double scale = self->setup->tolerances.Of(i, y[i]);
      if (!(scale > 0.0)) return -1;
      w[i] = 1.0 / scale;
    }
    return 0;
  }

  static void Error(int code, const char*, const char* function, char* message, void* user_data) {
    if (code == CV_WARNING) return;
    static_cast<Impl*>(user_data)->last_error = fmt::format("{}: {}", function, message);
  }

  void Fold() {
    long steps = 0, rhs = 0, lin_rhs = 0, setups = 0, error_tests = 0, iterations = 0;
    long failures = 0, jacobians = 0, roots = 0;
    void* m = mem.get();
    CVodeGetNumSteps(m, &steps);
    CVodeGetNumRhsEvals(m, &rhs);
    CVodeGetNumLinSolvSetups(m, &setups);
    CVodeGetNumErrTestFails(m, &error_tests);
    CVodeGetNumNonlinSolvIters(m, &iterations);
    CVodeGetNumNonlinSolvConvFails(m, &failures);
    if (matrix) {
      CVodeGetNumJacEvals(m, &jacobians);
      CVodeGetNumLinRhsEvals(m, &lin_rhs);
    }
    if (!root_directions.empty()) CVodeGetNumGEvals(m, &roots);
    folded.cvode_steps += steps;
    folded.cvode_rhs_evaluations += rhs + lin_rhs;
    folded.cvode_error_test_failures += error_tests;
    folded.cvode_root_evaluations += roots;
    folded.rejected += error_tests + failures;
    folded.newton_iterations += iterations;
    folded.newton_failures += failures;
    folded.jacobians += jacobians;
    folded.factorizations += setups;
    int order = 0;
    CVodeGetLastOrder(m, &order);
    folded.cvode_last_order = order;
  }

  void Create(const IntegratorSetup& s, bool bdf, StepModel& m, double t0) {
    SUNContext ctx = nullptr;
    check(SUNContext_Create(nullptr, &ctx), "SUNContext_Create");
    context.reset(ctx);
    // The solver is chosen first: the band solver's vector is not the
    // model's state slots (own_states).
    const LinearSolverChoice solver = bdf ? ChooseLinearSolver(m, *s.control) : LinearSolverChoice{};
    own_states = solver.band;
    if (own_states) {
      y.reset(check(N_VNew_Serial(static_cast<sunindextype>(s.n), ctx), "N_VNew_Serial"));
      LoadStates(m);
    } else {
      y.reset(check(N_VMake_Serial(static_cast<sunindextype>(s.n), m.y(), ctx), "N_VMake_Serial"));
    }
    mem.reset(check(CVodeCreate(bdf ? CV_BDF : CV_ADAMS, ctx), "CVodeCreate"));
    void* cv = mem.get();
    check(CVodeSetErrHandlerFn(cv, Error, this), "CVodeSetErrHandlerFn");
    check(CVodeInit(cv, Rhs, t0, y.get()), "CVodeInit");
    check(CVodeSetUserData(cv, this), "CVodeSetUserData");
    check(CVodeWFtolerances(cv, ErrorWeights), "CVodeWFtolerances");
    check(CVodeSetMaxStep(cv, s.delmax), "CVodeSetMaxStep");
    check(CVodeSetMinStep(cv, s.delmin), "CVodeSetMinStep");
    check(CVodeSetMaxHnilWarns(cv, -1), "CVodeSetMaxHnilWarns");
    const auto n = static_cast<sunindextype>(s.n);
    if (bdf) {
      linear_solver_description = solver.description;
      if (solver.band) {
        const auto lower = static_cast<sunindextype>(solver.lower);
        const auto upper = static_cast<sunindextype>(solver.upper);
        matrix.reset(check(SUNBandMatrix(n, upper, lower, ctx), "SUNBandMatrix"));
        linear_solver.reset(check(SUNLinSol_Band(y.get(), matrix.get(), ctx), "SUNLinSol_Band"));
      } else {
        matrix.reset(check(SUNDenseMatrix(n, n, ctx), "SUNDenseMatrix"));
        linear_solver.reset(check(SUNLinSol_Dense(y.get(), matrix.get(), ctx), "SUNLinSol_Dense"));
      }
      check(CVodeSetLinearSolver(cv, linear_solver.get(), matrix.get()), "CVodeSetLinearSolver");
    } else {
      nonlinear_solver.reset(check(SUNNonlinSol_FixedPoint(y.get(), 0, ctx), "SUNNonlinSol_FixedPoint"));
      check(CVodeSetNonlinearSolver(cv, nonlinear_solver.get()), "CVodeSetNonlinearSolver");
    }
    if (s.roots != nullptr && s.roots->count() > 0) {
      check(CVodeRootInit(cv, s.roots->count(), Roots), "CVodeRootInit");
      root_directions.resize(static_cast<std::size_t>(s.roots->count()));
      for (int i = 0; i < s.roots->count(); ++i) root_directions[i] = s.roots->direction(i);
      check(CVodeSetRootDirection(cv, root_directions.data()), "CVodeSetRootDirection");
    }
    initialized = true;
  }
};

Cvode::Cvode(const IntegratorSetup& setup, bool bdf)
    : setup_(setup), bdf_(bdf), impl_(std::make_unique<Impl>()) {
  impl_->setup = &setup_;
}

Cvode::~Cvode() = default;

void Cvode::Start(StepModel& model, double t, bool input_change) {
  Impl& c = *impl_;
  c.model = &model;
  model.SaveMemory(c.committed);
  try {
    if (!c.initialized) {
      c.Create(setup_, bdf_, model, t);
      return;
    }
    c.Fold();
    ++stats_.restarts;
    c.LoadStates(model);
    check(CVodeReInit(c.mem.get(), t, c.y.get()), "CVodeReInit");
    const bool reuse = input_change && setup_.control->cvode_reuse_step_after_input_change;
    check(CVodeSetInitStep(c.mem.get(), reuse ? c.last_h : 0.0), "CVodeSetInitStep");
  } catch (const SundialsError& e) {
    c.setup_error = e.what();
  }
}

StepResult Cvode::Step(StepModel& model, const StepRequest& request) {
  Impl& c = *impl_;
  if (!c.setup_error.empty() || !c.initialized) {
    StepResult failed{StepResult::Status::Failed, request.t, 0.0};
    failed.message = c.setup_error.empty() ? "CVODE was not set up" : c.setup_error;
    return failed;
  }
  c.model = &model;
  c.window = request.window;
  model.SaveMemory(c.committed);
  c.last_error.clear();
  void* cv = c.mem.get();
  CVodeSetStopTime(cv, request.t_end);
  double reached = request.t;
  int flag = CVode(cv, request.t_end, c.y.get(), &reached, CV_ONE_STEP);
  c.StoreStates(model);
  model.RestoreMemory(c.committed);
  double h = 0.0;
  CVodeGetLastStep(cv, &h);
  if (h > 0.0) c.last_h = h;
  StepResult r{StepResult::Status::Ok, reached, h};
  switch (flag) {
    case CV_SUCCESS: return r;
    case CV_TSTOP_RETURN: r.t = request.t_end; return r;
    case CV_ROOT_RETURN: {
      r.status = StepResult::Status::Root;
      std::vector<int>& found = c.roots_found;
      found.assign(c.root_directions.size(), 0);
      CVodeGetRootInfo(cv, found.data());
      for (std::size_t i = 0; i < found.size() && r.root < 0; ++i) {
        if (found[i] != 0) r.root = static_cast<int>(i);
      }
      return r;
    }
    case CV_RHSFUNC_FAIL:
    case CV_FIRST_RHSFUNC_ERR:
    case CV_RTFUNC_FAIL:
      if (model.model().fault().active) {
        r.status = StepResult::Status::Fault;
        return r;
      }
      break;
    default: break;
  }
  double current = 0.0;
  CVodeGetCurrentStep(cv, &current);
  const bool at_hmin = (flag == CV_ERR_FAILURE || flag == CV_CONV_FAILURE) &&
                       std::min(current, h > 0.0 ? h : current) <= setup_.delmin * (1.0 + 1e-6);
  r.status = at_hmin ? StepResult::Status::DelminReached : StepResult::Status::Failed;
  r.h = current;
  r.message = c.last_error.empty() ? fmt::format("CVode returned {}", flag) : c.last_error;
  return r;
}

IntegratorStats Cvode::stats() const {
  Impl& c = *impl_;
  if (!c.initialized) return stats_;
  IntegratorStats before = c.folded;
  c.Fold();
  IntegratorStats s = c.folded;
  c.folded = before;
  s.restarts = stats_.restarts;
  s.cvode_linear_solver = c.linear_solver_description;
  return s;
}

}  // namespace intgrl::runtime
