// The sorter: puts the units of every sorted section in computational order.
//
// Each unit comes after every unit that sets one of its inputs. The sort is
// stable: units already in a valid order keep their written order, as the
// OUTPUT VARIABLE SEQUENCE of real CSMP III printouts shows. Integrator
// outputs are known at the start of a section, so INTGRL breaks cycles;
// NOSORT sections are opaque and never crossed. A cycle that remains is an
// algebraic loop (CSMP message 136), reported with every statement in it.
#pragma once

#include "lang/diagnostic.h"
#include "lang/sema.h"

namespace intgrl::lang {

// Reorders the units of model's sorted sections in place. Returns false if an
// algebraic loop was reported.
bool SortModel(CheckedModel& model, DiagnosticSink& diags);

}  // namespace intgrl::lang
