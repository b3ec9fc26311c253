// The frequency response of a linear model from one input to one output.
//
//     G(s) = C_y (sI - A)^-1 B_u + D_yu,   s = j*2*pi*f
//
// with f in Hz when the listing's TIME is in seconds (in cycles per unit of
// TIME in general). Each frequency solves (sI - A) z = B_u with Eigen's
// partially pivoted LU. Frequencies are log-spaced from f0 to f1, both
// included. The phase is unwrapped: the first point's in (-180, 180] (-180
// rather than +180), each next one within 180 degrees of the one before.
#pragma once

#include <complex>
#include <cstddef>
#include <vector>

#include "runtime/analysis/linear_model.h"

namespace intgrl::analysis {

struct FrequencyPoint {
  double hz = 0.0;
  double magnitude_db = 0.0;  // 20 log10 |G|
  double phase_deg = 0.0;     // unwrapped
};

// G at angular frequency omega (rad per unit of TIME): `input` indexes
// model.inputs, `output` model.outputs. Infinite where s is an eigenvalue.
std::complex<double> TransferAt(const LinearModel& model, std::size_t input, std::size_t output, double omega);

// `points` log-spaced frequencies from f0 to f1 (0 < f0 < f1, points >= 2).
std::vector<FrequencyPoint> FrequencyResponse(const LinearModel& model, std::size_t input, std::size_t output,
                                              double f0, double f1, int points);

// The phase of g in degrees, on the branch nearest `near` (unwrapping).
double PhaseNear(std::complex<double> g, double near);

}  // namespace intgrl::analysis
