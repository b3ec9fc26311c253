// Gain and phase margins and the bandwidth of a frequency response.
//
// The margins read G as the open loop of a unity negative feedback loop
// (the usual way: break the loop at the plant's input and ask for the
// response around it):
//   phase margin  180 + phase(G) at a gain crossover, |G| = 1 (0 dB);
//   gain margin   -20 log10 |G| at a phase crossover, phase(G) = -180 (mod 360).
// With several crossovers in [f0, f1] the smallest margin is reported, as
// MATLAB's `margin` does. The bandwidth is the first frequency at which |G|
// falls 3 dB below its DC gain |G(0)| = |D - C A^-1 B| (MATLAB's
// `bandwidth`); it does not exist when A is singular (an integrator: no
// finite DC gain) or G(0) = 0. Each crossing found between two grid points
// is refined by bisection in log f on G itself, to 1e-12 relative.
#pragma once

#include <optional>

#include "runtime/analysis/frequency_response.h"

namespace intgrl::analysis {

struct Margin {
  double hz = 0.0;     // where
  double value = 0.0;  // dB for the gain margin, degrees for the phase margin
};

struct LoopMargins {
  std::optional<Margin> gain;   // no phase crossover in [f0, f1]: none
  std::optional<Margin> phase;  // no gain crossover in [f0, f1]: none
  std::optional<double> dc_gain_db;
  // The bandwidth in Hz: none if there is no DC gain or |G| stays within 3
  // dB of it over [f0, f1]; below_range if it is below f0 already.
  std::optional<double> bandwidth_hz;
  bool bandwidth_below_range = false;
};

LoopMargins FindMargins(const LinearModel& model, std::size_t input, std::size_t output,
                        const std::vector<FrequencyPoint>& response);

}  // namespace intgrl::analysis
