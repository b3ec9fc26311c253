// Macro expansion: every use of a MACRO becomes a copy of its body.
//
// As in CSMP III's translator, expansion substitutes the actual arguments
// for the dummies and the actual outputs for the macro's outputs; a name the
// body assigns that is neither gets a new name (ZZnnnn, counted across the
// program), and a name the body only reads is the global variable of that
// name. Macros may use other macros. Expanded statements keep the body's
// source spans and remember the call (Stmt::expanded_at) for diagnostics.
#pragma once

#include "lang/ast.h"
#include "lang/ast_util.h"
#include "lang/diagnostic.h"
#include "lang/limits.h"

namespace intgrl::lang {

// kMaxMacroDepth and kMaxExpandedStatements are in lang/limits.h.

void ExpandMacros(Listing& listing, NameGenerator& names, DiagnosticSink& diags);

}  // namespace intgrl::lang
