// What a message says about a METHOD name intgrl does not know: the nearest
// names of the METHOD table, and the names other tools give to methods
// intgrl has under CSMP's names (RK4 is RKSFX here).
#pragma once

#include <string>
#include <string_view>

namespace intgrl::runtime {

// "did you mean RK5 or RKSFX?" for a METHOD name intgrl does not know, or
// "" when nothing is near.
std::string MethodSuggestion(std::string_view name);

// The message for an unknown METHOD name, with the suggestion; CENTRL (a
// user-supplied FORTRAN routine) says why it cannot run.
std::string UnknownMethodMessage(std::string_view name);

}  // namespace intgrl::runtime
