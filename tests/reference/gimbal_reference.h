// gimbal_reference.h: a hand-written C++ simulation of the gimbal models in
// Joseph Chan's thesis (Appendix A: PD and PID control; Appendix B:
// model-reference "prediction correction" control). It does not use intgrl.
// It has two jobs. Tests use it as a second, independent computation to check
// the interpreter's numbers against. Benchmarks use it as the hand-written
// baseline that the interpreter's speed is measured against. It follows the
// DSL/VS execution semantics that the thesis numbers require (see section 9
// of docs/csmp-language.md). DYNAMIC runs once per integration step at the
// step's start time, and its values are held for every Runge-Kutta stage.
// The DERIVATIVE section is NOSORT: it runs in written order at every stage,
// and every variable keeps its value between evaluations, as FORTRAN COMMON
// does. So the friction sliders THS and XS are read before they are written,
// and an update made in one stage carries into the next stage and step.
// Expressions are evaluated in the listing's written FORTRAN order and
// association, so an interpreter that follows the same rules should agree to
// about 1e-12. Build with -ffp-contract=off so that the compiler does not fuse
// multiply-adds. Only the C++ standard library is used.

#ifndef INTGRL_TESTS_REFERENCE_GIMBAL_REFERENCE_H_
#define INTGRL_TESTS_REFERENCE_GIMBAL_REFERENCE_H_

#include <vector>

namespace intgrl::reference {

// The command signal. The listings carry both forms, and one is commented
// out with '#'.
enum class Input {
  kStep,  // THCOM = THMAX
  kSine,  // THCOM = THMAX*SIN(2*PI*TIME/PERIOD)
};

// The feedback law of Appendix A.
enum class Control {
  kPD,   // TX = K1*(THE)-K2*(THDOT)
  kPID,  // TX = K1*(THE)-K2*THDOT+(K1/TI)*Y
};

// The fixed-step integration method. Each one is a Butcher tableau (below).
enum class Method {
  kRect,  // explicit Euler (CSMP RECT)
  kRk4,   // classical 4-stage Runge-Kutta
  kRk5,   // Butcher's 6-stage fifth-order formula (the listing's METHOD RK5)
};

// An explicit Runge-Kutta tableau. a[i] holds a_{i,0..i-1}: row i has exactly
// i entries, so a[0] is empty. c[i] is the time fraction of stage i, and b
// holds the weights.
struct ButcherTableau {
  std::vector<double> c;
  std::vector<std::vector<double>> a;
  std::vector<double> b;

  int Stages() const { return static_cast<int>(b.size()); }
};

// Returns the tableau of `method`, with coefficients written as quotients of
// integers (for example 7.0/90.0).
ButcherTableau TableauFor(Method method);

// The model parameters, with the CONST and PARAM values of the listings as
// defaults. TI is not on the printed PARAM cards. The text gives 1.0 for the
// base PID case. G1, MUM and DELTAM are used only by Appendix B.
struct GimbalParams {
  // CONST cards.
  double bm = 0.0029;  // mass of the cylinder (not used in the equations)
  double sm = 0.0003;  // out-of-balance mass
  double zm = 0.0;     // maximum linear acceleration
  double im = 0.0037;  // mass moment of inertia of the cylinder
  // PARAM cards.
  double k1 = 15.0;      // torque gain constant
  double mu = 0.3;       // coefficient of friction
  double delta = 0.05;   // characteristic displacement of the friction model
  double period = 0.4;   // period of the sine input
  double thmax = 0.2;    // command amplitude (rad)
  double y0 = 0.1;       // off-centre mass position, Y direction
  double z0 = 0.2;       // off-centre mass position, Z direction
  double tau1 = 0.5;     // acceleration time constant (initial phase)
  double tau2 = 0.5;     // acceleration time constant (final phase)
  double ti = 1.0;       // PID integral time constant
  double g1 = 500.0;     // reference-model gain (Appendix B)
  double mum = 0.3;      // reference-model friction coefficient (Appendix B)
  double deltam = 0.05;  // reference-model friction displacement (Appendix B)
};

// The run control (CONTRL and PRINT cards). Outputs are taken every
// round(prdel/delt) steps. Set prdel = 0.001 to get the SAVE grid instead of
// the PRINT grid.
struct RunControl {
  double delt = 0.001;   // fixed integration step
  double fintim = 1.0;   // finish time
  double prdel = 0.01;   // output interval (PRINT 0.010)

  static RunControl AppendixA() { return RunControl{0.001, 1.0, 0.01}; }
  static RunControl AppendixB() { return RunControl{0.0001, 1.0, 0.01}; }
};

// One output row. Each value is the one right after the first DERIVATIVE
// evaluation of the step that starts at `time`, at the states y_n, so THS and
// XS already include that evaluation's update. The last row (time = FINTIM)
// comes from one extra DYNAMIC + DERIVATIVE pass at the final states. The
// fields that belong only to Appendix B (txpred, x, xdot, xs) are 0 in
// Appendix A, and y (the integral of THE) is 0 in Appendix B.
struct Sample {
  double time = 0.0;
  double tx = 0.0;      // motor torque
  double txpred = 0.0;  // predicted torque (Appendix B)
  double f = 0.0;       // bearing friction force
  double thcom = 0.0;   // command angle
  double th = 0.0;      // angular displacement
  double thdot = 0.0;   // angular velocity
  double the = 0.0;     // THCOM-TH
  double therr = 0.0;   // TH-THS
  double ths = 0.0;     // friction slider position
  double y = 0.0;       // integral of THE (Appendix A)
  double x = 0.0;       // reference-model angle (Appendix B)
  double xdot = 0.0;    // reference-model rate (Appendix B)
  double xs = 0.0;      // reference-model slider position (Appendix B)
};

// Runs the Appendix A model (PD or PID feedback) and returns the output rows
// 0, prdel, 2*prdel, ..., fintim (101 rows with the defaults).
std::vector<Sample> SimulateAppendixA(
    const GimbalParams& params, Control control, Input input,
    Method method = Method::kRk5,
    const RunControl& run = RunControl::AppendixA());

// Runs the Appendix B model-reference model. Its default step is 0.0001.
std::vector<Sample> SimulateAppendixB(
    const GimbalParams& params, Input input, Method method = Method::kRk5,
    const RunControl& run = RunControl::AppendixB());

// The largest |THCOM-TH| over the rows (the thesis's "maximum error").
double MaxAbsError(const std::vector<Sample>& samples);

// THCOM-TH at the last row (t = FINTIM). The thesis's "steady state error".
double SteadyStateError(const std::vector<Sample>& samples);

// The first row time at which TH >= 0.95*command (the thesis's rise time).
// Returns NaN if TH never gets there.
double RiseTime95(const std::vector<Sample>& samples, double command = 0.2);

// The same crossing, linearly interpolated between the two rows around it.
// Use it with rows on a fine grid (for example the SAVE grid, 0.001). It
// returns NaN if TH never gets there and samples[0].time if TH starts there.
double RiseTime95Interpolated(const std::vector<Sample>& samples,
                              double command = 0.2);

// max(TH) - command over the rows. It is negative if TH never reaches the
// command.
double Overshoot(const std::vector<Sample>& samples, double command = 0.2);

}  // namespace intgrl::reference

#endif  // INTGRL_TESTS_REFERENCE_GIMBAL_REFERENCE_H_
