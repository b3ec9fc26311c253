// What an FST listing says beyond the CSMP cards it shares with CSMP III:
// the driver, the start time and output format, the weather station, the
// subroutine interfaces and the FORTRAN subprograms after STOP.
#pragma once

#include <map>
#include <optional>
#include <string>
#include <vector>

#include "lang/ast.h"
#include "lang/fst/output_statement.h"
#include "lang/source.h"

namespace intgrl::lang::fst {

// DEFINE_CALL NAME(INPUT, OUTPUT, ...) or DEFINE_FUNCTION NAME(INPUT, ...):
// how each argument is used.
enum class ArgKind { Input, Output, InputArray, IntegerInput, String };

struct CallDef {
  std::string name;
  SourceSpan span;
  std::vector<ArgKind> kinds;
};

// WEATHER WTRDIR='dir'; CNTR='NLD'; ISTN=1; IYEAR=1990 (items merged over
// every WEATHER card).
struct WeatherSpec {
  bool present = false;
  SourceSpan span;  // the first WEATHER card
  std::string wtrdir, cntr;
  int istn = 0, iyear = 0;
  SourceSpan wtrdir_at, cntr_at, istn_at, iyear_at;
};

// A FORTRAN declaration of one name in a subprogram.
enum class FortranType { Real, Integer, Logical, Character };

// One dimension's bounds, lower:upper; each a number, a PARAMETER or a
// dummy argument (adjustable bounds); upper `*` (a Name) in the last
// dimension of a dummy array: its size is the actual array's.
struct FortranBound {
  ExprPtr lower;  // null: 1
  ExprPtr upper;
};

// Up to 7 dimensions, stored column-major (the first subscript varies
// fastest) in one STORAGE array, as FORTRAN lays them out.
inline constexpr std::size_t kMaxFortranDimensions = 7;

struct FortranArray {
  std::vector<FortranBound> dims;
  SourceSpan span;
  // One dimension from 1: element k is the STORAGE array's element k.
  bool is_plain() const { return dims.size() == 1 && !dims[0].lower; }
};

struct DataInit {
  std::string name;  // a scalar or a whole array
  std::vector<double> values;
  SourceSpan span;
};

// SUBROUTINE NAME(dummies) ... END, or [type] FUNCTION NAME(dummies) ... END.
struct Subprogram {
  bool is_function = false;
  std::string name;
  SourceSpan span;
  std::vector<Target> dummies;
  std::map<std::string, FortranType> declared;     // explicit type statements
  std::map<char, FortranType> implicit;            // IMPLICIT letter -> type (empty map, implicit_none false: default)
  bool implicit_none = false;
  std::map<std::string, FortranArray> arrays;      // DIMENSION or a typed declaration with bounds
  // CHARACTER names: the length of one value, a number or a PARAMETER;
  // null for CHARACTER*(*), the actual argument's length (a dummy) or the
  // string's (a PARAMETER).
  std::map<std::string, ExprPtr> char_lengths;
  std::vector<DataInit> data;                      // DATA and PARAMETER values
  std::vector<StmtPtr> body;                       // executable statements, RETURN as GO TO kReturnLabel
  int return_label = 0;                            // the label of the CONTINUE that ends the body

  FortranType TypeOf(const std::string& name) const;
  // The length of CHARACTER `name` when it is constant (not assumed).
  std::optional<long> CharLength(const std::string& name) const;
  // A bound's value when it is a number or a PARAMETER of the subprogram.
  std::optional<long> ConstantBound(const Expr& bound) const;
  // The number of elements of a local array whose bounds are all constant.
  std::optional<long> ConstantSize(const FortranArray& array) const;
};

struct FstSetup {
  std::string driver = "EUDRIV";
  SourceSpan driver_at;
  double delmax = 0.0, eps = 0.0;  // RKDRIV's
  std::optional<double> sttime;
  SourceSpan sttime_at;
  int ipform = 5;
  WeatherSpec weather;
  std::vector<CallDef> calls;
  std::vector<CallDef> functions;  // DEFINE_FUNCTION NAME(INPUT, ...)
  std::vector<Subprogram> subprograms;
  std::vector<OutputStatement> writes;  // the WRITE and PRINT statements, by FSTWRT's first argument
  std::string listing_dir;  // the folder of the listing, for a relative WTRDIR

  const CallDef* find_call(const std::string& name) const {
    for (const CallDef& c : calls) {
      if (c.name == name) return &c;
    }
    return nullptr;
  }
  const CallDef* find_function(const std::string& name) const {
    for (const CallDef& c : functions) {
      if (c.name == name) return &c;
    }
    return nullptr;
  }
  const Subprogram* find_subprogram(const std::string& name) const {
    for (const Subprogram& s : subprograms) {
      if (s.name == name) return &s;
    }
    return nullptr;
  }
};

}  // namespace intgrl::lang::fst
