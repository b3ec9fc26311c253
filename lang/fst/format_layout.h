// An output list laid out as OutputOps (output_statement.h): list-directed
// in gfortran's layout, or by a FORMAT with format reversion.
//
// List-directed (gfortran, checked against its output): a blank starts
// the record and stands before every item but a string that follows a
// string (a CHARACTER value is one too); an INTEGER is I11, a REAL is edited in 16 columns with nine
// significant digits (F form with four trailing blanks for 0.1 <= |x| <
// 1E9 and zero, else 1PE16.8), a LOGICAL is T or F.
//
// A FORMAT (FORTRAN 77 13.3): the items are taken in order by the data
// edit descriptors; output stops at the first data descriptor for which
// no item is left, or at the format's end; when items are left there, a
// new record starts and the format goes on from the last top-level group
// (with its repeat count), or from its beginning if it has none.
#pragma once

#include <string>
#include <vector>

#include "lang/card_reader.h"
#include "lang/diagnostic.h"
#include "lang/fst/output_statement.h"

namespace intgrl::lang::fst {

// One item of an output list: a quoted string, or value number `value`.
struct OutputItem {
  bool is_string = false;
  std::string text;  // the string
  std::size_t value = 0;
  ValueType type = ValueType::Real;
  std::string shown;  // the item as written, for messages
  SourceSpan span;
};

void LayOutList(const std::vector<OutputItem>& items, std::vector<OutputOp>& ops);

// A[w] output of `s`: its first w characters, or it right-justified in w
// (w = 0: A without a width, the whole value).
std::string EditA(const std::string& s, int width);

// `format` runs from its `(` to its `)`, blanks kept (they matter in strings
// and Hollerith). False, with a located error, if the format is malformed,
// uses a descriptor intgrl does not support or does not fit the items.
bool LayOutFormat(const LocatedText& format, const std::vector<OutputItem>& items, std::vector<OutputOp>& ops,
                  DiagnosticSink& diags);

}  // namespace intgrl::lang::fst
