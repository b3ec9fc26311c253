// The checker: Listing -> CheckedModel.
//
// Resolves every name to a symbol, classifies the statements of each
// segment into sort units with the names they define and use, finds the
// integrators, and reports what CSMP's translator would: unknown functions,
// misplaced blocks, undefined names (set to zero, message 130), an
// integrator output that another statement also sets.
#pragma once

#include <array>
#include <cstdint>
#include <optional>
#include <string>
#include <unordered_map>
#include <vector>

#include "lang/ast.h"
#include "lang/csmp_rules.h"
#include "lang/diagnostic.h"
#include "lang/id_list.h"

namespace intgrl::lang {

enum class Dialect {
  Auto,    // DSL/VS if the deck has a DERIVATIVE, CONTRL or SAVE card, CSMP III otherwise
  Csmp3,   // DYNAMIC sorted and evaluated at every derivative evaluation
  DslVs,   // DYNAMIC procedural once per step; DERIVATIVE at every evaluation
  Fst,     // FST (lang/fst/): sorted like CSMP III; a CALL may change its inputs
};

enum class SymbolKind : std::uint8_t {
  Variable,    // set by a statement (or never set: then zero, message 130)
  State,       // the output of an INTGRL
  Data,        // named on a CONST, PARAM or INCON card
  System,      // TIME, DELT, FINTIM, ...
  Predefined,  // PI
};

// 40 bytes, where a large model has hundreds of thousands of element
// symbols: the name is not kept in it (CheckedModel::symbol_name makes it).
struct Symbol {
  // Where the name is: an index into CheckedModel::names, or kElement | the
  // index of the symbol's array in CheckedModel::arrays.
  static constexpr std::uint32_t kElement = 0x80000000u;
  std::uint32_t name_ref = 0;
  SymbolKind kind = SymbolKind::Variable;
  bool assigned = false;      // some statement sets it
  bool is_integer = false;
  SourceSpan first_def;
  SourceSpan first_use;
  bool element() const { return (name_ref & kElement) != 0; }
};

// One integrator: `output = INTGRL(ic, derivative)`, or MODINT (whose
// derivative the compiler builds from its mode arguments).
struct Integrator {
  int state = -1;  // symbol id of the output
  const Expr* ic = nullptr;
  const Expr* derivative = nullptr;  // null for MODINT and the array form
  const Stmt* stmt = nullptr;
  // The array form Y=INTGRL(IC,X,N) makes one integrator per element: Y(k)
  // starts at IC(k) (ic_symbol; or at the scalar `ic` when IC is not an
  // array) and integrates X(k) (rate_symbol).
  int ic_symbol = -1;
  int rate_symbol = -1;
};

// A one-dimensional array (STORAGE, or made by the array INTGRL form). Its
// elements are the symbols first .. first+length-1, named "A(1)" ...
// (lang/array_cards.h), so they get consecutive slots.
struct ArrayInfo {
  std::string name;
  int length = 0;
  int first = -1;
  SourceSpan span;
  bool characters = false;  // ArrayDecl::characters
};

// A unit of the sort: one statement of a sorted section (a block IF moves as
// one), or a whole procedural section.
struct SortUnit {
  std::vector<const Stmt*> statements;
  IdList defs;  // symbols it sets (an INTGRL sets none: its output is a state)
  IdList uses;  // symbols it reads
  SourceSpan span;
  std::string label;      // for cycle messages and dumps
  // A memory block's output is known from its history: if the section has a
  // cycle, edges into this unit are dropped to break it (CSMP message 115).
  bool breaks_cycles = false;
  // Y=IMPL(IC,P,FOFY) and its loop (csmp-language.md 7.1): the statements,
  // the IMPL first, run in written order and repeat until Y converges.
  bool implicit_loop = false;
};

struct CheckedSection {
  bool sorted = true;
  std::vector<SortUnit> units;
};

// The roles the segments play at run time.
enum class Phase { Initial, StepStart, Derivative, Terminal };
constexpr int kPhaseCount = 4;
const char* PhaseName(Phase p);

struct CheckedModel {
  const Listing* listing = nullptr;
  // The names the listing knows the system variables by: kSystemNames, or
  // what a RENAME card made of them.
  SystemNames system_names = OwnSystemNames();
  Dialect dialect = Dialect::DslVs;
  std::vector<Symbol> symbols;
  std::vector<std::string> names;  // of the symbols that are not array elements
  std::unordered_map<std::string, int> symbol_index;
  std::vector<Integrator> integrators;
  std::vector<CheckedSection> phases[kPhaseCount];
  std::vector<std::string> table_names;  // FUNCTION tables named by AFGEN/NLFGEN
  std::vector<ArrayInfo> arrays;

  int find(const std::string& name) const;
  // A symbol's name, "A(3)" for an array element (lang/array_cards.h).
  std::string symbol_name(int id) const;
  const std::string& system_name(SystemName n) const { return system_names[static_cast<int>(n)]; }
  bool is_system_name(const std::string& name) const;
  const ArrayInfo* find_array(const std::string& name) const;
  std::vector<CheckedSection>& phase(Phase p) { return phases[static_cast<int>(p)]; }
  const std::vector<CheckedSection>& phase(Phase p) const { return phases[static_cast<int>(p)]; }
};

// The value of a subscript known when the listing is checked (a number,
// possibly signed; a REAL one truncated as a store into an integer would),
// or nothing if it is computed at run time.
std::optional<long> ConstantSubscript(const Expr& e);


CheckedModel Check(const Listing& listing, Dialect dialect, DiagnosticSink& diags);

}  // namespace intgrl::lang
