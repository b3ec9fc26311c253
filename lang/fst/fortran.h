// The FORTRAN 77 subprograms after STOP: fixed-form lines to Subprograms.
//
// Fixed form: `C`, `c`, `*` or `!` in column 1 is a comment; columns 1-5 hold
// a statement number; a character other than blank or 0 in column 6 continues
// the statement before; the statement is in columns 7-72 (intgrl reads
// beyond 72, as FST's compilers are usually told to). Blanks do not matter
// outside strings, and names are upper-cased.
//
// Supported: SUBROUTINE, IMPLICIT NONE / IMPLICIT type (letters), REAL,
// INTEGER, LOGICAL, CHARACTER and DIMENSION declarations with array bounds,
// DATA, SAVE (every local keeps its value between calls anyway, as FST's
// compilers did), PARAMETER, EXTERNAL/INTRINSIC (ignored), assignments,
// logical IF, block IF / ELSE IF / ELSE / END IF, DO with a label or ENDDO,
// CONTINUE, GO TO, RETURN, CALL of another subprogram of the file, WRITE,
// PRINT and FORMAT (fortran_io.h), STOP (the statement ZZSTOP = 1,
// lang::kStopFlag: a run-time error, E1106) and END. Anything else is a located error
// naming the statement (E1103).
#pragma once

#include <vector>

#include "lang/diagnostic.h"
#include "lang/fst/fst_setup.h"
#include "lang/source.h"

namespace intgrl::lang::fst {

// The subprograms of lines first_line.. of `file`; their WRITE and PRINT
// statements go to `writes`.
std::vector<Subprogram> ParseFortran(const SourceFile& file, std::uint32_t first_line, DiagnosticSink& diags,
                                     std::vector<OutputStatement>& writes);

}  // namespace intgrl::lang::fst
