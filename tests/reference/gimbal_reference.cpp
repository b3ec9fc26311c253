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

#include <algorithm>
#include <cmath>
#include <cstddef>
#include <limits>
#include <vector>

namespace intgrl::reference {
namespace {

// The listings use PI without defining it. This literal is the value that
// intgrl predefines, so it is not M_PI.
constexpr double kPi = 3.14159265358979;

// Appendix A: PD / PID control of a single gimbal with a Coulomb-like
// ("slider and spring") bearing friction model.
class AppendixAModel {
 public:
  // States, in order: THDOT, TH, Y.

  AppendixAModel(const GimbalParams& p, Control control, Input input)
      : p_(p), control_(control), input_(input) {}

  // INITIAL. It returns the initial values of the integrators in state order.
  std::vector<double> Initial() {
    r_ = std::sqrt(p_.y0 * p_.y0 + p_.z0 * p_.z0);  // R = SQRT(Y0**2+Z0**2)
    ph_ = std::acos(p_.y0 / r_);                    // PH = ACOS(Y0/R)
    k2_ = std::sqrt(8.0 * p_.im * p_.k1);           // K2 = SQRT(8*IM*K1)
    f_ = 0.0;
    th_ = 0.0;
    th0_ = 0.0;
    thd0_ = 0.0;
    thdot_ = 0.0;
    the_ = 0.0;
    the0_ = 0.0;
    therr_ = 0.0;
    ths_ = 0.0;
    // THDOT = INTGRL(THD0,...), TH = INTGRL(TH0,...), Y = INTGRL(THE0,...)
    thdot_ = thd0_;
    th_ = th0_;
    y_ = the0_;
    return {thd0_, th0_, the0_};
  }

  // The DYNAMIC statements outside DERIVATIVE, run once at each step's start.
  void Dynamic(double time) {
    time_ = time;
    t1_ = time_ - 4.0 * p_.tau1;                            // T1 = TIME-4.0*TAU1
    z2dot_ = p_.zm * (1.0 - std::exp(-time_ / p_.tau1));    // Z2DOT = ZM*(1.0-EXP(-TIME/TAU1))
    if (time_ > (4.0 * p_.tau1)) {                          // IF (TIME.GT.(4.0*TAU1)) THEN
      z2dot_ = p_.zm * std::exp(-t1_ / p_.tau2);            //   Z2DOT = ZM*EXP(-T1/TAU2)
    }
    if (input_ == Input::kSine) {
      thcom_ = p_.thmax * std::sin(2.0 * kPi * time_ / p_.period);  // THCOM=THMAX*SIN(2*PI*TIME/PERIOD)
    } else {
      thcom_ = p_.thmax;                                    // THCOM=THMAX
    }
  }

  // DERIVATIVE, NOSORT. `y` holds the stage states, and `dydt` gets their
  // derivatives.
  void Derivative(double time, const double* y, double* dydt) {
    time_ = time;
    thdot_ = y[0];
    th_ = y[1];
    y_ = y[2];

    therr_ = th_ - ths_;                                    // THERR = TH-THS
    f_ = p_.mu * (therr_) / p_.delta;                       // F = MU*(THERR)/DELTA
    // IF ((ABS(F)).LT.MU) THS = THS: a no-op, because THS keeps its value.
    if ((std::abs(f_)) > p_.mu) {                           // IF ((ABS(F)).GT.MU)
      ths_ = th_ - p_.delta * f_ / std::abs(f_);            //   THS = TH-DELTA*F/ABS(F)
    }
    the_ = thcom_ - th_;                                    // THE = THCOM-TH
    if (control_ == Control::kPD) {
      tx_ = p_.k1 * (the_) - k2_ * (thdot_);                // TX = K1*(THE)-K2*(THDOT)
    } else {
      tx_ = p_.k1 * (the_) - k2_ * thdot_ + (p_.k1 / p_.ti) * y_;  // TX = K1*(THE)-K2*THDOT+(K1/TI)*Y
    }
    // TH2DOT = (TX-F-SM*Z2DOT*R*(COS(TH)*COS(PH)-SIN(TH)*SIN(PH)))/(IM+SM*R**2)
    th2dot_ = (tx_ - f_ -
               p_.sm * z2dot_ * r_ *
                   (std::cos(th_) * std::cos(ph_) - std::sin(th_) * std::sin(ph_))) /
              (p_.im + p_.sm * (r_ * r_));

    dydt[0] = th2dot_;  // THDOT = INTGRL(THD0,TH2DOT)
    dydt[1] = thdot_;   // TH    = INTGRL(TH0,THDOT)
    dydt[2] = the_;     // Y     = INTGRL(THE0,THE)
  }

  Sample Record() const {
    Sample s;
    s.time = time_;
    s.tx = tx_;
    s.f = f_;
    s.thcom = thcom_;
    s.th = th_;
    s.thdot = thdot_;
    s.the = the_;
    s.therr = therr_;
    s.ths = ths_;
    s.y = y_;
    return s;
  }

 private:
  const GimbalParams p_;
  const Control control_;
  const Input input_;

  // The listing's variables (COMMON storage).
  double time_ = 0.0;
  double r_ = 0.0, ph_ = 0.0, k2_ = 0.0;
  double t1_ = 0.0, z2dot_ = 0.0, thcom_ = 0.0;
  double f_ = 0.0, th_ = 0.0, th0_ = 0.0, thd0_ = 0.0, thdot_ = 0.0;
  double the_ = 0.0, the0_ = 0.0, therr_ = 0.0, ths_ = 0.0;
  double tx_ = 0.0, th2dot_ = 0.0, y_ = 0.0;
};

// Appendix B: model-reference ("prediction correction") control. A
// second-order reference model with its own friction model (X, XDOT, XS)
// predicts the torque, and that is corrected by feedback on X-TH and
// XDOT-THDOT.
class AppendixBModel {
 public:
  // States, in order: THDOT, TH, X, XDOT.

  AppendixBModel(const GimbalParams& p, Input input) : p_(p), input_(input) {}

  std::vector<double> Initial() {
    r_ = std::sqrt(p_.y0 * p_.y0 + p_.z0 * p_.z0);  // R = SQRT(Y0**2+Z0**2)
    ph_ = std::acos(p_.y0 / r_);                    // PH = ACOS(Y0/R)
    k2_ = std::sqrt(8.0 * p_.im * p_.k1);           // K2 = SQRT(8*IM*K1)
    g2_ = std::sqrt(8.0 * p_.im * p_.g1);           // G2 = SQRT(8*IM*G1)
    f_ = 0.0;
    th_ = 0.0;
    th0_ = 0.0;
    thd0_ = 0.0;
    thdot_ = 0.0;
    the_ = 0.0;
    the0_ = 0.0;
    therr_ = 0.0;
    ths_ = 0.0;
    x_ = 0.0;
    x0_ = 0.0;
    xdot_ = 0.0;
    xdot0_ = 0.0;
    x2dot_ = 0.0;
    xs_ = 0.0;
    // THDOT = INTGRL(THD0,...), TH = INTGRL(TH0,...), X = INTGRL(X0,...),
    // XDOT = INTGRL(XDOT0,...)
    thdot_ = thd0_;
    th_ = th0_;
    x_ = x0_;
    xdot_ = xdot0_;
    return {thd0_, th0_, x0_, xdot0_};
  }

  void Dynamic(double time) {
    time_ = time;
    t1_ = time_ - 4.0 * p_.tau1;                            // T1 = TIME-4.0*TAU1
    z2dot_ = p_.zm * (1.0 - std::exp(-time_ / p_.tau1));    // Z2DOT = ZM*(1.0-EXP(-TIME/TAU1))
    if (time_ > (4.0 * p_.tau1)) {                          // IF (TIME.GT.(4.0*TAU1)) THEN
      z2dot_ = p_.zm * std::exp(-t1_ / p_.tau2);            //   Z2DOT = ZM*EXP(-T1/TAU2)
    }
    if (input_ == Input::kSine) {
      thcom_ = p_.thmax * std::sin(2.0 * kPi * time_ / p_.period);  // THCOM=THMAX*SIN(2*PI*TIME/PERIOD)
    } else {
      thcom_ = p_.thmax;                                    // THCOM=THMAX
    }
  }

  void Derivative(double time, const double* y, double* dydt) {
    time_ = time;
    thdot_ = y[0];
    th_ = y[1];
    x_ = y[2];
    xdot_ = y[3];

    u_ = (thcom_ - x_) * p_.g1 - g2_ * xdot_;               // U = (THCOM-X)*G1-G2*XDOT
    x2dot_ = u_ / (p_.im + p_.sm * (r_ * r_));              // X2DOT = U/(IM+SM*R**2)
    fm_ = p_.mum / p_.deltam * (x_ - xs_);                  // FM = MUM/DELTAM*(X-XS)
    // IF ((ABS(FM)).LT.MUM) XS = XS: a no-op, because XS keeps its value.
    if ((std::abs(fm_)) > p_.mum) {                         // IF ((ABS(FM)).GT.MUM)
      xs_ = x_ - p_.deltam * fm_ / std::abs(fm_);           //   XS = X-DELTAM*FM/ABS(FM)
    }
    txpred_ = u_ + fm_;                                     // TXPRED = U+FM

    therr_ = th_ - ths_;                                    // THERR = TH-THS
    f_ = p_.mu * (therr_) / p_.delta;                       // F = MU*(THERR)/DELTA
    // IF ((ABS(F)).LT.MU) THS = THS: a no-op, because THS keeps its value.
    if ((std::abs(f_)) > p_.mu) {                           // IF ((ABS(F)).GT.MU)
      ths_ = th_ - p_.delta * f_ / std::abs(f_);            //   THS = TH-DELTA*F/ABS(F)
    }

    the_ = thcom_ - th_;                                    // THE = THCOM-TH
    tx_ = txpred_ + p_.k1 * (x_ - th_) + k2_ * (xdot_ - thdot_);  // TX = TXPRED+K1*(X-TH)+K2*(XDOT-THDOT)
    if (tx_ > 55.0) tx_ = 55.0;                             // IF (TX.GT.55.0) TX=55.0
    // TH2DOT = (TX-F-SM*Z2DOT*R*(COS(TH)*COS(PH)-SIN(TH)*SIN(PH)))/(IM+SM*R**2)
    th2dot_ = (tx_ - f_ -
               p_.sm * z2dot_ * r_ *
                   (std::cos(th_) * std::cos(ph_) - std::sin(th_) * std::sin(ph_))) /
              (p_.im + p_.sm * (r_ * r_));

    dydt[0] = th2dot_;  // THDOT = INTGRL(THD0,TH2DOT)
    dydt[1] = thdot_;   // TH    = INTGRL(TH0,THDOT)
    dydt[2] = xdot_;    // X     = INTGRL(X0,XDOT)
    dydt[3] = x2dot_;   // XDOT  = INTGRL(XDOT0,X2DOT)
  }

  Sample Record() const {
    Sample s;
    s.time = time_;
    s.tx = tx_;
    s.txpred = txpred_;
    s.f = f_;
    s.thcom = thcom_;
    s.th = th_;
    s.thdot = thdot_;
    s.the = the_;
    s.therr = therr_;
    s.ths = ths_;
    s.x = x_;
    s.xdot = xdot_;
    s.xs = xs_;
    return s;
  }

 private:
  const GimbalParams p_;
  const Input input_;

  double time_ = 0.0;
  double r_ = 0.0, ph_ = 0.0, k2_ = 0.0, g2_ = 0.0;
  double t1_ = 0.0, z2dot_ = 0.0, thcom_ = 0.0;
  double f_ = 0.0, th_ = 0.0, th0_ = 0.0, thd0_ = 0.0, thdot_ = 0.0;
  double the_ = 0.0, the0_ = 0.0, therr_ = 0.0, ths_ = 0.0;
  double x_ = 0.0, x0_ = 0.0, xdot_ = 0.0, xdot0_ = 0.0, x2dot_ = 0.0, xs_ = 0.0;
  double u_ = 0.0, fm_ = 0.0, txpred_ = 0.0, tx_ = 0.0, th2dot_ = 0.0;
};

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
