// Token-wise comparison of program output with a golden file.
//
// Words must match exactly; numbers (CSMP forms such as .48771, -1.2E-03,
// 1.0000D-04) must agree within one unit in the last digit the golden file
// prints, or 1e-12 absolutely, so a last-digit rounding flip on another
// libm passes and anything larger fails.
#pragma once

#include <cmath>
#include <cstdlib>
#include <regex>
#include <sstream>
#include <string>
#include <vector>

namespace intgrl::testing {

// The value of a numeric token and one unit of its last printed digit.
inline bool ParseNumberToken(const std::string& token, double& value, double& unit) {
  static const std::regex kNumber(R"(^([+-]?)(\d*)\.?(\d*)(?:[EeDd]([+-]?\d+))?$)");
  std::smatch m;
  if (!std::regex_match(token, m, kNumber) || (m[2].length() == 0 && m[3].length() == 0)) return false;
  std::string text = token;
  for (char& c : text) {
    if (c == 'D' || c == 'd') c = 'E';
  }
  value = std::strtod(text.c_str(), nullptr);
  int exponent = m[4].matched ? std::stoi(m[4].str()) : 0;
  unit = std::pow(10.0, exponent - static_cast<int>(m[3].length()));
  return true;
}

inline std::vector<std::string> Tokens(const std::string& text) {
  std::vector<std::string> out;
  std::istringstream in(text);
  std::string t;
  while (in >> t) out.push_back(t);
  return out;
}

// "" if the outputs agree, else a description of the first difference.
inline std::string CompareGolden(const std::string& expected, const std::string& actual) {
  std::vector<std::string> want = Tokens(expected), got = Tokens(actual);
  for (std::size_t i = 0; i < want.size() && i < got.size(); ++i) {
    double w = 0, g = 0, unit = 0, ignored = 0;
    bool numeric = ParseNumberToken(want[i], w, unit) && ParseNumberToken(got[i], g, ignored);
    if (numeric) {
      if (std::abs(w - g) <= unit * (1 + 1e-9) || std::abs(w - g) <= 1e-12) continue;
    } else if (want[i] == got[i]) {
      continue;
    }
    return "token " + std::to_string(i) + ": expected '" + want[i] + "', got '" + got[i] + "'";
  }
  if (want.size() != got.size()) {
    return "expected " + std::to_string(want.size()) + " tokens, got " + std::to_string(got.size());
  }
  return "";
}

}  // namespace intgrl::testing
