// Internal to lang/: the cards and references of arrays (csmp-language.md
// 2.6, 4.4, 4.5, 6.1): STORAGE, TABLE, MEMORY/HISTORY, and the element
// references `C(3)` and ranges `C(1-5)` that output cards accept.
//
// An array element is named `C(3)` everywhere after the parser: in the
// symbol table, in the slot table, on output cards and in CSV/JSON columns
// (docs/output.md, "Array elements").
#pragma once

#include <string>
#include <vector>

#include "lang/ast.h"
#include "lang/card_reader.h"
#include "lang/parser_internal.h"

namespace intgrl::lang {

// The name of element `index` (1-based) of `array`: "C(3)".
std::string ElementName(const std::string& array, long index);


// After NAME, at '(': reads `(k)` or `(k1-k2)` and appends one NameRef per
// element, in order. False (with an error) on bad syntax.
bool ParseElementSuffix(TokenCursor& cur, const std::string& name, SourceSpan name_span,
                        std::vector<NameRef>& out);

// STORAGE A(10), B(5)
std::vector<ArrayDecl> ParseStorageCard(const Card& card, std::size_t begin, DiagnosticSink& diags);
// MEMORY RHO(9), PHI(3), GADGET  /  HISTORY PARI(4)
std::vector<MemoryDecl> ParseMemoryCard(bool history, const Card& card, std::size_t begin,
                                        DiagnosticSink& diags);
// TABLE A(1)=1.0, A(2)=2.0, IC(1-5)=5*0.0, IC(2-4)=1.,2.,3.
DataCard ParseTableCard(const Card& card, std::size_t begin, DiagnosticSink& diags);

}  // namespace intgrl::lang
