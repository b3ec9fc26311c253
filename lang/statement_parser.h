// Internal to lang/: parsing one structure-statement card.
#pragma once

#include "lang/parser_internal.h"

namespace intgrl::lang {

// What one statement card turned out to be. Block IF cards come back as
// markers; the deck parser nests the statements between them.
struct ParsedStatement {
  enum class Kind { Statement, IfThen, ElseIf, Else, EndIf, Invalid };
  Kind kind = Kind::Invalid;
  StmtPtr stmt;        // Statement
  ExprPtr condition;   // IfThen, ElseIf
  SourceSpan span;
  int label = 0;
};

ParsedStatement ParseStatementCard(const Card& card, DiagnosticSink& diags);

// CALL NAME(args) of a user SUBROUTINE as the parsers leave it (a PROCEDURE
// without outputs whose text is the CALL), for the FORTRAN after STOP to
// replace (lang/fst/); the checker refuses one left standing.
bool IsUserCall(const Stmt& s);

}  // namespace intgrl::lang
