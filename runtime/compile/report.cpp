// The translator report: OUTPUT VARIABLE SEQUENCE.
#include "runtime/compile/report.h"

#include <fmt/format.h>

namespace intgrl::runtime {
namespace {

void AddTargets(const lang::Stmt& s, std::vector<std::string>& out) {
  if (s.kind == lang::StmtKind::Procedure) {
    out.push_back(s.block_name);
    return;
  }
  for (const lang::Target& t : s.targets) out.push_back(t.name);
  for (const lang::StmtPtr& b : s.body) AddTargets(*b, out);
  for (const lang::IfBranch& br : s.branches) {
    for (const lang::StmtPtr& b : br.body) AddTargets(*b, out);
  }
}

}  // namespace

std::vector<std::string> OutputVariableSequence(const lang::CheckedModel& model) {
  std::vector<std::string> out;
  int nosort = 1000;
  for (int p = 0; p < lang::kPhaseCount; ++p) {
    for (const lang::CheckedSection& section : model.phase(static_cast<lang::Phase>(p))) {
      if (!section.sorted) {
        if (!section.units.empty()) out.push_back(fmt::format("ZZ{}", nosort++));
        continue;
      }
      for (const lang::SortUnit& unit : section.units) {
        for (const lang::Stmt* s : unit.statements) AddTargets(*s, out);
      }
    }
  }
  return out;
}

std::string TranslatorReport(const lang::CheckedModel& model) {
  std::string out = "$$$CONTINUOUS SYSTEM MODELING PROGRAM III V1M3 TRANSLATOR OUTPUT$$$\n\n";
  out += "OUTPUT VARIABLE SEQUENCE\n";
  std::string line;
  for (const std::string& n : OutputVariableSequence(model)) {
    if (!line.empty() && line.size() + 1 + n.size() > 72) {
      out += line + "\n";
      line.clear();
    }
    if (!line.empty()) line += ' ';
    line += n;
  }
  if (!line.empty()) out += line + "\n";
  return out;
}

}  // namespace intgrl::runtime
