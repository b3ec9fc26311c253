#include "runtime/sweep/shard.h"

#include <cstdlib>

namespace intgrl::sweep {

bool ParseShard(const std::string& text, Shard& out, std::string& error) {
  std::size_t slash = text.find('/');
  auto number = [](const std::string& s, long long& v) {
    char* end = nullptr;
    v = std::strtoll(s.c_str(), &end, 10);
    return !s.empty() && *end == '\0';
  };
  long long k = 0, n = 0;
  if (slash == std::string::npos || !number(text.substr(0, slash), k) || !number(text.substr(slash + 1), n)) {
    error = "--shard wants K/N (the K-th of N slices, e.g. 3/8), not '" + text + "'";
    return false;
  }
  if (n < 1 || k < 1 || k > n) {
    error = "--shard " + text + ": K must be from 1 to N (N at least 1)";
    return false;
  }
  out = Shard{k, n};
  return true;
}

}  // namespace intgrl::sweep
