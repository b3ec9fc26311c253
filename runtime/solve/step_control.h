// The tunable constants of the variable-step methods, the event handling and
// the chattering detector, in one place.
//
// The notes (csmp-language.md 10.3, 11) say that CSMP's own step-control
// rules for RKS, MILNE and STIFF could not be recovered. Everything intgrl
// chose instead is a number in this struct, so that a fidelity fix found
// later (say, RKS's real doubling threshold) is a change of data here, not
// of code. docs/methods.md gives the formulas these numbers enter.
#pragma once

namespace intgrl::runtime {

struct StepControl {
  // ---- RELERR / ABSERR defaults (csmp-language.md 5.4) ----
  double default_relerr = 1.0e-4;
  double default_abserr = 1.0e-3;

  // ---- RKS: RK4 with the RK4-minus-Simpson error estimate ----
  // A step is accepted when max_i E_i / (ABSERR_i + RELERR_i*|Y_i|) <= 1,
  // E_i = |h/3*(k2_i - k3_i)|. The estimate is O(h^3), so doubling the step
  // multiplies it by about 8: the step is doubled when the ratio is below
  // 1/8. (The empirical fit of the notes doubles after every accepted step,
  // i.e. rks_double_below = 1, and scales the tolerances differently.)
  double rks_double_below = 1.0 / 8.0;
  // The first trial step of a run when the listing gives no DELT: the
  // output interval min(PRDEL, OUTDEL) (the notes' best fit), halved until
  // accepted. A DELT given on the cards or with --set is the first step.
  bool rks_first_step_is_output_interval = true;

  // ---- MILNE: Milne's predictor, Simpson's corrector, RK4 starter ----
  // Error estimate |Yc - Yp| / 29; doubled when the ratio is below 1/32
  // (the estimate is O(h^5)). With milne_extrapolate the corrected value is
  // improved by the estimate (local extrapolation, fifth order); without it
  // the method is the fourth-order one of Stenstrom's table.
  double milne_error_constant = 1.0 / 29.0;
  double milne_double_below = 1.0 / 32.0;
  // Accepted steps at one step size before a doubling is considered.
  int milne_steps_before_doubling = 4;
  bool milne_extrapolate = false;

  // ---- STIFF: TR-BDF2 (trapezoid then BDF2), Newton, numeric Jacobian ----
  double stiff_safety = 0.9;
  double stiff_max_growth = 4.0;
  double stiff_max_shrink = 0.2;
  // Newton stops when the weighted correction is below this fraction of the
  // tolerance; at most this many iterations per stage.
  double stiff_newton_tolerance = 0.03;
  int stiff_newton_iterations = 7;
  // A correction that shrinks by less than this factor per iteration counts
  // as divergence.
  double stiff_newton_divergence = 0.9;
  // Steps a Jacobian is reused for before it is recomputed anyway.
  int stiff_jacobian_max_age = 20;

  // ---- CVODE ----
  // After a re-initialisation caused by DYNAMIC's held values changing (not
  // by an event), CVODE starts again with its last step size instead of
  // estimating a new first step.
  bool cvode_reuse_step_after_input_change = true;
  // CVODE's BDF solves its Newton systems with SUNDIALS' band solver when
  // DERIVATIVE's dependencies make the Jacobian banded and narrow
  // (runtime/solve/band_structure.h); false: always the dense solver (the
  // tests compare the two).
  bool cvode_band_solver = true;

  // ---- events ----
  // Whether IMPULS(P1,P2)'s impulse times P1 + k*P2 are time events the run
  // lands on. Off: an impulse happens at the first accepted point at or
  // after its time, as the blocks' tests (tests/unit/blocks_test.cpp,
  // BlocksImpuls.OffTheGridStillOncePerPeriod) define it; a PULSE it starts
  // still lasts exactly P. On: the impulse is at its exact time (the
  // reading of the methods issue); that test then has to change.
  bool impuls_times_are_events = false;
  // A time event closer than this (relative to max(1, |t|)) to a point of
  // the DELT/output grid is taken to be at that point.
  double event_merge_tolerance = 1.0e-12;
  // FINISH: the bracketed search stops when the bracket is this narrow
  // (relative to max(1, |t|)), or after finish_max_iterations.
  double finish_time_tolerance = 1.0e-15;
  int finish_max_iterations = 200;

  // ---- stiffness and chattering diagnostics ----
  // When a variable-step method falls below DELMIN it estimates the
  // spectral radius rho of the Jacobian; if rho*DELMIN exceeds this, the
  // problem is reported as looking stiff.
  double stiff_suggestion_h_rho = 1.0;
  // A switch (the outcome of an IF in DERIVATIVE) that changes at least
  // this many times within one step counts as chattering when the step
  // fails ...
  int chatter_switches_per_step = 4;
  // ... and the run is also stopped as chattering when, over the last
  // chatter_window accepted steps, a switch changed in at least
  // chatter_window_switching of them while those steps together covered less
  // than chatter_span_fraction of DELMAX (the method is stalling).
  int chatter_window = 200;
  int chatter_window_switching = 150;
  double chatter_span_fraction = 1.0e-3;
};

// The values intgrl uses.
inline const StepControl& DefaultStepControl() {
  static const StepControl kControl;
  return kControl;
}

}  // namespace intgrl::runtime
