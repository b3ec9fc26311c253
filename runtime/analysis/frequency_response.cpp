// The frequency response: G(j*omega) over a log-spaced grid.
#include "runtime/analysis/frequency_response.h"

#include <cmath>
#include <numbers>

namespace intgrl::analysis {

std::complex<double> TransferAt(const LinearModel& model, std::size_t input, std::size_t output, double omega) {
  const auto n = model.a.rows();
  const auto u = static_cast<Eigen::Index>(input), y = static_cast<Eigen::Index>(output);
  std::complex<double> g = model.d(y, u);
  if (n == 0) return g;
  Eigen::MatrixXcd m = -model.a.cast<std::complex<double>>();
  m.diagonal().array() += std::complex<double>(0.0, omega);
  const Eigen::VectorXcd z = m.partialPivLu().solve(model.b.col(u).cast<std::complex<double>>());
  return g + (model.c.row(y).cast<std::complex<double>>() * z)(0);
}

double PhaseNear(std::complex<double> g, double near) {
  const double p = std::arg(g) * 180.0 / std::numbers::pi;
  return p + 360.0 * std::round((near - p) / 360.0);
}

std::vector<FrequencyPoint> FrequencyResponse(const LinearModel& model, std::size_t input, std::size_t output,
                                              double f0, double f1, int points) {
  std::vector<FrequencyPoint> out;
  const double l0 = std::log10(f0), l1 = std::log10(f1);
  for (int k = 0; k < points; ++k) {
    FrequencyPoint p;
    p.hz = k == points - 1 ? f1 : std::pow(10.0, l0 + (l1 - l0) * k / (points - 1));
    if (k == 0) p.hz = f0;
    const std::complex<double> g = TransferAt(model, input, output, 2.0 * std::numbers::pi * p.hz);
    p.magnitude_db = 20.0 * std::log10(std::abs(g));
    if (out.empty()) {
      p.phase_deg = std::arg(g) * 180.0 / std::numbers::pi;
      if (p.phase_deg >= 180.0 - 1e-9) p.phase_deg -= 360.0;
    } else {
      p.phase_deg = PhaseNear(g, out.back().phase_deg);
    }
    out.push_back(p);
  }
  return out;
}

}  // namespace intgrl::analysis
