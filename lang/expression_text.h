// Parsing one expression typed outside a listing (a sweep's --metric), with
// the listing's own expression grammar (expr_parser.cpp): FORTRAN numbers,
// operators, precedence, .LT. and the rest, calls.
//
// The text is read as blank-insensitive FORTRAN (blanks outside quotes
// dropped, letters folded to upper case) and its diagnostics point into
// `file`, so they carry a column and a caret like a listing's.
#pragma once

#include <cstddef>

#include "lang/ast.h"
#include "lang/diagnostic.h"
#include "lang/source.h"

namespace intgrl::lang {

// Parses the first line of `file` from character `begin` (0-based) to its
// end as one expression. Null, with the error reported, if the text is not
// one whole expression.
ExprPtr ParseExpressionText(const SourceFile& file, std::size_t begin, DiagnosticSink& diags);

}  // namespace intgrl::lang
