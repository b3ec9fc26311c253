// The natural cubic spline through a FUNCTION table's points, for CSPLIN:
// the interpolant whose second derivative is continuous and zero at the
// table's ends (Press et al., Numerical Recipes, "Cubic Spline
// Interpolation", with the natural end conditions).

#pragma once

#include <cstddef>
#include <vector>

namespace intgrl::stdlib {

// The spline's second derivative at each x. A table whose x repeats (a step,
// as FST tables write one: ..., 10.,0., 10.,1., ...) is a spline on each run
// of increasing x, with natural ends at the repeated point.
std::vector<double> NaturalSplineCurvature(const std::vector<double>& x, const std::vector<double>& y);

// The spline at v in the interval x[i-1] < v <= x[i], from the curvature m.
double SplineAt(const std::vector<double>& x, const std::vector<double>& y, const std::vector<double>& m,
                std::size_t i, double v);

}  // namespace intgrl::stdlib
