// The 1-D heat equation of examples/heat/heat.csmp written by hand, the
// program intgrl's run of that listing is timed against (tests/bench/heat_bench.sh,
// docs/performance.md, "Large models").
//
//   u' = K u'' on 0 < x < XL, u = 0 at both ends, NC interior points
//   x_i = i*dx, dx = XL/(NC+1), u_i(0) = sin(pi x_i / XL),
//   u_i' = R*((u_{i-1} - 2 u_i) + u_{i+1}), R = K/dx^2
//
// rk5: Butcher's six-stage fifth-order Runge-Kutta (the tableau of
// runtime/methods/tableau.cpp's RK5), fixed step DELT, each stage's sum from
// zero in stage order, as an engineer would write the loop nest.
// bdf: SUNDIALS CVODE, BDF with Newton iteration and the band linear solver
// (SUNBandMatrix with bandwidths 1 and 1, SUNLinSol_Band, CVODE's own
// difference-quotient band Jacobian), tolerances RELERR*|u| + ABSERR, the
// largest step DELMAX (FINTIM if not given), run to FINTIM in CV_NORMAL mode.
//
// Usage: heat_reference NC rk5 FINTIM DELT
//        heat_reference NC bdf FINTIM RELERR ABSERR [DELMAX]
// Prints u_1 at FINTIM, the number of steps and of right-hand sides.
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <vector>

#include <cvode/cvode.h>
#include <nvector/nvector_serial.h>
#include <sundials/sundials_context.h>
#include <sunlinsol/sunlinsol_band.h>
#include <sunmatrix/sunmatrix_band.h>

namespace {

constexpr double kPi = 3.14159265358979;  // intgrl's PI
constexpr double kK = 1.0, kXl = 1.0;

struct Heat {
  long n;
  double r;
  long evaluations = 0;
  void Rates(const double* u, double* udot) {
    ++evaluations;
    udot[0] = r * (u[1] - 2.0 * u[0]);
    for (long i = 1; i < n - 1; ++i) udot[i] = r * ((u[i - 1] - 2.0 * u[i]) + u[i + 1]);
    udot[n - 1] = r * (u[n - 2] - 2.0 * u[n - 1]);
  }
};

std::vector<double> Start(long n) {
  const double dx = kXl / static_cast<double>(n + 1);
  std::vector<double> u(static_cast<std::size_t>(n));
  for (long i = 0; i < n; ++i) u[i] = std::sin(kPi * static_cast<double>(i + 1) * dx / kXl);
  return u;
}

int RunRk5(Heat& heat, double fintim, double delt) {
  static const double c[6] = {0.0, 0.25, 0.25, 0.5, 0.75, 1.0};
  static const double a[6][5] = {{},
                                 {0.25},
                                 {0.125, 0.125},
                                 {0.0, -0.5, 1.0},
                                 {3.0 / 16.0, 0.0, 0.0, 9.0 / 16.0},
                                 {-3.0 / 7.0, 2.0 / 7.0, 12.0 / 7.0, -12.0 / 7.0, 8.0 / 7.0}};
  static const double b[6] = {7.0 / 90.0, 0.0, 32.0 / 90.0, 12.0 / 90.0, 32.0 / 90.0, 7.0 / 90.0};
  (void)c;  // the model does not read TIME
  const long n = heat.n;
  std::vector<double> u = Start(n), y(u.size()), k(6 * u.size());
  const long steps = std::lround(fintim / delt);
  for (long s = 0; s < steps; ++s) {
    heat.Rates(u.data(), &k[0]);
    for (int i = 1; i < 6; ++i) {
      for (long q = 0; q < n; ++q) {
        double acc = 0.0;
        for (int j = 0; j < i; ++j) acc += a[i][j] * k[j * n + q];
        y[q] = u[q] + delt * acc;
      }
      heat.Rates(y.data(), &k[i * n]);
    }
    for (long q = 0; q < n; ++q) {
      double acc = 0.0;
      for (int j = 0; j < 6; ++j) acc += b[j] * k[j * n + q];
      u[q] = u[q] + delt * acc;
    }
  }
  std::printf("u1 %.17g steps %ld evaluations %ld\n", u[0], steps, heat.evaluations);
  return 0;
}

int Rhs(sunrealtype, N_Vector y, N_Vector ydot, void* user) {
  static_cast<Heat*>(user)->Rates(N_VGetArrayPointer(y), N_VGetArrayPointer(ydot));
  return 0;
}

int RunBdf(Heat& heat, double fintim, double relerr, double abserr, double delmax) {
  SUNContext ctx = nullptr;
  if (SUNContext_Create(nullptr, &ctx) != 0) return 70;
  const auto n = static_cast<sunindextype>(heat.n);
  N_Vector y = N_VNew_Serial(n, ctx);
  std::vector<double> u = Start(heat.n);
  std::memcpy(N_VGetArrayPointer(y), u.data(), u.size() * sizeof(double));
  void* cv = CVodeCreate(CV_BDF, ctx);
  SUNMatrix a = SUNBandMatrix(n, 1, 1, ctx);
  SUNLinearSolver ls = SUNLinSol_Band(y, a, ctx);
  if (CVodeInit(cv, Rhs, 0.0, y) < 0 || CVodeSetUserData(cv, &heat) < 0 ||
      CVodeSStolerances(cv, relerr, abserr) < 0 || CVodeSetMaxStep(cv, delmax) < 0 ||
      CVodeSetMaxNumSteps(cv, 100000000) < 0 || CVodeSetLinearSolver(cv, ls, a) < 0) {
    return 70;
  }
  double t = 0.0;
  int flag = CVode(cv, fintim, y, &t, CV_NORMAL);
  long steps = 0, rhs = 0, lin_rhs = 0, jacobians = 0;
  CVodeGetNumSteps(cv, &steps);
  CVodeGetNumRhsEvals(cv, &rhs);
  CVodeGetNumLinRhsEvals(cv, &lin_rhs);
  CVodeGetNumJacEvals(cv, &jacobians);
  std::printf("u1 %.17g steps %ld evaluations %ld (rhs %ld, jacobian %ld in %ld jacobians) flag %d\n",
              N_VGetArrayPointer(y)[0], steps, heat.evaluations, rhs, lin_rhs, jacobians, flag);
  SUNLinSolFree(ls);
  SUNMatDestroy(a);
  CVodeFree(&cv);
  N_VDestroy(y);
  SUNContext_Free(&ctx);
  return flag < 0 ? 70 : 0;
}

}  // namespace

int main(int argc, char** argv) {
  if (argc < 5) {
    std::fprintf(stderr, "usage: heat_reference NC rk5 FINTIM DELT | heat_reference NC bdf FINTIM RELERR ABSERR [DELMAX]\n");
    return 64;
  }
  Heat heat;
  heat.n = std::atol(argv[1]);
  if (heat.n < 2) return 64;
  const double dx = kXl / static_cast<double>(heat.n + 1);
  heat.r = kK / (dx * dx);
  const double fintim = std::atof(argv[3]);
  if (std::strcmp(argv[2], "rk5") == 0) return RunRk5(heat, fintim, std::atof(argv[4]));
  if (std::strcmp(argv[2], "bdf") == 0 && argc >= 6) {
    return RunBdf(heat, fintim, std::atof(argv[4]), std::atof(argv[5]), argc >= 7 ? std::atof(argv[6]) : fintim);
  }
  std::fprintf(stderr, "heat_reference: the method is rk5 or bdf\n");
  return 64;
}
