// gimbal_check.cpp: runs the hand-written gimbal reference simulation
// (gimbal_reference.h) on the cases that chapter IV of the thesis reports
// numbers for, and prints each computed value next to the thesis value. It
// is a quick check that the reference model reproduces the thesis, and so
// that its semantics (DYNAMIC held per step, NOSORT DERIVATIVE run at every
// stage, RK5 fixed step) are the ones the thesis needs. For information it
// also prints the value under RK4. It is not part of the build yet. Build it
// by hand, from the repository root:
//   g++ -std=c++20 -O2 -ffp-contract=off
//       tests/reference/gimbal_reference.cpp
//       tests/reference/gimbal_check.cpp -o /tmp/gimbal_check
// (type this as one command line).

#include <cmath>
#include <cstdio>
#include <functional>
#include <string>
#include <vector>

#include "gimbal_reference.h"

namespace {

using intgrl::reference::Control;
using intgrl::reference::GimbalParams;
using intgrl::reference::Input;
using intgrl::reference::Method;
using intgrl::reference::RunControl;
using intgrl::reference::Sample;

// One line of the table. `compute` maps an integration method to the
// computed quantity. A NaN thesis value means the thesis gives no number.
struct CheckCase {
  std::string label;
  double thesis;
  std::function<double(Method)> compute;
};

GimbalParams Ideal() {
  GimbalParams p;
  p.mu = 0.0;
  p.sm = 0.0;
  return p;
}

GimbalParams WithMu(double mu) {
  GimbalParams p;
  p.mu = mu;
  return p;
}

GimbalParams WithK1(double k1) {
  GimbalParams p;
  p.k1 = k1;
  return p;
}

GimbalParams WithK1G1(double k1, double g1) {
  GimbalParams p;
  p.k1 = k1;
  p.g1 = g1;
  return p;
}

// The Appendix A run control with the SAVE grid (0.001) as output grid.
RunControl SaveGridA() {
  RunControl run = RunControl::AppendixA();
  run.prdel = 0.001;
  return run;
}

}  // namespace

int main() {
  namespace ref = intgrl::reference;
  const double kNoValue = std::nan("");

  std::vector<CheckCase> cases = {
      {"A PD  step  MU=0.1 K1=15  steady-state err", 0.00667,
       [](Method m) {
         return ref::SteadyStateError(
             ref::SimulateAppendixA(WithMu(0.1), Control::kPD, Input::kStep, m));
       }},
      {"A PD  step  MU=0.2 K1=15  steady-state err", 0.01333,
       [](Method m) {
         return ref::SteadyStateError(
             ref::SimulateAppendixA(WithMu(0.2), Control::kPD, Input::kStep, m));
       }},
      {"A PD  step  MU=0.3 K1=15  steady-state err", 0.02000,
       [](Method m) {
         return ref::SteadyStateError(
             ref::SimulateAppendixA(WithMu(0.3), Control::kPD, Input::kStep, m));
       }},
      {"A PD  step  ideal (MU=0,SM=0) rise 95% (print)", 0.12,
       [](Method m) {
         return ref::RiseTime95(
             ref::SimulateAppendixA(Ideal(), Control::kPD, Input::kStep, m));
       }},
      {"A PD  step  ideal rise 95% (SAVE grid, interp.)", 0.12,
       [](Method m) {
         return ref::RiseTime95Interpolated(ref::SimulateAppendixA(
             Ideal(), Control::kPD, Input::kStep, m, SaveGridA()));
       }},
      {"A PID step  TI=1 MU=0.3 steady-state err", 0.00424,
       [](Method m) {
         return ref::SteadyStateError(
             ref::SimulateAppendixA(WithMu(0.3), Control::kPID, Input::kStep, m));
       }},
      {"A PID step  TI=1 MU=0.3 rise 95% (print)", 0.24,
       [](Method m) {
         return ref::RiseTime95(
             ref::SimulateAppendixA(WithMu(0.3), Control::kPID, Input::kStep, m));
       }},
      {"A PID step  TI=1 MU=0.1 overshoot", 0.00188,
       [](Method m) {
         return ref::Overshoot(
             ref::SimulateAppendixA(WithMu(0.1), Control::kPID, Input::kStep, m));
       }},
      {"A PID step  TI=1 MU=0.1 final TH", 0.20104,
       [](Method m) {
         return ref::SimulateAppendixA(WithMu(0.1), Control::kPID, Input::kStep, m)
             .back()
             .th;
       }},
      {"A PD  sine  ideal (MU=0,SM=0) max err", 0.12092,
       [](Method m) {
         return ref::MaxAbsError(
             ref::SimulateAppendixA(Ideal(), Control::kPD, Input::kSine, m));
       }},
      {"A PD  sine  MU=0.3 K1=15   max err", 0.12559,
       [](Method m) {
         return ref::MaxAbsError(
             ref::SimulateAppendixA(WithK1(15.0), Control::kPD, Input::kSine, m));
       }},
      {"A PD  sine  MU=0.3 K1=1000 max err", 0.01764,
       [](Method m) {
         return ref::MaxAbsError(
             ref::SimulateAppendixA(WithK1(1000.0), Control::kPD, Input::kSine, m));
       }},
      {"B     sine  K1=30 G1=30    max err (4.23)", 0.09086,
       [](Method m) {
         return ref::MaxAbsError(
             ref::SimulateAppendixB(WithK1G1(30.0, 30.0), Input::kSine, m));
       }},
      {"B     sine  K1=30 G1=500   max err (4.24)", 0.02417,
       [](Method m) {
         return ref::MaxAbsError(
             ref::SimulateAppendixB(WithK1G1(30.0, 500.0), Input::kSine, m));
       }},
      {"B     sine  K1=15 G1=500   max err (info)", kNoValue,
       [](Method m) {
         return ref::MaxAbsError(
             ref::SimulateAppendixB(WithK1G1(15.0, 500.0), Input::kSine, m));
       }},
      // The text gives "0.02417 rad and 0.01 rad as G1 increases to 500 and
      // 3000"; the 0.01 is read here as the Fig 4.25 maximum error.
      {"B     sine  K1=15 G1=3000  max err (4.25)", 0.01,
       [](Method m) {
         return ref::MaxAbsError(
             ref::SimulateAppendixB(WithK1G1(15.0, 3000.0), Input::kSine, m));
       }},
  };

  std::printf("%-48s %10s %12s %10s %12s\n", "case", "thesis", "RK5",
              "rel.diff", "RK4");
  for (const CheckCase& c : cases) {
    const double rk5 = c.compute(Method::kRk5);
    const double rk4 = c.compute(Method::kRk4);
    if (std::isnan(c.thesis)) {
      std::printf("%-48s %10s %12.6f %10s %12.6f\n", c.label.c_str(), "-", rk5,
                  "-", rk4);
    } else {
      const double rel = (rk5 - c.thesis) / c.thesis;
      std::printf("%-48s %10.5f %12.6f %+10.2e %12.6f\n", c.label.c_str(),
                  c.thesis, rk5, rel, rk4);
    }
  }

  // A short trace of the first rows of the base Appendix A case (PD, step,
  // MU=0.3) for eyeballing against an interpreter's PRINT output.
  const std::vector<Sample> rows =
      ref::SimulateAppendixA(GimbalParams{}, Control::kPD, Input::kStep);
  std::printf("\nA PD step MU=0.3 K1=15, RK5, rows: %zu\n", rows.size());
  std::printf("%6s %13s %13s %13s %13s %13s %13s\n", "TIME", "TX", "F",
              "THCOM", "TH", "THE", "THERR");
  for (std::size_t i = 0; i < rows.size(); i += 10) {
    const Sample& s = rows[i];
    std::printf("%6.2f %13.6e %13.6e %13.6e %13.6e %13.6e %13.6e\n", s.time,
                s.tx, s.f, s.thcom, s.th, s.the, s.therr);
  }
  return 0;
}
