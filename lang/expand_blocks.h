// Block expansion: the linear blocks become INTGRL and algebra.
//
// REALPL, LEDLAG and CMPXPL are linear transfer functions; written as
// integrators they need nothing from the run loop beyond INTGRL, so the
// integrator stays the only thing that knows about state (style.md 17).
// OUTSW, the one block with two outputs, becomes two INSW statements.
#pragma once

#include <string_view>

#include "lang/ast.h"
#include "lang/ast_util.h"
#include "lang/diagnostic.h"

namespace intgrl::lang {

void ExpandBlocks(Listing& listing, NameGenerator& names, DiagnosticSink& diags);

// Whether `block`, a name of blocks.def, has a rewrite here.
bool HasExpansion(std::string_view block);

}  // namespace intgrl::lang
