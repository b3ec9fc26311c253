// Trim: damped Newton on the targets at the initial point.
#include "runtime/analysis/trim.h"

#include <algorithm>
#include <cmath>

#include <Eigen/Dense>
#include <fmt/format.h>

#include "runtime/analysis/difference_jacobian.h"
#include "runtime/common/number_format.h"

namespace intgrl::analysis {
namespace {

constexpr double kConverged = 1e-14;      // |r_i| relative to max(1, |r_i(p0)|)
constexpr double kConvergedAtRounding = 1e-8;
constexpr double kRoundingStep = 1e-12;   // |step_j| relative to max(1, |p_j|)
constexpr double kArmijo = 1e-4;
constexpr int kHalvings = 10;             // down to 1/1024 of the Newton step

using runtime::FormatRoundTrip;

// r(p): the probes at the initial point of the first run with p set.
class Residuals {
 public:
  Residuals(const Interpreter& in, const TrimRequest& request) : in_(in), request_(request) {}

  bool operator()(std::span<const double> p, std::vector<double>& r) {
    PointRequest at;
    for (std::size_t k = 0; k < p.size(); ++k) at.overrides[request_.free[k]] = p[k];
    last_diags_ = lang::DiagnosticSink();
    if (!FindOperatingPoint(in_, at, point_, last_diags_)) return false;
    r.clear();
    for (std::size_t k = 0; k < in_.probe_names().size(); ++k) {
      const double value = k < request_.values.size() ? request_.values[k] : 0.0;
      r.push_back(point_.slots[in_.program().find(in_.probe_names()[k])] - value);
    }
    return std::all_of(r.begin(), r.end(), [](double v) { return std::isfinite(v); });
  }
  const lang::DiagnosticSink& last_diags() const { return last_diags_; }
  const OperatingPoint& point() const { return point_; }

 private:
  const Interpreter& in_;
  const TrimRequest& request_;
  OperatingPoint point_;
  lang::DiagnosticSink last_diags_;
};

double Norm(const std::vector<double>& r) {
  double s = 0.0;
  for (double v : r) s += v * v;
  return std::sqrt(s);
}

std::string Listed(const std::vector<std::string>& names, const std::vector<double>& values) {
  std::string out;
  for (std::size_t k = 0; k < names.size(); ++k) {
    out += fmt::format("{}{} = {}", k == 0 ? "" : ", ", names[k], FormatRoundTrip(values[k]));
  }
  return out;
}

class Newton {
 public:
  Newton(const Interpreter& in, const TrimRequest& request, TrimResult& result, lang::DiagnosticSink& diags)
      : request_(request), result_(result), diags_(diags), r_of_(in, request) {}

  bool Solve();

 private:
  bool Converged(const std::vector<double>& step) const;
  bool NearZero() const;
  bool Fail(const std::string& why);
  bool Step(const Eigen::VectorXd& d);

  const TrimRequest& request_;
  TrimResult& result_;
  lang::DiagnosticSink& diags_;
  Residuals r_of_;
  std::vector<double> p_, r_, r0_;
};

bool Newton::Converged(const std::vector<double>& step) const {
  bool small = true;
  for (std::size_t i = 0; i < r_.size(); ++i) {
    small = small && std::fabs(r_[i]) <= kConverged * std::max(1.0, std::fabs(r0_[i]));
  }
  bool rounding_step = !step.empty();
  for (std::size_t j = 0; j < step.size(); ++j) {
    rounding_step = rounding_step && std::fabs(step[j]) <= kRoundingStep * std::max(1.0, std::fabs(p_[j]));
  }
  return small || (rounding_step && NearZero());
}

// Every target within rounding of zero (see trim.h).
bool Newton::NearZero() const {
  for (std::size_t i = 0; i < r_.size(); ++i) {
    if (std::fabs(r_[i]) > kConvergedAtRounding * std::max(1.0, std::fabs(r0_[i]))) return false;
  }
  return true;
}

bool Newton::Fail(const std::string& why) {
  diags_.report(lang::DiagCode::TrimNotConverged, {},
                fmt::format("trim did not converge after {} iterations: {}; last values {}; targets {}",
                            result_.iterations, why, Listed(request_.free, p_), Listed(request_.targets, r_)));
  return false;
}

// The damped step along d; false if no fraction of it reduces |r|.
bool Newton::Step(const Eigen::VectorXd& d) {
  const double norm = Norm(r_);
  double lambda = 1.0;
  std::vector<double> trial(p_.size()), r_trial;
  for (int halving = 0; halving <= kHalvings; ++halving, lambda *= 0.5) {
    for (std::size_t j = 0; j < p_.size(); ++j) trial[j] = p_[j] + lambda * d[static_cast<Eigen::Index>(j)];
    if (r_of_(trial, r_trial) && Norm(r_trial) <= (1.0 - kArmijo * lambda) * norm) {
      p_ = trial;
      r_ = r_trial;
      return true;
    }
  }
  return false;
}

bool Newton::Solve() {
  const std::size_t n = request_.free.size();
  if (!r_of_(result_.start, r_)) {
    for (const lang::Diagnostic& d : r_of_.last_diags().all()) diags_.report(d.severity, d.code, d.span, d.message).notes = d.notes;
    p_ = result_.start;
    return Fail("the model cannot be evaluated at the listing's values");
  }
  p_ = result_.start;
  r0_ = r_;
  std::vector<double> last_step;
  for (result_.iterations = 0; !Converged(last_step); ++result_.iterations) {
    if (result_.iterations == kTrimMaxIterations) return Fail(fmt::format("{} iterations were not enough", kTrimMaxIterations));
    DifferenceJacobian j;
    std::size_t failed = 0;
    if (!CentralDifferences(std::ref(r_of_), p_, r_, j, failed)) {
      return Fail(fmt::format("the model cannot be evaluated with {} moved by {}", request_.free[failed],
                              FormatRoundTrip(DifferenceStep(p_[failed]))));
    }
    for (std::size_t c = 0; c < n; ++c) {
      if (j.jacobian.col(static_cast<Eigen::Index>(c)).isZero(0.0)) {
        return Fail(fmt::format("the targets do not change with {} at {} = {} (their derivative in it is 0)",
                                request_.free[c], request_.free[c], FormatRoundTrip(p_[c])));
      }
    }
    Eigen::FullPivLU<Eigen::MatrixXd> lu(j.jacobian);
    if (!lu.isInvertible()) return Fail(fmt::format("the targets' Jacobian in the free names is singular (rank {} of {})", lu.rank(), n));
    const Eigen::VectorXd d = lu.solve(-Eigen::Map<const Eigen::VectorXd>(r_.data(), static_cast<Eigen::Index>(n)));
    const std::vector<double> before = p_;
    if (!Step(d)) {
      if (NearZero()) break;  // rounding keeps |r| from falling further
      return Fail("no step along Newton's direction reduces the targets (a minimum of their size that is not a zero?)");
    }
    last_step.resize(n);
    for (std::size_t k = 0; k < n; ++k) last_step[k] = p_[k] - before[k];
  }
  // The point and targets at the values found (the last evaluation may have
  // been a trial step's).
  if (!r_of_(p_, r_)) return Fail("the model cannot be evaluated at the values found");
  result_.values = p_;
  result_.residuals = r_;
  result_.point = r_of_.point();
  return true;
}

}  // namespace

bool Trim(const Interpreter& in, const TrimRequest& request, TrimResult& result, lang::DiagnosticSink& diags) {
  result.start.clear();
  OperatingPoint listing_point;
  if (!FindOperatingPoint(in, PointRequest{}, listing_point, diags)) return false;
  for (const std::string& name : request.free) result.start.push_back(listing_point.slots[in.program().find(name)]);
  return Newton(in, request, result, diags).Solve();
}

}  // namespace intgrl::analysis
