// The expected values of a case (runtime/golden/expected.h).
#include "runtime/golden/expected.h"

#include <algorithm>

namespace intgrl::golden {

std::vector<std::string> Expected::Names() const {
  std::vector<std::string> names;
  for (const ExpectedTable& table : tables) {
    for (const ExpectedRow& row : table.rows) {
      for (const ExpectedValue& v : row.values) {
        if (std::find(names.begin(), names.end(), v.name) == names.end()) names.push_back(v.name);
      }
    }
  }
  return names;
}

std::size_t Expected::ValueCount() const {
  std::size_t count = 0;
  for (const ExpectedTable& table : tables) {
    for (const ExpectedRow& row : table.rows) count += row.values.size();
  }
  return count;
}

}  // namespace intgrl::golden
