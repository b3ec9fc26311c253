// An array element's name read back: "C(3)" is element 3 of the array C, as
// ElementName (lang/array_cards.h) writes it. The checker's symbol index and
// the program's slot table keep no entry for most elements (a large model's
// arrays have hundreds of thousands): a name of this form is found through
// its array instead (CheckedModel::find, Program::find).
#pragma once

#include <cstddef>
#include <string_view>

namespace intgrl::lang {

struct ElementRef {
  std::string_view array;
  long index = 0;
};

// `name` split into its array and index if it is written as ElementName
// writes an element (the index in decimal digits without a leading zero, so
// at least 1), or false: "C(03)" and "C(0)" name no element.
inline bool SplitElementName(std::string_view name, ElementRef& out) {
  if (name.size() < 4 || name.back() != ')') return false;
  const std::size_t open = name.find('(');
  if (open == std::string_view::npos || open == 0) return false;
  const std::string_view digits = name.substr(open + 1, name.size() - open - 2);
  // Nine digits at most: more than any array's length (lang/limits.h), and
  // the value fits a long.
  if (digits.empty() || digits.size() > 9 || digits[0] == '0') return false;
  long k = 0;
  for (char c : digits) {
    if (c < '0' || c > '9') return false;
    k = 10 * k + (c - '0');
  }
  out.array = name.substr(0, open);
  out.index = k;
  return true;
}

}  // namespace intgrl::lang
