// Margins and bandwidth: crossings on the grid, refined on G itself.
#include "runtime/analysis/loop_margins.h"

#include <cmath>
#include <functional>
#include <numbers>

namespace intgrl::analysis {
namespace {

constexpr double kBandwidthDrop = 3.0;  // dB, MATLAB's default

// The frequency in [fa, fb] where h changes sign (h(fa) and h(fb) differ in
// sign), by bisection in log f.
double Bisect(const std::function<double(double)>& h, double fa, double fb) {
  double la = std::log(fa), lb = std::log(fb);
  const bool a_negative = h(fa) < 0.0;
  for (int k = 0; k < 200 && lb - la > 1e-13; ++k) {
    const double lm = 0.5 * (la + lb);
    ((h(std::exp(lm)) < 0.0) == a_negative ? la : lb) = lm;
  }
  return std::exp(0.5 * (la + lb));
}

double Omega(double hz) { return 2.0 * std::numbers::pi * hz; }

void FindPhaseMargin(const LinearModel& model, std::size_t u, std::size_t y,
                     const std::vector<FrequencyPoint>& r, LoopMargins& out) {
  auto db = [&](double hz) { return 20.0 * std::log10(std::abs(TransferAt(model, u, y, Omega(hz)))); };
  for (std::size_t k = 0; k + 1 < r.size(); ++k) {
    if ((r[k].magnitude_db < 0.0) == (r[k + 1].magnitude_db < 0.0)) continue;
    const double hz = Bisect(db, r[k].hz, r[k + 1].hz);
    const double phase = PhaseNear(TransferAt(model, u, y, Omega(hz)), r[k].phase_deg);
    double margin = std::fmod(180.0 + phase, 360.0);
    if (margin > 180.0) margin -= 360.0;
    if (margin <= -180.0) margin += 360.0;
    if (!out.phase || std::fabs(margin) < std::fabs(out.phase->value)) out.phase = Margin{hz, margin};
  }
}

void FindGainMargin(const LinearModel& model, std::size_t u, std::size_t y,
                    const std::vector<FrequencyPoint>& r, LoopMargins& out) {
  for (std::size_t k = 0; k + 1 < r.size(); ++k) {
    // The lowest -180 + 360 m line at or above the lower of the two points'
    // unwrapped phases: crossed if it is not above the higher one.
    const double lo = std::min(r[k].phase_deg, r[k + 1].phase_deg), hi = std::max(r[k].phase_deg, r[k + 1].phase_deg);
    const double line = -180.0 + 360.0 * std::ceil((lo + 180.0) / 360.0);
    if (lo == hi || line > hi) continue;
    const double near = r[k].phase_deg;
    auto h = [&](double hz) { return PhaseNear(TransferAt(model, u, y, Omega(hz)), near) - line; };
    const double hz = Bisect(h, r[k].hz, r[k + 1].hz);
    const double margin = -20.0 * std::log10(std::abs(TransferAt(model, u, y, Omega(hz))));
    if (!out.gain || margin < out.gain->value) out.gain = Margin{hz, margin};
  }
}

// |G(0)| in dB, or none when A is singular or G(0) is 0.
std::optional<double> DcGainDb(const LinearModel& model, std::size_t u, std::size_t y) {
  const auto ui = static_cast<Eigen::Index>(u), yi = static_cast<Eigen::Index>(y);
  double g0 = model.d(yi, ui);
  if (model.a.rows() > 0) {
    Eigen::FullPivLU<Eigen::MatrixXd> lu(model.a);
    if (!lu.isInvertible()) return std::nullopt;
    g0 -= (model.c.row(yi) * lu.solve(model.b.col(ui)))(0);
  }
  if (g0 == 0.0 || !std::isfinite(g0)) return std::nullopt;
  return 20.0 * std::log10(std::fabs(g0));
}

void FindBandwidth(const LinearModel& model, std::size_t u, std::size_t y,
                   const std::vector<FrequencyPoint>& r, LoopMargins& out) {
  out.dc_gain_db = DcGainDb(model, u, y);
  if (!out.dc_gain_db || r.empty()) return;
  const double threshold = *out.dc_gain_db - kBandwidthDrop;
  if (r.front().magnitude_db < threshold) {
    out.bandwidth_below_range = true;
    return;
  }
  auto h = [&](double hz) {
    return 20.0 * std::log10(std::abs(TransferAt(model, u, y, Omega(hz)))) - threshold;
  };
  for (std::size_t k = 0; k + 1 < r.size(); ++k) {
    if (r[k + 1].magnitude_db < threshold) {
      out.bandwidth_hz = Bisect(h, r[k].hz, r[k + 1].hz);
      return;
    }
  }
}

}  // namespace

LoopMargins FindMargins(const LinearModel& model, std::size_t input, std::size_t output,
                        const std::vector<FrequencyPoint>& response) {
  LoopMargins out;
  FindPhaseMargin(model, input, output, response, out);
  FindGainMargin(model, input, output, response, out);
  FindBandwidth(model, input, output, response, out);
  return out;
}

}  // namespace intgrl::analysis
