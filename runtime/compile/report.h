// The translator report of CSMP III (csmp-language.md 1, 2.5): the OUTPUT
// VARIABLE SEQUENCE, the names the statements compute in the order they run.
// Sorted sections list their statements' outputs in sorted order (a
// PROCEDURE by its name), each NOSORT section a generated name ZZ1000,
// ZZ1001, ... as the printouts do; INITIAL first, then DYNAMIC (with
// DERIVATIVE), then TERMINAL. Printed by `intgrl dump --report FILE`.
#pragma once

#include <string>
#include <vector>

#include "lang/sema.h"

namespace intgrl::runtime {

std::vector<std::string> OutputVariableSequence(const lang::CheckedModel& model);

// "$$$CONTINUOUS SYSTEM MODELING PROGRAM III V1M3 TRANSLATOR OUTPUT$$$", a
// blank line, "OUTPUT VARIABLE SEQUENCE" and the names, blank-separated, in
// lines of at most 72 characters.
std::string TranslatorReport(const lang::CheckedModel& model);

}  // namespace intgrl::runtime
