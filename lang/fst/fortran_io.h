// WRITE, PRINT and FORMAT in the FORTRAN subprograms after STOP.
//
//   WRITE (*,*) list            WRITE (6,*) list         list-directed
//   WRITE (*,10) list           WRITE (UNIT=6, FMT=10) list
//   WRITE (*,'(1X,F8.3)') list  PRINT *, list            PRINT 10, list
//   10 FORMAT (...)             text, nH, nX, /, Iw[.m], Fw.d, Ew.d, Dw.d,
//                               Gw.d, A[w], repeat counts, nested groups
//
// The list holds expressions, quoted strings and whole arrays of a constant
// size. Each statement becomes the statement ZZWRIT = FSTWRT(k, n, values)
// (output_statement.h) and its OutputStatement k; format reversion and the
// items' types are resolved here, so a mismatch (an I for a REAL value) is
// a located error before the run. A CHARACTER value (fortran_character_syntax.h)
// stays one value here; the inliner expands it into its length and codes.
// Other units, implied DO lists, END=, ERR=, IOSTAT= and other edit
// descriptors are located errors naming them (E1103).
#pragma once

#include <map>
#include <string>
#include <vector>

#include "lang/ast.h"
#include "lang/card_reader.h"
#include "lang/diagnostic.h"
#include "lang/fst/format_layout.h"
#include "lang/fst/fst_setup.h"

namespace intgrl::lang::fst {

// FSTWRT's arguments beyond the statement's number and the count
// (stdlib/blocks.def); a CHARACTER value takes 2 + its length of them.
inline constexpr std::size_t kMaxWriteValues = 250;

class OutputStatements {
 public:
  OutputStatements(DiagnosticSink& diags, std::vector<OutputStatement>& out) : diags_(diags), out_(out) {}

  // Whether the squeezed statement text `t` (no label) is WRITE, PRINT or FORMAT.
  static bool IsOutputStatement(const std::string& t);

  // The statement `text` of `card` in subprogram `sub`: a FORMAT is kept for
  // the statements that name its label (null is returned); a WRITE or PRINT
  // is returned as its FSTWRT statement (null after an error).
  StmtPtr Read(const Card& card, const LocatedText& text, int label, const Subprogram& sub);

  // The end of a subprogram: the statements that name a FORMAT get their
  // operations; FORMAT labels are local to a subprogram.
  void EndSubprogram();

 private:
  // A statement that names a FORMAT label, laid out at EndSubprogram.
  struct Pending {
    std::size_t statement = 0;
    int label = 0;
    SourceSpan label_span;
    std::vector<OutputItem> items;
  };

  StmtPtr Write(const LocatedText& text, const Subprogram& sub);
  StmtPtr Print(const LocatedText& text, const Subprogram& sub);
  // `format` is *, a label or a quoted format; `list` the output list.
  StmtPtr Finish(const LocatedText& text, const LocatedText& format, const LocatedText& list, const Subprogram& sub);
  void Format(const Card& card, const LocatedText& text, int label);
  bool ReadList(const LocatedText& list, const Subprogram& sub, std::vector<OutputItem>& items, std::vector<ExprPtr>& values);

  DiagnosticSink& diags_;
  std::vector<OutputStatement>& out_;
  std::map<int, LocatedText> formats_;  // this subprogram's FORMAT texts, `(` to `)`, by label
  std::vector<Pending> pending_;        // its statements that name a FORMAT label
};

}  // namespace intgrl::lang::fst
