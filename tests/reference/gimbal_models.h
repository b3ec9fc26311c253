// gimbal_models.h: the model classes of the hand-written reference
// simulation (gimbal_reference.cpp), in a header of their own so that the
// benchmarks (tests/bench) can time one DERIVATIVE evaluation of the
// hand-written model against intgrl's compiled code. The code is the
// reference's, unchanged: see gimbal_reference.cpp for how it is driven.
// Internal to tests/: not part of intgrl.

#ifndef INTGRL_TESTS_REFERENCE_GIMBAL_MODELS_H_
#define INTGRL_TESTS_REFERENCE_GIMBAL_MODELS_H_

#include <cmath>
#include <vector>

#include "gimbal_reference.h"

namespace intgrl::reference {

// The listings use PI without defining it. This literal is the value that
// intgrl predefines, so it is not M_PI.
constexpr double kPi = 3.14159265358979;

// What both appendices compute the same way: the geometry (INITIAL), the
// target's motion and the command (the DYNAMIC statements outside
// DERIVATIVE), the bearing's slider-and-spring friction on TH and the
// gimbal's equation of motion. Each statement is the listing's, in its
// order and with its parentheses, so the arithmetic is the same bit for bit.
class GimbalPlant {
 public:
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

 protected:
  GimbalPlant(const GimbalParams& p, Input input) : p_(p), input_(input) {}

  // The INITIAL statements both listings share; the listing's other
  // variables start at 0 (their initialisers below).
  void InitialGeometry() {
    r_ = std::sqrt(p_.y0 * p_.y0 + p_.z0 * p_.z0);  // R = SQRT(Y0**2+Z0**2)
    ph_ = std::acos(p_.y0 / r_);                    // PH = ACOS(Y0/R)
    k2_ = std::sqrt(8.0 * p_.im * p_.k1);           // K2 = SQRT(8*IM*K1)
    thdot_ = thd0_;                                 // THDOT = INTGRL(THD0,...)
    th_ = th0_;                                     // TH = INTGRL(TH0,...)
  }

  // The bearing friction on TH: the slider THS follows TH within DELTA.
  void BearingFriction() {
    therr_ = th_ - ths_;                                    // THERR = TH-THS
    f_ = p_.mu * (therr_) / p_.delta;                       // F = MU*(THERR)/DELTA
    // IF ((ABS(F)).LT.MU) THS = THS: a no-op, because THS keeps its value.
    if ((std::abs(f_)) > p_.mu) {                           // IF ((ABS(F)).GT.MU)
      ths_ = th_ - p_.delta * f_ / std::abs(f_);            //   THS = TH-DELTA*F/ABS(F)
    }
  }

  // TH2DOT = (TX-F-SM*Z2DOT*R*(COS(TH)*COS(PH)-SIN(TH)*SIN(PH)))/(IM+SM*R**2)
  void GimbalAcceleration() {
    th2dot_ = (tx_ - f_ -
               p_.sm * z2dot_ * r_ *
                   (std::cos(th_) * std::cos(ph_) - std::sin(th_) * std::sin(ph_))) /
              (p_.im + p_.sm * (r_ * r_));
  }

  void RecordPlant(Sample& s) const {
    s.time = time_;
    s.tx = tx_;
    s.f = f_;
    s.thcom = thcom_;
    s.th = th_;
    s.thdot = thdot_;
    s.the = the_;
    s.therr = therr_;
    s.ths = ths_;
  }

  const GimbalParams p_;
  const Input input_;

  // The listing's variables (COMMON storage).
  double time_ = 0.0;
  double r_ = 0.0, ph_ = 0.0, k2_ = 0.0;
  double t1_ = 0.0, z2dot_ = 0.0, thcom_ = 0.0;
  double f_ = 0.0, th_ = 0.0, th0_ = 0.0, thd0_ = 0.0, thdot_ = 0.0;
  double the_ = 0.0, the0_ = 0.0, therr_ = 0.0, ths_ = 0.0;
  double tx_ = 0.0, th2dot_ = 0.0;
};

// Appendix A: PD / PID control of a single gimbal with a Coulomb-like
// ("slider and spring") bearing friction model.
class AppendixAModel : public GimbalPlant {
 public:
  // States, in order: THDOT, TH, Y.

  AppendixAModel(const GimbalParams& p, Control control, Input input)
      : GimbalPlant(p, input), control_(control) {}

  // INITIAL. It returns the initial values of the integrators in state order.
  std::vector<double> Initial() {
    InitialGeometry();
    y_ = the0_;  // Y = INTGRL(THE0,...)
    return {thd0_, th0_, the0_};
  }

  // DERIVATIVE, NOSORT. `y` holds the stage states, and `dydt` gets their
  // derivatives.
  void Derivative(double time, const double* y, double* dydt) {
    time_ = time;
    thdot_ = y[0];
    th_ = y[1];
    y_ = y[2];

    BearingFriction();
    the_ = thcom_ - th_;                                    // THE = THCOM-TH
    if (control_ == Control::kPD) {
      tx_ = p_.k1 * (the_) - k2_ * (thdot_);                // TX = K1*(THE)-K2*(THDOT)
    } else {
      tx_ = p_.k1 * (the_) - k2_ * thdot_ + (p_.k1 / p_.ti) * y_;  // TX = K1*(THE)-K2*THDOT+(K1/TI)*Y
    }
    GimbalAcceleration();

    dydt[0] = th2dot_;  // THDOT = INTGRL(THD0,TH2DOT)
    dydt[1] = thdot_;   // TH    = INTGRL(TH0,THDOT)
    dydt[2] = the_;     // Y     = INTGRL(THE0,THE)
  }

  Sample Record() const {
    Sample s;
    RecordPlant(s);
    s.y = y_;
    return s;
  }

 private:
  const Control control_;
  double y_ = 0.0;
};

// Appendix B: model-reference ("prediction correction") control. A
// second-order reference model with its own friction model (X, XDOT, XS)
// predicts the torque, and that is corrected by feedback on X-TH and
// XDOT-THDOT.
class AppendixBModel : public GimbalPlant {
 public:
  // States, in order: THDOT, TH, X, XDOT.

  AppendixBModel(const GimbalParams& p, Input input) : GimbalPlant(p, input) {}

  std::vector<double> Initial() {
    InitialGeometry();
    g2_ = std::sqrt(8.0 * p_.im * p_.g1);  // G2 = SQRT(8*IM*G1)
    x_ = x0_;                              // X = INTGRL(X0,...)
    xdot_ = xdot0_;                        // XDOT = INTGRL(XDOT0,...)
    return {thd0_, th0_, x0_, xdot0_};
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

    BearingFriction();
    the_ = thcom_ - th_;                                    // THE = THCOM-TH
    tx_ = txpred_ + p_.k1 * (x_ - th_) + k2_ * (xdot_ - thdot_);  // TX = TXPRED+K1*(X-TH)+K2*(XDOT-THDOT)
    if (tx_ > 55.0) tx_ = 55.0;                             // IF (TX.GT.55.0) TX=55.0
    GimbalAcceleration();

    dydt[0] = th2dot_;  // THDOT = INTGRL(THD0,TH2DOT)
    dydt[1] = thdot_;   // TH    = INTGRL(TH0,THDOT)
    dydt[2] = xdot_;    // X     = INTGRL(X0,XDOT)
    dydt[3] = x2dot_;   // XDOT  = INTGRL(XDOT0,X2DOT)
  }

  Sample Record() const {
    Sample s;
    RecordPlant(s);
    s.txpred = txpred_;
    s.x = x_;
    s.xdot = xdot_;
    s.xs = xs_;
    return s;
  }

 private:
  double g2_ = 0.0;
  double x_ = 0.0, x0_ = 0.0, xdot_ = 0.0, xdot0_ = 0.0, x2dot_ = 0.0, xs_ = 0.0;
  double u_ = 0.0, fm_ = 0.0, txpred_ = 0.0;
};

}  // namespace intgrl::reference

#endif  // INTGRL_TESTS_REFERENCE_GIMBAL_MODELS_H_
