// The modes of a linear model: the eigenvalues of A with their damping
// ratio and natural frequency.
//
// For an eigenvalue lambda = sigma + j*omega_d:
//     natural frequency  wn = |lambda|            (rad per unit of TIME)
//     damping ratio      zeta = -sigma / |lambda|
// so that a complex pair is the roots of s^2 + 2*zeta*wn*s + wn^2 and a real
// eigenvalue -a has zeta = 1 (a stable lag) or -1 (an unstable one). An
// eigenvalue 0 (an integrator, a free rotation) has wn = 0 and no damping
// ratio (NaN). Eigen's EigenSolver does the work (the real Schur form); a
// real or imaginary part below 1e-12 times A's largest row sum is taken to
// be rounding and set to 0.
#pragma once

#include <complex>
#include <vector>

#include <Eigen/Dense>

namespace intgrl::analysis {

struct Mode {
  std::complex<double> eigenvalue;
  double damping = 0.0;            // zeta; NaN for an eigenvalue 0
  double natural_frequency = 0.0;  // wn in rad/TIME
};

// The modes of `a`, slowest (smallest wn) first; of a complex pair the one
// with the positive imaginary part first.
std::vector<Mode> Modes(const Eigen::MatrixXd& a);

}  // namespace intgrl::analysis
