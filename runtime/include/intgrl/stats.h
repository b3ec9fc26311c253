// What runs count: steps, evaluations, the methods' own counters, the JIT
// (the --stats report, RunOutcome::stats).
#pragma once

#include <string>
#include <vector>

namespace intgrl {

// What an integration method counts. Those a method does not have stay
// zero; the run loop sums them over the runs of a listing.
struct IntegratorStats {
  long long rejected = 0;           // step attempts thrown away (error test, Newton failure)
  long long jacobians = 0;          // Jacobian evaluations (STIFF, CVODE)
  long long factorizations = 0;     // LU factorisations (STIFF) / linear-solver setups (CVODE)
  long long newton_iterations = 0;  // nonlinear iterations (STIFF, CVODE)
  long long newton_failures = 0;    // nonlinear convergence failures
  long long restarts = 0;           // restarts after a discontinuity (ADAMS, MILNE, CVODE)
  // CVODE's own counters, summed over its re-initialisations.
  long long cvode_steps = 0;
  long long cvode_rhs_evaluations = 0;  // including the difference-quotient Jacobian's
  long long cvode_error_test_failures = 0;
  long long cvode_root_evaluations = 0;
  int cvode_last_order = 0;
  // CVODE BDF's linear solver and why: "dense (...)" or "band, lower
  // bandwidth L, upper U (...)"; the last run's.
  std::string cvode_linear_solver;

  IntegratorStats& operator+=(const IntegratorStats& o) {
    rejected += o.rejected;
    jacobians += o.jacobians;
    factorizations += o.factorizations;
    newton_iterations += o.newton_iterations;
    newton_failures += o.newton_failures;
    restarts += o.restarts;
    cvode_steps += o.cvode_steps;
    cvode_rhs_evaluations += o.cvode_rhs_evaluations;
    cvode_error_test_failures += o.cvode_error_test_failures;
    cvode_root_evaluations += o.cvode_root_evaluations;
    if (o.cvode_last_order != 0) cvode_last_order = o.cvode_last_order;
    if (!o.cvode_linear_solver.empty()) cvode_linear_solver = o.cvode_linear_solver;
    return *this;
  }
};


struct RunStats {
  int runs = 0;
  long long steps = 0;        // accepted steps
  long long evaluations = 0;  // evaluations of the DERIVATIVE code, of every kind
  long long events = 0;       // time events landed on
  long long finish_stops = 0; // runs ended by a FINISH condition
  IntegratorStats method;     // the methods' own counters, summed over the runs
  // The JIT tier, if it compiled: phases compiled, time taken, what it left
  // to the interpreter.
  bool jit_compiled = false;
  int native_phases = 0;
  std::vector<std::string> native_steps;  // the fixed-step methods stepped natively
  // The run values the native step's DERIVATIVE was made for ("NC = 10,
  // NM1 = 9", docs/performance.md): a run with others calls the general one.
  std::string jit_step_made_for;
  double jit_seconds = 0.0;  // compiling, or loading from the code cache
  std::vector<std::string> jit_fallbacks;
  // The code cache (docs/performance.md): objects (the phases, each native
  // step) loaded from it and compiled; its directory, "" if it was off.
  int jit_objects_loaded = 0;
  int jit_objects_compiled = 0;
  std::string jit_cache_directory;
  // Tier::Auto compiles on a second thread and switches at an accepted
  // point: the evaluation native code ran from (0 when it ran from the
  // start, -1 if never), and whether the job ended with the compile unused.
  long long jit_native_from = -1;
  bool jit_unfinished = false;
};

}  // namespace intgrl
