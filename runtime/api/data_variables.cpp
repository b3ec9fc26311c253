#include "runtime/api/data_variables.h"

#include <algorithm>

#include "runtime/run/timer.h"

namespace intgrl::runtime {

std::vector<OutputVariable> DataVariables(const lang::Listing& listing, const Program& program,
                                          const std::vector<std::string>& set_names) {
  std::vector<OutputVariable> out;
  const lang::SystemNames system_names = program.system_names();
  auto add = [&](const std::string& name) {
    std::uint32_t slot = program.find(name);
    if (slot >= program.slot_count || IsTimerName(name, system_names)) return;
    bool seen = std::any_of(out.begin(), out.end(), [&](const OutputVariable& v) { return v.name == name; });
    if (!seen) out.push_back(OutputVariable{name, slot});
  };
  for (const lang::RunDeck& deck : listing.runs) {
    for (const lang::DataCard& card : deck.data) {
      for (const lang::DataItem& item : card.items) add(item.name);
    }
  }
  for (const std::string& n : set_names) add(n);
  return out;
}

}  // namespace intgrl::runtime
