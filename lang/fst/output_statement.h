// A WRITE or PRINT statement of a FORTRAN subprogram, as the run prints it.
//
// Everything a statement's layout depends on but its values is known when
// the subprogram is read: the items' types, the FORMAT, how many records
// format reversion makes. The front end (fortran_io.h) therefore turns each
// statement into a list of operations, and the statement into the call
// ZZWRIT = FSTWRT(k, n, v1, ..., vn) of statement k with its n values
// (stdlib/blocks.def); at run time runtime/run/fortran_write.h renders the
// operations with the values. The layout is gfortran's (docs/fst.md).
#pragma once

#include <cstddef>
#include <string>
#include <vector>

#include "lang/source.h"

namespace intgrl::lang::fst {

// The type a value has in the subprogram, which decides its list-directed
// layout and the edit descriptors it may meet. A CHARACTER value is several
// values of the statement: its length L, the length written (L, or its
// LEN_TRIM for TRIM(S)), then its L character codes.
enum class ValueType { Integer, Real, Logical, Character };

// How a value is edited: list-directed, or by a FORMAT's I, F, E, D, G or A.
enum class Edit { List, I, F, E, D, G, A };

struct OutputOp {
  enum class Kind {
    Text,       // `text` as it stands (strings, Hollerith, blanks between list items)
    Skip,       // nX: `width` blanks, written only if something follows in the record
    Value,      // value number `value` of the statement (a CHARACTER value: its first)
    NewRecord,  // `/`, or format reversion: the next line
  };
  Kind kind = Kind::Text;
  std::string text;
  std::size_t value = 0;
  ValueType type = ValueType::Real;
  Edit edit = Edit::List;
  int width = 0;    // w (I, F, E, D, G), or the blanks of Skip
  int digits = -1;  // d of F, E, D, G; m of Iw.m (-1: no .m)
};

struct OutputStatement {
  SourceSpan span;
  std::vector<OutputOp> ops;  // the last record's end is implied
};

// The block a WRITE or PRINT statement calls, and the variable it assigns
// (like CALL DEBUG's ZZDEBG, it orders nothing and is never printed).
inline constexpr const char* kWriteBlock = "FSTWRT";

}  // namespace intgrl::lang::fst
