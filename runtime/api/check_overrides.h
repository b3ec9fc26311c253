// The checks of --set names: a data-card value, a timer value, or a name
// the listing reads but never sets; anything a statement computes would be
// overwritten, so it is refused (E1013) with a note at its statement.
#pragma once

#include <map>
#include <string>

#include "lang/ast.h"
#include "lang/diagnostic.h"
#include "lang/sema.h"

namespace intgrl::runtime {

void CheckOverrides(const std::map<std::string, double>& overrides, const lang::Listing& listing,
                    const lang::CheckedModel& model, lang::DiagnosticSink& diags);

}  // namespace intgrl::runtime
