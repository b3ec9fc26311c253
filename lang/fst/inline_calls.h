// A CALL of the model becomes the PROCEDURE the card rewriter made for it,
// its body a copy of the subroutine's statements (and of the subroutines
// those call), with
//   - each dummy argument replaced by the actual argument's name: FORTRAN
//     passes by reference, so a subroutine that assigns an INPUT argument
//     changes the model's variable (LINGRA's PENMAN caps VP; MOWING counts
//     its cuts in INCUT), and arrays are passed whole;
//   - each local renamed SUB.NAME (SUB#2.NAME for the second CALL of SUB):
//     locals are model variables, so they keep their values between calls,
//     as the static storage of FST's compilers did (RC-P relies on it);
//   - statement numbers moved apart per copy, and RETURN a GO TO the end;
//   - DATA and PARAMETER values assigned at the start of every call (a
//     subprogram that assigns such a variable is refused, E1103).
#pragma once

#include <vector>

#include "lang/ast.h"
#include "lang/diagnostic.h"
#include "lang/fst/fst_cards.h"
#include "lang/fst/fst_setup.h"

namespace intgrl::lang::fst {

void InlineCalls(Listing& listing, const FstSetup& setup, const std::vector<CallSite>& calls,
                 DiagnosticSink& diags);

}  // namespace intgrl::lang::fst
