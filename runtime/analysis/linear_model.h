// Linearization: the state-space model of a listing about an operating point.
//
//     dx/dt = A x + B u,   y = C x + D u
//
// x are the INTGRL outputs (every state of the model, in slot order), u the
// chosen data values (PARAM, CONST, INCON), y any variables. A and C are the
// Jacobians of the derivatives and of the outputs in x, B and D in u, by
// central differences (difference_jacobian.h) of the evaluation at the point
// (point_evaluator.h).
//
// What the evaluation at the point does is what is linearized: an IF in
// DERIVATIVE keeps the branch it takes there, a memory variable (the
// friction slider) and a memory block their values. Each of these is
// reported (W1091), since the linear model then holds only near the point;
// so is a variable in which the one-sided slopes differ (the point is on a
// switching surface, and the model there is the average of two).
#pragma once

#include <string>
#include <vector>

#include <Eigen/Dense>

#include "runtime/analysis/operating_point.h"

namespace intgrl::analysis {

struct LinearModel {
  double time = 0.0;
  std::vector<std::string> states, inputs, outputs;
  Eigen::MatrixXd a, b, c, d;
};

struct LinearizeRequest {
  std::vector<std::string> inputs;   // data names, checked by the caller (names.h)
  std::vector<std::string> outputs;  // variable names, checked by the caller
};

// False, with E1092 in `diags`, if the model cannot be evaluated near the
// point; warnings W1091 as above.
bool Linearize(const Interpreter& in, const OperatingPoint& point, const LinearizeRequest& request,
               LinearModel& model, lang::DiagnosticSink& diags);

}  // namespace intgrl::analysis
