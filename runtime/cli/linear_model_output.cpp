// Printing and writing the linear model.
#include "runtime/cli/linear_model_output.h"

#include <algorithm>
#include <cmath>
#include <numbers>

#include <fmt/format.h>
#include <nlohmann/json.hpp>

namespace intgrl::cli {
namespace {

constexpr int kColumn = 13;

std::string Number(double v) {
  if (std::fabs(v) < 1e-300) v = 0.0;  // no "-0"
  return fmt::format("{:>{}.6g}", v, kColumn);
}

std::string Matrix(const char* title, const Eigen::MatrixXd& m, const std::vector<std::string>& rows,
                   const std::vector<std::string>& cols) {
  std::size_t width = std::string(title).size();
  for (const std::string& r : rows) width = std::max(width, r.size());
  std::string out = fmt::format("{:<{}}", title, width);
  for (const std::string& c : cols) out += fmt::format("{:>{}}", c, kColumn);
  out += "\n";
  for (Eigen::Index i = 0; i < m.rows(); ++i) {
    out += fmt::format("{:<{}}", rows[static_cast<std::size_t>(i)], width);
    for (Eigen::Index j = 0; j < m.cols(); ++j) out += Number(m(i, j));
    out += "\n";
  }
  return out + "\n";
}

std::string Modes(const std::vector<analysis::Mode>& modes, const std::string& time_name) {
  std::string out = fmt::format("eigenvalues of A\n{:>{}}{:>{}}{:>{}}{:>{}}\n", "real", kColumn, "imag", kColumn,
                                "damping", kColumn, "wn (rad/" + time_name + ")", kColumn + 6);
  for (const analysis::Mode& m : modes) {
    const std::string damping = std::isnan(m.damping) ? fmt::format("{:>{}}", "-", kColumn) : Number(m.damping);
    out += Number(m.eigenvalue.real()) + Number(m.eigenvalue.imag()) + damping +
           fmt::format("{:>{}.6g}", m.natural_frequency, kColumn + 6) + "\n";
  }
  return out;
}

nlohmann::json Rows(const Eigen::MatrixXd& m) {
  nlohmann::json rows = nlohmann::json::array();
  for (Eigen::Index i = 0; i < m.rows(); ++i) {
    nlohmann::json row = nlohmann::json::array();
    for (Eigen::Index j = 0; j < m.cols(); ++j) row.push_back(m(i, j));
    rows.push_back(row);
  }
  return rows;
}

}  // namespace

std::string FormatLinearModel(const analysis::LinearModel& m, const std::vector<analysis::Mode>& modes,
                              const std::string& time_name) {
  std::string out;
  out += Matrix("A", m.a, m.states, m.states);
  if (!m.inputs.empty()) out += Matrix("B", m.b, m.states, m.inputs);
  if (!m.outputs.empty()) out += Matrix("C", m.c, m.outputs, m.states);
  if (!m.outputs.empty() && !m.inputs.empty()) out += Matrix("D", m.d, m.outputs, m.inputs);
  return out + Modes(modes, time_name);
}

std::string LinearModelJson(const analysis::LinearModel& m, const std::vector<analysis::Mode>& modes) {
  nlohmann::json eigenvalues = nlohmann::json::array(), detail = nlohmann::json::array();
  for (const analysis::Mode& mode : modes) {
    eigenvalues.push_back({mode.eigenvalue.real(), mode.eigenvalue.imag()});
    nlohmann::json d = {{"eigenvalue", {mode.eigenvalue.real(), mode.eigenvalue.imag()}},
                        {"natural_frequency", mode.natural_frequency}};
    d["damping"] = std::isnan(mode.damping) ? nlohmann::json(nullptr) : nlohmann::json(mode.damping);
    detail.push_back(d);
  }
  nlohmann::json j = {{"time", m.time},       {"states", m.states}, {"inputs", m.inputs},
                      {"outputs", m.outputs}, {"A", Rows(m.a)},     {"B", Rows(m.b)},
                      {"C", Rows(m.c)},       {"D", Rows(m.d)},     {"eigenvalues", eigenvalues},
                      {"modes", detail}};
  return j.dump(2) + "\n";
}

}  // namespace intgrl::cli
