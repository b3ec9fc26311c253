#include "runtime/methods/method_names.h"

#include <algorithm>
#include <utility>
#include <vector>

#include "lang/suggest.h"
#include "runtime/methods/method_table.h"

namespace intgrl::runtime {

std::string MethodSuggestion(std::string_view name) {
  std::vector<std::string> names;
  for (const MethodInfo& m : AllMethods()) names.emplace_back(m.name);
  std::vector<std::string> near = lang::NearestNames(name, names);
  // Names from other tools for methods intgrl has under CSMP's names.
  static constexpr std::pair<std::string_view, std::string_view> kOtherNames[] = {
      {"RK4", "RKSFX"}, {"RUNGEKUTTA", "RKSFX"}, {"EULER", "RECT"}, {"HEUN", "TRAPZ"},
      {"RK45", "RKS"},  {"BDF", "CVODE"},        {"GEAR", "STIFF"}, {"ADAMSBASHFORTH", "ADAMS"},
  };
  for (const auto& [other, ours] : kOtherNames) {
    if (lang::EditDistance(name, other) == 0 && std::find(near.begin(), near.end(), ours) == near.end()) {
      near.emplace_back(ours);
    }
  }
  std::string out;
  for (std::size_t i = 0; i < near.size(); ++i) {
    if (i > 0) out += i + 1 == near.size() ? " or " : ", ";
    out += near[i];
  }
  return out.empty() ? "" : "did you mean " + out + "?";
}

std::string UnknownMethodMessage(std::string_view name) {
  std::string asked(name);
  if (std::string_view why = WhyNotRun(name); !why.empty()) {
    return "METHOD " + asked + ": " + std::string(why) + "; intgrl runs " + KnownMethods();
  }
  std::string hint = MethodSuggestion(name);
  return asked + " is not an integration method intgrl knows" + (hint.empty() ? "" : "; " + hint) +
         " (intgrl runs " + KnownMethods() + ")";
}

}  // namespace intgrl::runtime
