#include "runtime/sweep/nearest_name.h"

#include <algorithm>
#include <cctype>

namespace intgrl::sweep {
namespace {

// Optimal string alignment distance, case-insensitive.
int Distance(const std::string& a, const std::string& b) {
  auto up = [](char c) { return std::toupper(static_cast<unsigned char>(c)); };
  std::vector<std::vector<int>> d(a.size() + 1, std::vector<int>(b.size() + 1, 0));
  for (std::size_t i = 0; i <= a.size(); ++i) d[i][0] = static_cast<int>(i);
  for (std::size_t j = 0; j <= b.size(); ++j) d[0][j] = static_cast<int>(j);
  for (std::size_t i = 1; i <= a.size(); ++i) {
    for (std::size_t j = 1; j <= b.size(); ++j) {
      int cost = up(a[i - 1]) == up(b[j - 1]) ? 0 : 1;
      d[i][j] = std::min({d[i - 1][j] + 1, d[i][j - 1] + 1, d[i - 1][j - 1] + cost});
      if (i > 1 && j > 1 && up(a[i - 1]) == up(b[j - 2]) && up(a[i - 2]) == up(b[j - 1])) {
        d[i][j] = std::min(d[i][j], d[i - 2][j - 2] + 1);
      }
    }
  }
  return d[a.size()][b.size()];
}

}  // namespace

std::string DidYouMean(const std::string& name, const std::vector<std::string>& candidates) {
  int limit = name.size() <= 5 ? 1 : static_cast<int>(name.size() / 3);
  int best = limit + 1;
  std::vector<std::string> nearest;
  for (const std::string& c : candidates) {
    int d = Distance(name, c);
    if (d < best) {
      best = d;
      nearest = {c};
    } else if (d == best && std::find(nearest.begin(), nearest.end(), c) == nearest.end()) {
      nearest.push_back(c);
    }
  }
  if (nearest.empty() || best == 0) return "";
  std::string out = "; did you mean " + nearest[0];
  for (std::size_t i = 1; i < nearest.size(); ++i) out += (i + 1 == nearest.size() ? " or " : ", ") + nearest[i];
  return out + "?";
}

}  // namespace intgrl::sweep
