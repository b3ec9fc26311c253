// CSMP III and DSL/VS listings with FORTRAN subprograms after STOP
// ("between the STOP and ENDJOB cards", csmp-language.md 2.1): read and
// inlined by FST's machinery (fortran.h, inliner.h), so a CSMP model may
// CALL a user SUBROUTINE and reference a user FUNCTION.
//
// A CSMP III CALL stands in a PROCEDURE, whose header names the outputs
// the sort needs (PROCEDURE Y = BLK(X) / CALL SUB(X, Y) / ENDPRO), or in a
// NOSORT section; a CALL in a sorted section is refused, since nothing says
// which of its arguments it sets. docs/fst.md, "CSMP III and DSL/VS".
#pragma once

#include "lang/ast.h"
#include "lang/diagnostic.h"
#include "lang/fst/output_statement.h"
#include "lang/source.h"

namespace intgrl::lang::fst {

// The line of the STOP card that ends a CSMP listing's model, or 0.
std::uint32_t StopLine(const SourceFile& file);

// Reads the subprograms after `file`'s STOP card, if there are any, and
// replaces the listing's CALLs of them and references to them; their WRITE
// and PRINT statements go to `writes` (fortran_io.h).
void AddCsmpSubprograms(Listing& listing, const SourceFile& file, DiagnosticSink& diags,
                        std::vector<OutputStatement>& writes);

}  // namespace intgrl::lang::fst
