// The checker: symbols, integrators, sort units and the translator's checks.
#include "lang/sema.h"

#include <algorithm>
#include <array>
#include <cmath>

#include <fmt/format.h>

#include "lang/array_cards.h"
#include "lang/csmp_rules.h"
#include "lang/element_name.h"
#include "lang/fst/output_statement.h"
#include "lang/limits.h"
#include "lang/statement_parser.h"
#include "lang/suggest.h"
#include "stdlib/functions.h"

namespace intgrl::lang {
namespace {

// A name as its author wrote it: the FST front end stores a FORTRAN
// subprogram's local as SUB.NAME (SUB#2.NAME for the second CALL's copy),
// which is NAME in SUB. A CSMP name has no dot.
std::string AsWritten(const std::string& name) {
  const std::size_t dot = name.find('.');
  if (dot == std::string::npos) return name;
  const std::string sub = name.substr(0, std::min(dot, name.find('#')));
  return name.substr(dot + 1) + " in " + sub;
}

// The names to suggest for `name`, as written: for a subprogram's local the
// other locals of the same copy (SUB.ZETA for SUB.ZETB: ZETA), else the
// listing's own names.
std::vector<std::string> NamesBeside(const std::string& name, const std::vector<std::string>& known) {
  const std::size_t dot = name.find('.');
  const std::string prefix = dot == std::string::npos ? "" : name.substr(0, dot + 1);
  std::vector<std::string> out;
  for (const std::string& k : known) {
    const std::size_t k_dot = k.find('.');
    if (prefix.empty() ? k_dot == std::string::npos : k.starts_with(prefix)) out.push_back(k.substr(prefix.size()));
  }
  return out;
}

// Y = IMPL(IC, P, FOFY). Its sort unit holds its loop too and says so
// (SortUnit::implicit_loop), for the compiler.
bool IsImplStatement(const Stmt& s) {
  return s.kind == StmtKind::Assign && s.value && s.value->kind == ExprKind::Call &&
         s.value->name == "IMPL" && s.targets.size() == 1;
}

// The symbol of the element A(k) of a declared array, or -1. An array's
// elements are the consecutive symbols first .. first + length - 1 and have
// no entry in symbol_index (a large model's arrays have hundreds of
// thousands; the entries took more time and memory than the rest of the
// checker): their names are resolved here.
int FindElement(const CheckedModel& model, const std::string& name) {
  ElementRef e;
  if (!SplitElementName(name, e)) return -1;
  for (const ArrayInfo& a : model.arrays) {
    if (a.name == e.array) return e.index <= a.length ? a.first + static_cast<int>(e.index) - 1 : -1;
  }
  return -1;
}

class Checker {
 public:
  Checker(const Listing& listing, Dialect dialect, DiagnosticSink& diags)
      : listing_(listing), diags_(diags) {
    model_.listing = &listing;
    // DERIVATIVE, CONTRL and SAVE are DSL/VS cards; CSMP III has none of them.
    if (dialect == Dialect::Auto) {
      dialect = listing.has_derivative || listing.has_dslvs_cards ? Dialect::DslVs : Dialect::Csmp3;
    }
    model_.dialect = dialect;
  }

  CheckedModel Run(bool dialect_forced) {
    strict_csmp3_ = model_.dialect == Dialect::Csmp3 && (dialect_forced || !listing_.has_include);
    DeclareFixedSymbols();
    DeclareArrays();
    DeclareDataNames();
    DeclareIntegers();
    CollectTables();
    FindIntegrators();
    for (int k = 0; k < kSegmentCount; ++k) CheckSegment(listing_.segments[k]);
    CheckOutputNames();
    for (const Segment& seg : listing_.segments) {
      for (const Section& section : seg.sections) WarnCardTypos(section.statements);
    }
    ReportUndefined();
    CheckNameLengths();
    return std::move(model_);
  }

 private:
  int Intern(const std::string& name, SymbolKind kind) {
    if (int element = FindElement(model_, name); element >= 0) return element;
    auto [it, added] = model_.symbol_index.try_emplace(name, static_cast<int>(model_.symbols.size()));
    if (added) {
      model_.names.push_back(name);
      Symbol& s = model_.symbols.emplace_back();
      s.name_ref = static_cast<std::uint32_t>(model_.names.size() - 1);
      s.kind = kind;
    }
    return it->second;
  }

  // The name of a symbol that is no array element (ForEachNonElement's).
  const std::string& NonElementName(const Symbol& s) const { return model_.names[s.name_ref]; }

  void DeclareFixedSymbols() {
    ApplyRenames();
    for (const std::string& name : model_.system_names) Intern(name, SymbolKind::System);
  }

  // RENAME TIME=DISP (csmp-language.md 2.6, 5.5): the system variable is
  // DISP from then on, and TIME an ordinary name the model may use. A
  // system variable is renamed once, to a name no other system variable has.
  void ApplyRenames() {
    std::array<const RenameItem*, kSystemNames.size()> done{};
    for (const RenameItem& r : listing_.renames) {
      int k = SystemNameIndex(r.from.name);
      if (k < 0) {
        diags_.report(DiagCode::BadRename, r.from.span,
                      "RENAME renames a system variable (TIME, DELT, DELMIN, DELMAX, FINTIM, PRDEL, "
                      "OUTDEL, KEEP), not " + r.from.name);
        continue;
      }
      if (done[k] != nullptr) {
        diags_.report(DiagCode::BadRename, r.from.span, r.from.name + " is renamed twice")
            .notes.push_back(DiagNote{done[k]->from.span, "the first RENAME of it"});
        continue;
      }
      if (const std::string* taken = SystemNameTaken(r.to.name, k)) {
        diags_.report(DiagCode::BadRename, r.to.span,
                      r.to.name + " is already the name of the system variable " + *taken);
        continue;
      }
      done[k] = &r;
      model_.system_names[k] = r.to.name;
    }
  }

  // The system variable other than `k` now known by `name`, or null (the
  // cards are read in order: RENAME TIME=DELT is refused unless DELT was
  // renamed before).
  const std::string* SystemNameTaken(const std::string& name, int k) const {
    for (int j = 0; j < static_cast<int>(kSystemNames.size()); ++j) {
      if (j != k && model_.system_names[j] == name) return &model_.system_names[j];
    }
    return nullptr;
  }

  void DeclareDataNames() {
    for (const RunDeck& deck : listing_.runs) {
      for (const DataCard& card : deck.data) {
        for (const DataItem& item : card.items) {
          if (card.kind == DataKind::Table && !CheckElementName(item.name, item.span)) continue;
          if (card.kind != DataKind::Table && IsArray(item.name, item.span, "give its elements on a TABLE card, ")) continue;
          int id = Intern(item.name, SymbolKind::Data);
          Symbol& s = model_.symbols[id];
          if (s.kind == SymbolKind::System) {
            diags_.report(DiagCode::MisplacedStatement, item.span,
                          item.name + " is a system variable; set it on the CONTRL or TIMER card");
            continue;
          }
          s.kind = SymbolKind::Data;
          if (!s.first_def.loc.valid()) s.first_def = item.span;
          // A value written as an integer is still REAL: only FIXED makes integers.
        }
      }
    }
  }

  // ---- arrays (csmp-language.md 2.6, 4.4, 4.5) ----

  // STORAGE arrays, then the arrays the INTGRL array form makes by itself.
  void DeclareArrays() {
    ReserveElementSymbols();
    for (const ArrayDecl& a : listing_.storage) DeclareArray(a.name, a.length, a.span, a.characters);
    const Segment& seg = listing_.segment(DerivativeSegment());
    for (const Section& section : seg.sections) {
      for (const StmtPtr& st : section.statements) {
        if (IsArrayIntgrl(*st)) DeclareIntgrlArrays(*st);
      }
    }
    for (const MemoryDecl& m : listing_.memory) DeclareMemory(m);
  }

  // The symbols of every element the cards declare, allocated at once: a
  // vector grown by doubling writes each element two times over (and a
  // large model's page faults cost as much as its setup's instructions).
  // An estimate: an array INTGRL counts three arrays, IC maybe a scalar, and
  // capacity never written is never touched.
  void ReserveElementSymbols() {
    std::size_t elements = 0;
    for (const ArrayDecl& a : listing_.storage) elements += static_cast<std::size_t>(std::max(a.length, 0));
    for (const MemoryDecl& m : listing_.memory) elements += static_cast<std::size_t>(std::max(m.item.length, 0));
    for (const Section& section : listing_.segment(DerivativeSegment()).sections) {
      for (const StmtPtr& st : section.statements) {
        if (!IsArrayIntgrl(*st)) continue;
        std::optional<long> n = ConstantSubscript(*st->value->args[2]);
        if (n && *n > 0) elements += 3 * std::min(static_cast<std::size_t>(*n), kMaxArrayElements);
      }
    }
    if (elements == 0) return;
    // And room for the names interned after the arrays (a few dozen in most
    // listings): the first of them past the capacity doubled the vector,
    // which wrote the 300,000 element symbols of a large model once more.
    constexpr std::size_t kLaterNames = 4096;
    const std::size_t capacity = std::min(elements, kMaxTotalArrayElements) + kLaterNames;
    model_.symbols.reserve(model_.symbols.size() + capacity);
  }

  bool DeclareArray(const std::string& name, int length, SourceSpan span, bool characters = false) {
    if (const ArrayInfo* old = model_.find_array(name)) {
      if (old->length >= length) return true;
      diags_.report(DiagCode::BadStorage, span,
                    name + " has " + std::to_string(old->length) + " elements, not " +
                        std::to_string(length))
          .notes.push_back(DiagNote{old->span, "where its size is given"});
      return false;
    }
    if (model_.is_system_name(name) || model_.symbol_index.contains(name)) {
      diags_.report(DiagCode::BadStorage, span, name + " is already a variable; it cannot be an array");
      return false;
    }
    // Every element is a named variable: bound them all (lang/limits.h).
    if (array_elements_ + static_cast<std::size_t>(length) > kMaxTotalArrayElements) {
      diags_.report(DiagCode::ArrayTooLarge, span,
                    "the arrays of a listing have at most " + std::to_string(kMaxTotalArrayElements) +
                        " elements in all; " + name + " would make " +
                        std::to_string(array_elements_ + static_cast<std::size_t>(length)));
      return false;
    }
    array_elements_ += static_cast<std::size_t>(length);
    ArrayInfo a{name, length, static_cast<int>(model_.symbols.size()), span, characters};
    // The elements are not interned: FindElement resolves their names, and
    // CheckedModel::symbol_name makes them.
    Symbol element;  // a plain variable, unset
    element.name_ref = Symbol::kElement | static_cast<std::uint32_t>(model_.arrays.size());
    model_.symbols.insert(model_.symbols.end(), static_cast<std::size_t>(length), element);
    model_.arrays.push_back(a);
    return true;
  }

  // Y=INTGRL(IC,X,N): Y, X and (if it is a name) IC are arrays of N elements.
  void DeclareIntgrlArrays(const Stmt& s) {
    const Expr& call = *s.value;
    std::optional<long> n = ConstantSubscript(*call.args[2]);
    if (!n || *n < 1 || call.args[2]->kind != ExprKind::Number) {
      diags_.report(DiagCode::BadStorage, call.args[2]->span,
                    "the array form INTGRL(IC,X,N) needs N, the number of elements, as a whole number");
      return;
    }
    if (static_cast<std::size_t>(*n) > kMaxArrayElements) {
      diags_.report(DiagCode::ArrayTooLarge, call.args[2]->span,
                    "an array has 1 to " + std::to_string(kMaxArrayElements) + " elements, not " +
                        std::to_string(*n));
      return;
    }
    if (call.args[1]->kind != ExprKind::Name) {
      diags_.report(DiagCode::ArrayUse, call.args[1]->span,
                    "the array form INTGRL(IC,X,N) integrates an array: X must be its name");
      return;
    }
    int length = static_cast<int>(*n);
    bool ok = DeclareArray(s.targets[0].name, length, s.targets[0].span) &&
              DeclareArray(call.args[1]->name, length, call.args[1]->span);
    if (ok && call.args[0]->kind == ExprKind::Name) DeclareArray(call.args[0]->name, length, call.args[0]->span);
  }

  // MEMORY / HISTORY (csmp-language.md 4.5): storage for user-written
  // memory subprograms in FORTRAN, which the CSMP translator calls on its
  // own and intgrl does not (it runs the subprograms after STOP only where
  // the listing calls them). The named storage is declared as an array (a
  // name without a size: a scalar) so a listing that reads it still checks;
  // a warning says that no memory subprogram will update it.
  void DeclareMemory(const MemoryDecl& m) {
    const char* card = m.history ? "HISTORY" : "MEMORY";
    if (m.item.length > 0) DeclareArray(m.item.name, m.item.length, m.item.span);
    diags_.report(Severity::Warning, DiagCode::Unsupported, m.item.span,
                  std::string(card) + " declares storage for a user-written FORTRAN memory "
                  "subprogram, which intgrl does not call; only the listing's statements (and the "
                  "subroutines they CALL) set " + m.item.name);
  }

  // A name on a data card or a FIXED card that is a whole array: an error.
  bool IsArray(const std::string& name, SourceSpan span, const char* hint = nullptr) {
    const ArrayInfo* a = model_.find_array(name);
    if (a == nullptr) return false;
    std::string range = name + "(1-" + std::to_string(a->length) + ")";
    diags_.report(DiagCode::ArrayUse, span,
                  name + " is an array; " + (hint != nullptr ? hint : "name one element, ") +
                      (hint != nullptr ? range : name + "(I)"));
    return true;
  }

  // "A(3)" from a TABLE or output card: A must be an array with a 3rd element.
  bool CheckElementName(const std::string& element, SourceSpan span) {
    std::size_t open = element.find('(');
    if (open == std::string::npos) return true;
    std::string name = element.substr(0, open);
    long k = std::stol(element.substr(open + 1));
    const ArrayInfo* a = model_.find_array(name);
    if (a == nullptr) {
      diags_.report(DiagCode::ArrayUse, span, name + " is not an array (no STORAGE card declares it)");
      return false;
    }
    return CheckBound(*a, k, span);
  }

  bool CheckBound(const ArrayInfo& a, long k, SourceSpan span) {
    if (k >= 1 && k <= a.length) return true;
    diags_.report(DiagCode::SubscriptRange, span,
                  "subscript " + std::to_string(k) + " is outside " + a.name + "(1-" +
                      std::to_string(a.length) + ")")
        .notes.push_back(DiagNote{a.span, "where its size is given"});
    return false;
  }

  // Y = INTGRL(IC, X, N): the array form of the integrator (INTGRL is
  // blocks.def's Integrator row).
  static bool IsArrayIntgrl(const Stmt& s) {
    const stdlib::Block* b = BlockOf(s);
    return b != nullptr && b->kind == stdlib::BlockKind::Integrator && s.value->args.size() == 3 &&
           s.targets.size() == 1 && !s.index;
  }

  // A(k) or A(I) read in an expression: element k, or (for a subscript
  // computed at run time) every element, so the sort orders the statement
  // after everything that sets any of them.
  void UseElement(const Expr& e, const ArrayInfo& a, SortUnit& unit) {
    if (e.args.size() != 1) {
      diags_.report(DiagCode::ArrayUse, e.span, a.name + " is a one-dimensional array: " + a.name + "(I)");
      return;
    }
    if (std::optional<long> k = ConstantSubscript(*e.args[0])) {
      if (CheckBound(a, *k, e.args[0]->span)) UseSymbol(a.first + static_cast<int>(*k) - 1, e.span, unit);
      return;
    }
    UseExpr(*e.args[0], unit);
    UseElements(a.first, a.length, e.span, unit);
  }

  // Symbols first .. first + count - 1 read (a whole array). A unit that
  // reads them all already is left as it is: every id in a unit's uses was
  // added with its first use set (UseSymbol, UseName, or a PROCEDURE's
  // inner unit), so reading them again changes nothing. The heat
  // equation's PROCEDURE reads U five times over, 100,000 elements each.
  void UseElements(int first, int count, SourceSpan span, SortUnit& unit) {
    if (ContainsAll(unit.uses, first, count)) return;
    for (int k = 0; k < count; ++k) UseSymbol(first + k, span, unit);
  }

  static bool ContainsAll(const IdList& list, int first, int count) {
    if (list.size() < static_cast<std::size_t>(count)) return false;
    for (int k = 0; k < count; ++k) {
      if (!list.contains(first + k)) return false;
    }
    return true;
  }

  void UseSymbol(int id, SourceSpan span, SortUnit& unit) {
    Symbol& s = model_.symbols[id];
    if (!s.first_use.loc.valid()) s.first_use = span;
    unit.uses.add(id);
  }

  // The symbols `A(k) = ...` sets: one, or all for a computed subscript.
  std::vector<int> ElementTargets(const Stmt& s, SortUnit& unit) {
    const Target& t = s.targets[0];
    const ArrayInfo* a = model_.find_array(t.name);
    if (a == nullptr) {
      diags_.report(DiagCode::ArrayUse, t.span, t.name + " is not an array (no STORAGE card declares it)");
      return {};
    }
    if (std::optional<long> k = ConstantSubscript(*s.index)) {
      if (!CheckBound(*a, *k, s.index->span)) return {};
      return {a->first + static_cast<int>(*k) - 1};
    }
    UseExpr(*s.index, unit);
    std::vector<int> all;
    for (int k = 0; k < a->length; ++k) all.push_back(a->first + k);
    return all;
  }

  // FIXED I, J: integer variables with FORTRAN integer arithmetic.
  void DeclareIntegers() {
    for (const NameRef& n : listing_.fixed) {
      if (const ArrayInfo* a = model_.find_array(n.name)) {
        for (int k = 0; k < a->length; ++k) model_.symbols[a->first + k].is_integer = true;
        continue;
      }
      int id = Intern(n.name, SymbolKind::Variable);
      model_.symbols[id].is_integer = true;
    }
  }

  void CollectTables() {
    for (const RunDeck& deck : listing_.runs) {
      for (const FunctionTable& t : deck.functions) {
        if (t.x.empty()) continue;  // reported by the parser
        if (std::find(table_names_.begin(), table_names_.end(), t.name) == table_names_.end()) {
          table_names_.push_back(t.name);
        }
      }
    }
  }

  // A DSL/VS deck with a DERIVATIVE section: DYNAMIC runs once per step and
  // DERIVATIVE at every evaluation. A DSL/VS deck (CONTRL, SAVE) without one
  // has its state equations in DYNAMIC, which then plays DERIVATIVE's part,
  // as ACSL treats a program with no explicit sections [INF, §9].
  bool SplitDynamic() const { return model_.dialect == Dialect::DslVs && listing_.has_derivative; }

  // Which segment an INTGRL may stand in: the one evaluated at every
  // derivative evaluation.
  SegmentKind DerivativeSegment() const {
    return SplitDynamic() ? SegmentKind::Derivative : SegmentKind::Dynamic;
  }

  void FindIntegrators() {
    const Segment& seg = listing_.segment(DerivativeSegment());
    for (const Section& section : seg.sections) {
      for (const StmtPtr& s : section.statements) {
        if (IsIntgrlStatement(*s)) AddIntegrator(*s);
      }
    }
  }

  // The block a statement `Y = BLOCK(...)` calls, or null.
  static const stdlib::Block* BlockOf(const Stmt& s) {
    if (s.kind != StmtKind::Assign || !s.value || s.value->kind != ExprKind::Call) return nullptr;
    return stdlib::FindBlock(s.value->name);
  }

  static bool IsIntgrlStatement(const Stmt& s) {
    const stdlib::Block* b = BlockOf(s);
    return b != nullptr && (b->kind == stdlib::BlockKind::Integrator ||
                            b->kind == stdlib::BlockKind::ModeIntegrator);
  }

  static bool ArityOk(const stdlib::Block& b, std::size_t n) {
    return static_cast<int>(n) >= b.min_args && static_cast<int>(n) <= b.max_args;
  }

  // Y=INTGRL(IC,X,N): N integrators, one per element, contiguous states.
  void AddArrayIntegrator(const Stmt& s) {
    const Expr& call = *s.value;
    const ArrayInfo* y = model_.find_array(s.targets[0].name);
    const ArrayInfo* x = call.args[1]->kind == ExprKind::Name ? model_.find_array(call.args[1]->name) : nullptr;
    std::optional<long> n = ConstantSubscript(*call.args[2]);
    if (y == nullptr || x == nullptr || !n) return;  // reported by DeclareIntgrlArrays
    const ArrayInfo* ic = call.args[0]->kind == ExprKind::Name ? model_.find_array(call.args[0]->name) : nullptr;
    // Room for the N at once (doubled up to 100,000 the vector wrote them
    // twice over), still growing geometrically over many array INTGRLs.
    std::vector<Integrator>& all = model_.integrators;
    const std::size_t needed = all.size() + static_cast<std::size_t>(*n);
    if (needed > all.capacity()) all.reserve(std::max(needed, 2 * all.capacity()));
    for (int k = 0; k < static_cast<int>(*n); ++k) {
      Symbol& sym = model_.symbols[y->first + k];
      if (sym.kind == SymbolKind::State) {
        diags_.report(DiagCode::StateRedefined, s.targets[0].span,
                      model_.symbol_name(y->first + k) + " is the output of two INTGRL statements");
        return;
      }
      sym.kind = SymbolKind::State;
      sym.assigned = true;
      sym.first_def = s.targets[0].span;
      Integrator in{y->first + k, ic == nullptr ? call.args[0].get() : nullptr, nullptr, &s};
      in.ic_symbol = ic == nullptr ? -1 : ic->first + k;
      in.rate_symbol = x->first + k;
      model_.integrators.push_back(in);
    }
  }

  void AddIntegrator(const Stmt& s) {
    const stdlib::Block& block = *BlockOf(s);
    if (IsArrayIntgrl(s)) {
      AddArrayIntegrator(s);
      return;
    }
    if (s.index) return;  // reported when the assignment is checked
    if (s.targets.size() != 1 || !ArityOk(block, s.value->args.size())) return;  // reported later
    int id = Intern(s.targets[0].name, SymbolKind::State);
    Symbol& sym = model_.symbols[id];
    for (const Integrator& other : model_.integrators) {
      if (other.state == id) {
        diags_.report(DiagCode::StateRedefined, s.targets[0].span,
                      s.targets[0].name + " is the output of two INTGRL statements")
            .notes.push_back(DiagNote{other.stmt->span, "the first INTGRL for it"});
        return;
      }
    }
    if (sym.kind == SymbolKind::System) return;  // reported when the assignment is checked
    sym.kind = SymbolKind::State;
    sym.assigned = true;
    sym.first_def = s.targets[0].span;
    const Expr* derivative =
        block.kind == stdlib::BlockKind::Integrator ? s.value->args[1].get() : nullptr;
    model_.integrators.push_back(Integrator{id, s.value->args[0].get(), derivative, &s});
  }

  Phase PhaseOf(SegmentKind kind) const {
    switch (kind) {
      case SegmentKind::Initial: return Phase::Initial;
      case SegmentKind::Dynamic:
        return SplitDynamic() ? Phase::StepStart : Phase::Derivative;
      case SegmentKind::Derivative: return Phase::Derivative;
      case SegmentKind::Terminal: return Phase::Terminal;
    }
    return Phase::Derivative;
  }

  // Which segments are sorted: CSMP III sorts INITIAL and DYNAMIC; DSL/VS
  // (after ACSL) runs INITIAL and DYNAMIC in written order and sorts only
  // DERIVATIVE. NOSORT makes any section procedural; TERMINAL always is.
  bool SegmentSorts(SegmentKind kind) const {
    if (kind == SegmentKind::Terminal) return false;
    if (model_.dialect == Dialect::DslVs) return kind == (SplitDynamic() ? SegmentKind::Derivative : SegmentKind::Dynamic);
    return true;
  }

  void CheckSegment(const Segment& seg) {
    if (seg.kind == SegmentKind::Derivative && model_.dialect == Dialect::Csmp3 && seg.present) {
      diags_.report(DiagCode::MisplacedStatement, seg.span,
                    "DERIVATIVE belongs to the DSL/VS dialect, but --dialect csmp3 was asked for");
      return;
    }
    segment_ = seg.kind;
    for (const Section& section : seg.sections) {
      CheckedSection out;
      out.sorted = section.sorted && SegmentSorts(seg.kind);
      sorted_section_ = out.sorted;
      if (out.sorted) {
        for (std::size_t i = 0; i < section.statements.size(); ++i) {
          if (IsImplStatement(*section.statements[i])) {
            i = AddImplicitLoop(section, i, out);
            continue;
          }
          out.units.push_back(MakeUnit({section.statements[i].get()}));
        }
      } else if (!section.statements.empty()) {
        std::vector<const Stmt*> all;
        for (const StmtPtr& s : section.statements) all.push_back(s.get());
        out.units.push_back(MakeUnit(all));
      }
      if (out.sorted) CheckSortedSection(out);
      CheckLabels(section, out.sorted);
      if (!out.units.empty()) model_.phase(PhaseOf(seg.kind)).push_back(std::move(out));
    }
  }

  // ---- IMPL (csmp-language.md 7.1) ----

  // Y=IMPL(IC,P,FOFY) at statements[i] and the statements after it up to
  // the one that sets FOFY: one sort unit, run in written order and
  // repeated until |Y-FOFY| <= P*|Y|. Inside it Y is read before it is set,
  // so it is no algebraic loop. Returns the index of the loop's last
  // statement. Message 112 when FOFY is not the output of a statement after
  // the IMPL, or Y is not read in the loop.
  std::size_t AddImplicitLoop(const Section& section, std::size_t i, CheckedSection& out) {
    const Stmt& impl = *section.statements[i];
    const Expr& call = *impl.value;
    if (call.args.size() != 3) {
      diags_.report(DiagCode::ArgumentCount, call.span, "IMPL is used as Y=IMPL(IC,P,FOFY)");
      return i;
    }
    const Expr& fofy = *call.args[2];
    std::size_t last = i;
    for (std::size_t j = i + 1; j < section.statements.size() && last == i; ++j) {
      const Stmt& s = *section.statements[j];
      if (s.kind == StmtKind::Assign && !s.index && s.targets.size() == 1 &&
          fofy.kind == ExprKind::Name && s.targets[0].name == fofy.name) {
        last = j;
      }
    }
    if (last == i) {
      diags_.report(DiagCode::ImplStructure, fofy.span,
                    "IMPL's third argument must be the output of the last statement of its loop, "
                    "a statement after the IMPL in this section");
      return i;
    }
    std::vector<const Stmt*> statements;
    for (std::size_t j = i; j <= last; ++j) statements.push_back(section.statements[j].get());
    implicit_loop_ = &impl;
    SortUnit unit = MakeUnit(statements);
    implicit_loop_ = nullptr;
    const std::string& y = impl.targets[0].name;
    int y_id = model_.find(y);
    if (y_id < 0 || !unit.uses.contains(y_id)) {
      diags_.report(DiagCode::ImplStructure, impl.targets[0].span,
                    "the loop of IMPL must read its output " + y + " on the right of an '='");
    }
    unit.uses.erase_if([&](int u) { return unit.defs.contains(u); });
    unit.label = "IMPL " + y;
    unit.implicit_loop = true;
    out.units.push_back(std::move(unit));
    return last;
  }

  // Y = IMPL(IC, P, FOFY): reads IC and P, sets Y; FOFY is read at the end
  // of the loop.
  void CheckImpl(const Stmt& s, SortUnit& unit) {
    const Expr& call = *s.value;
    if (s.index || call.args.size() != 3) return;  // reported by AddImplicitLoop or below
    UseExpr(*call.args[0], unit);
    UseExpr(*call.args[1], unit);
    UseExpr(*call.args[2], unit);
    Define(Intern(s.targets[0].name, SymbolKind::Variable), s.targets[0], unit);
  }

  SortUnit MakeUnit(const std::vector<const Stmt*>& statements) {
    SortUnit unit;
    unit.statements = statements;
    unit.span = statements.front()->span;
    unit.label = statements.size() == 1 ? statements.front()->text : "NOSORT block";
    for (const Stmt* s : statements) {
      std::size_t first = diags_.all().size();
      CheckStatement(*s, unit, 0);
      // A statement made by a macro: point at the use as well as the body.
      if (s->expanded_at.loc.valid()) {
        diags_.AddNoteSince(first, DiagNote{s->expanded_at, "in the expansion used here"});
      }
    }
    if (statements.size() > 1) unit.label = "NOSORT block";
    return unit;
  }

  void CheckStatement(const Stmt& s, SortUnit& unit, int if_depth) {
    switch (s.kind) {
      case StmtKind::Assign: CheckAssignment(s, unit, if_depth); break;
      case StmtKind::LogicalIf:
        UseExpr(*s.condition, unit);
        for (const StmtPtr& b : s.body) CheckStatement(*b, unit, if_depth + 1);
        break;
      case StmtKind::BlockIf:
        for (const IfBranch& br : s.branches) {
          if (br.condition) UseExpr(*br.condition, unit);
          for (const StmtPtr& b : br.body) CheckStatement(*b, unit, if_depth + 1);
        }
        break;
      case StmtKind::Procedure: CheckProcedure(s, unit); break;
      case StmtKind::Do: CheckDo(s, unit); break;
      case StmtKind::ArithmeticIf: UseExpr(*s.condition, unit); break;
      case StmtKind::Goto:
      case StmtKind::Continue: break;
    }
  }

  // DO n I=start,end[,step]: sets I, reads its limits.
  void CheckDo(const Stmt& s, SortUnit& unit) {
    for (const ExprPtr& a : s.args) UseExpr(*a, unit);
    const Target& var = s.targets[0];
    int id = Intern(var.name, SymbolKind::Variable);
    Symbol& sym = model_.symbols[id];
    if (sym.kind == SymbolKind::System || sym.kind == SymbolKind::State) {
      diags_.report(DiagCode::MisplacedStatement, var.span, var.name + " cannot be a DO variable");
      return;
    }
    sym.assigned = true;
    if (!sym.first_def.loc.valid()) sym.first_def = var.span;
    unit.defs.add(id);
  }

  // A PROCEDURE is one unit: it sets its declared outputs and whatever it
  // assigns, and reads its declared inputs and whatever it reads before
  // setting it. Its statements run in written order, with their own labels.
  void CheckProcedure(const Stmt& s, SortUnit& unit) {
    if (IsUserCall(s)) {
      // Not replaced by the FORTRAN after STOP (lang/fst/csmp_subprograms.h).
      diags_.report(DiagCode::Unsupported, s.span,
                    "CALL " + s.block_name + ": no SUBROUTINE " + s.block_name +
                        " follows STOP; intgrl runs the FORTRAN subroutines after STOP (called from a "
                        "PROCEDURE or a NOSORT section) and knows CALL RERUN and CALL DEBUG(N, T)");
      return;
    }
    bool was_in_procedure = in_procedure_;
    in_procedure_ = true;
    SortUnit inner;
    for (const StmtPtr& b : s.body) CheckStatement(*b, inner, 0);
    in_procedure_ = was_in_procedure;
    // FST: a CALL passes by reference, so its subroutine may assign an
    // INPUT argument; that changes the variable but does not set it for the
    // sort (lang/fst/inline_calls.h).
    if (model_.dialect == Dialect::Fst) {
      for (const Target& t : s.inputs) {
        int id = model_.find(t.name);
        if (id >= 0) inner.defs.erase(id);
      }
    }
    // The same ids in the same order either way; a copy costs no probe per id.
    if (unit.defs.empty()) {
      unit.defs = inner.defs;
    } else {
      for (int d : inner.defs) unit.defs.add(d);
    }
    for (int u : inner.uses) {
      if (!inner.defs.contains(u)) unit.uses.add(u);
    }
    // A header name that is an array (STORAGE, or made by an array INTGRL)
    // stands for all of its elements.
    for (const Target& t : s.targets) {
      // An array the body sets whole already (UDOT(I) in a DO loop): each
      // element is marked assigned with its first definition (DefinedAlready).
      const ArrayInfo* a = model_.find_array(t.name);
      if (a != nullptr && ContainsAll(unit.defs, a->first, a->length)) continue;
      for (int id : HeaderSymbols(t)) {
        Symbol& sym = model_.symbols[id];
        sym.assigned = true;
        if (!sym.first_def.loc.valid()) sym.first_def = t.span;
        unit.defs.add(id);
      }
    }
    for (const Target& t : s.inputs) {
      if (const ArrayInfo* a = model_.find_array(t.name)) {
        UseElements(a->first, a->length, t.span, unit);
        continue;
      }
      for (int id : HeaderSymbols(t)) UseSymbol(id, t.span, unit);
    }
    CheckLabelScope(s.body);
    unit.label = "PROCEDURE " + s.block_name;
  }

  // The symbols a PROCEDURE header's name stands for: the variable, or every
  // element of the array of that name.
  std::vector<int> HeaderSymbols(const Target& t) {
    if (const ArrayInfo* a = model_.find_array(t.name)) {
      std::vector<int> all;
      for (int k = 0; k < a->length; ++k) all.push_back(a->first + k);
      return all;
    }
    return {Intern(t.name, SymbolKind::Variable)};
  }

  void CheckAssignment(const Stmt& s, SortUnit& unit, int if_depth) {
    const stdlib::Block* block = BlockOf(s);
    if (s.targets.size() != 1) {
      ReportNotAMacro(s);
      return;
    }
    const Target& target = s.targets[0];
    if (target.name == kRerunFlag && segment_ != SegmentKind::Terminal) {
      diags_.report(DiagCode::RerunOutsideTerminal, s.span,
                    "CALL RERUN may be used only in TERMINAL (message 100)");
      return;
    }
    if (block != nullptr && block->kind == stdlib::BlockKind::Subroutine) {
      CheckDebug(s, unit);
      return;
    }
    if (target.name == kStopFlag) {
      // FORTRAN's STOP (FST subprograms): ends the run; it sets nothing
      // the sort orders, and stands in the PROCEDURE of its CALL.
      model_.symbols[Intern(kStopFlag, SymbolKind::Variable)].assigned = true;
      return;
    }
    if (IsImplStatement(s)) {
      if (implicit_loop_ != &s) {
        diags_.report(DiagCode::BlockMisplaced, s.value->span,
                      "IMPL must stand in a sorted section (not NOSORT, PROCEDURE, IF or TERMINAL)");
      }
      CheckImpl(s, unit);
      return;
    }
    if (s.index && block != nullptr) {
      diags_.report(DiagCode::ArrayUse, s.value->span,
                    std::string(block->name) + " cannot set one array element; use the array "
                    "form Y=INTGRL(IC,X,N) or a plain name");
      return;
    }
    if (IsIntgrlStatement(s)) {
      CheckIntgrl(s, *block, unit, if_depth);
      return;
    }
    if (block != nullptr) {
      CheckBlockCall(s, *block, unit, if_depth);
    } else {
      UseExpr(*s.value, unit);
      if (!TargetIsInteger(s)) WarnIntegerDivisions(*s.value);
    }
    if (s.index) {
      const std::vector<int> targets = ElementTargets(s, unit);
      if (DefinedAlready(targets, unit)) return;
      for (int id : targets) {
        if (!Define(id, target, unit)) break;
      }
      return;
    }
    if (IsArray(target.name, target.span)) return;
    Define(Intern(target.name, SymbolKind::Variable), target, unit);
  }

  // `A, B = NAME(...)`: only a macro use has several outputs (its
  // expansion replaced every use of a macro the listing defines).
  void ReportNotAMacro(const Stmt& s) {
    const bool call = s.value && s.value->kind == ExprKind::Call;
    const std::string name = call ? s.value->name : "";
    std::string message =
        call ? name + " is not a macro of this listing, and only a macro use sets several outputs" +
                   DidYouMean(name, MacroNames())
             : "only a macro use, A, B = NAME(...), sets several outputs";
    if (listing_.macros.empty()) message += " (no MACRO card defines one)";
    SourceSpan at = call ? NameSpan(*s.value) : s.targets[1].span;
    diags_.report(DiagCode::NotAMacro, at, message);
  }

  bool TargetIsInteger(const Stmt& s) const {
    int id = model_.find(s.index ? ElementName(s.targets[0].name, 1) : s.targets[0].name);
    return id >= 0 && model_.symbols[id].is_integer;
  }

  // FORTRAN's integer arithmetic: an integer constant, a FIXED variable, and
  // + - * / ** of such.
  bool IsIntegerExpr(const Expr& e) const {
    switch (e.kind) {
      case ExprKind::Number: return e.is_integer;
      case ExprKind::Name: {
        int id = model_.find(e.name);
        return id >= 0 && model_.symbols[id].is_integer;
      }
      case ExprKind::Unary: return e.op != TokenKind::Not && IsIntegerExpr(*e.args[0]);
      case ExprKind::Binary:
        return IsArithmetic(e.op) && IsIntegerExpr(*e.args[0]) && IsIntegerExpr(*e.args[1]);
      default: return false;
    }
  }

  static bool IsArithmetic(TokenKind op) {
    return op == TokenKind::Plus || op == TokenKind::Minus || op == TokenKind::Star ||
           op == TokenKind::Slash || op == TokenKind::Power;
  }

  // The value of an expression of integer constants, if it is one.
  static std::optional<long long> IntegerConstant(const Expr& e) {
    if (e.kind == ExprKind::Number && e.is_integer && std::fabs(e.number) < 1e15) {
      return static_cast<long long>(e.number);
    }
    if (e.kind == ExprKind::Unary && e.op != TokenKind::Not) {
      std::optional<long long> v = IntegerConstant(*e.args[0]);
      if (v && e.op == TokenKind::Minus) return -*v;
      return v;
    }
    if (e.kind != ExprKind::Binary) return std::nullopt;
    std::optional<long long> a = IntegerConstant(*e.args[0]), b = IntegerConstant(*e.args[1]);
    if (!a || !b || std::llabs(*a) > 1000000000 || std::llabs(*b) > 1000000000) return std::nullopt;
    switch (e.op) {
      case TokenKind::Plus: return *a + *b;
      case TokenKind::Minus: return *a - *b;
      case TokenKind::Star: return *a * *b;
      case TokenKind::Slash: return *b == 0 ? std::nullopt : std::optional<long long>(*a / *b);
      default: return std::nullopt;
    }
  }

  // W1083: `K2A = 2*(7/10)*K1` is 0, since 7/10 is FORTRAN's integer
  // division. Warned in an expression whose result is REAL, where the
  // author most likely meant the REAL quotient; not when both operands are
  // FIXED variables (I/J is meant), and not when it divides exactly.
  void WarnIntegerDivisions(const Expr& e) {
    if (e.kind == ExprKind::Call && model_.find_array(e.name) != nullptr) return;  // a subscript
    for (const ExprPtr& a : e.args) WarnIntegerDivisions(*a);
    if (e.kind != ExprKind::Binary || e.op != TokenKind::Slash) return;
    const Expr& num = *e.args[0];
    const Expr& den = *e.args[1];
    if (!IsIntegerExpr(num) || !IsIntegerExpr(den)) return;
    if (num.kind == ExprKind::Name && den.kind == ExprKind::Name) return;
    std::optional<long long> a = IntegerConstant(num), b = IntegerConstant(den);
    if (a && b) {
      if (*b == 0 || *a % *b == 0) return;  // x/0 is the run-time fault E1027
      diags_.report(DiagCode::IntegerDivision, e.span,
                    fmt::format("{}/{} divides integers, so it is {} (truncated), not {}; write {}./{}. "
                                "for the REAL quotient",
                                *a, *b, *a / *b, static_cast<double>(*a) / static_cast<double>(*b), *a, *b));
      return;
    }
    diags_.report(DiagCode::IntegerDivision, e.span,
                  "this division has integer operands, so its quotient is truncated to a whole "
                  "number in a REAL expression; write a REAL constant (2. for 2) if the fraction "
                  "is meant");
  }

  // Whether Define would change nothing for any of `ids` (the elements of
  // `A(I) = ...`, set a second time in a unit, as the heat equation's
  // PROCEDURE sets UDOT(I) and UDOT(NC)): every one is a plain variable,
  // which Define reports nothing for, and in the unit's defs already, which
  // only Define, a DO or a PROCEDURE's header put there, each with its
  // symbol marked assigned and its first definition set.
  bool DefinedAlready(const std::vector<int>& ids, const SortUnit& unit) const {
    if (ids.size() < 2 || unit.defs.size() < ids.size()) return false;
    for (int id : ids) {
      if (model_.symbols[id].kind != SymbolKind::Variable || !unit.defs.contains(id)) return false;
    }
    return true;
  }

  // The statement sets symbol `id` (its target is `target`).
  bool Define(int id, const Target& target, SortUnit& unit) {
    Symbol& sym = model_.symbols[id];
    if (sym.kind == SymbolKind::System) {
      diags_.report(DiagCode::MisplacedStatement, target.span,
                    model_.symbol_name(id) + " is a system variable and cannot be assigned");
      return false;
    }
    if (sym.kind == SymbolKind::State && segment_ != SegmentKind::Initial) {
      diags_.report(DiagCode::StateRedefined, target.span,
                    model_.symbol_name(id) + " is an integrator output; only its INTGRL may set it here")
          .notes.push_back(DiagNote{sym.first_def, "the INTGRL that sets it"});
      return false;
    }
    if (sym.kind == SymbolKind::Data) WarnDataNameAssigned(id, target);
    sym.assigned = true;
    if (!sym.first_def.loc.valid()) sym.first_def = target.span;
    unit.defs.add(id);
    return true;
  }

  // W1082: a name given on a PARAM, CONST or INCON card and set by a
  // statement too (a frequency FA reused for a friction torque): the card's
  // value, a family's values and --set are overwritten where the statement
  // runs. CSMP's translator has no message for it (csmp-language.md lists
  // none). Once per name, at its first such statement. Not in TERMINAL,
  // where changing a parameter before CALL RERUN is CSMP's search loop, and
  // not for array elements, whose TABLE values statements are meant to
  // change.
  // Nor in FST's subroutines: an INPUT passed by reference and updated
  // there (LINGRA's cut counter INCUT, a PARAM) is how FST models keep
  // state, not a slip.
  void WarnDataNameAssigned(int id, const Target& target) {
    if (segment_ == SegmentKind::Terminal) return;
    if (model_.dialect == Dialect::Fst && in_procedure_) return;
    if (std::find(data_assigned_.begin(), data_assigned_.end(), id) != data_assigned_.end()) return;
    data_assigned_.push_back(id);
    const Symbol& sym = model_.symbols[id];
    const std::string name = model_.symbol_name(id);
    const char* card = DataCardOf(name);
    if (std::string_view(card) == "TABLE") return;
    diags_.report(DiagCode::DataNameAssigned, target.span,
                  name + " is given on a " + card + " card and also set by this statement, "
                  "which replaces the card's value (and any --set " + name + ") when it runs")
        .notes.push_back(DiagNote{sym.first_def, std::string("the ") + card + " card that gives " + name});
  }

  // The kind of the first data card naming `name`.
  const char* DataCardOf(const std::string& name) const {
    for (const RunDeck& deck : listing_.runs) {
      for (const DataCard& card : deck.data) {
        for (const DataItem& item : card.items) {
          if (item.name != name) continue;
          switch (card.kind) {
            case DataKind::Const: return "CONST";
            case DataKind::Incon: return "INCON";
            case DataKind::Table: return "TABLE";
            default: return "PARAM";
          }
        }
      }
    }
    return "PARAM";
  }

  // CALL DEBUG(N, T) (csmp-language.md 6.3): a subroutine call, which "must
  // be placed in a PROCEDURAL (NOSORT) section" [STEN]; a PROCEDURE body is
  // procedural too, and so is TERMINAL. An IF may control it. Its flag is
  // not an output of the unit: it orders nothing. The other Subroutine row
  // of blocks.def, FSTWRT, is a FORTRAN WRITE or PRINT (lang/fst/fortran_io.h),
  // always in the PROCEDURE of its subroutine's CALL, with its own flag.
  void CheckDebug(const Stmt& s, SortUnit& unit) {
    const bool write = s.value->name == fst::kWriteBlock;
    const char* flag = write ? kWriteFlag : kDebugFlag;
    if (s.targets[0].name != flag || s.index) {
      diags_.report(DiagCode::MisplacedStatement, s.value->span,
                    write ? "FSTWRT is how intgrl writes a FORTRAN WRITE statement; it is not a function"
                          : "DEBUG is a subroutine: write CALL DEBUG(N, T)");
      return;
    }
    if (sorted_section_ && !in_procedure_) {
      diags_.report(DiagCode::MisplacedStatement, s.value->span,
                    "CALL DEBUG must stand in a NOSORT section or a PROCEDURE");
      return;
    }
    for (const ExprPtr& a : s.value->args) UseExpr(*a, unit);
    model_.symbols[Intern(flag, SymbolKind::Variable)].assigned = true;
  }

  // Y = block(...) for a memory or table block (the expansion blocks were
  // rewritten before checking; one left here stood where it cannot).
  void CheckBlockCall(const Stmt& s, const stdlib::Block& block, SortUnit& unit, int if_depth) {
    const Expr& call = *s.value;
    if (!ArityOk(block, call.args.size())) {
      diags_.report(DiagCode::ArgumentCount, call.span,
                    std::string(block.name) + " is used as " + std::string(block.signature));
      return;
    }
    if (block.kind == stdlib::BlockKind::Table) {
      CheckTableLookup(call, block, unit);
      return;
    }
    bool in_model = segment_ == SegmentKind::Dynamic || segment_ == SegmentKind::Derivative;
    if (block.kind == stdlib::BlockKind::Expansion || if_depth > 0 || !in_model) {
      diags_.report(DiagCode::BlockMisplaced, call.span,
                    std::string(block.name) +
                        (if_depth > 0 ? " cannot be controlled by an IF"
                                      : " must stand in DYNAMIC or DERIVATIVE"));
      return;
    }
    if (block.state_slots == stdlib::kSlotsFromFirstArgument) CheckPointCount(block, *call.args[0]);
    for (const ExprPtr& a : call.args) UseExpr(*a, unit);
    unit.breaks_cycles = block.kind == stdlib::BlockKind::Memory;
  }

  // AFGEN or NLFGEN: a table lookup, which keeps no history (its hidden
  // slots hold the table and the warn-once flags), so it may stand anywhere
  // a FORTRAN function may: in an expression, under an IF, in INITIAL and
  // TERMINAL. CSMP's function generators are FORTRAN FUNCTIONs, and decks
  // such as the Wageningen crop models write AFGEN(AMTB,DVS)*AFGEN(TMPTB,T).
  void CheckTableLookup(const Expr& call, const stdlib::Block& block, SortUnit& unit) {
    if (!ArityOk(block, call.args.size())) {
      diags_.report(DiagCode::ArgumentCount, call.span,
                    std::string(block.name) + " is used as " + std::string(block.signature));
      return;
    }
    CheckTableName(*call.args[0]);
    for (std::size_t i = 1; i < call.args.size(); ++i) UseExpr(*call.args[i], unit);
  }

  // Message 103: AFGEN and NLFGEN name a FUNCTION table.
  void CheckTableName(const Expr& e) {
    if (e.kind != ExprKind::Name) {
      diags_.report(DiagCode::MissingTable, e.span, "the first argument must name a FUNCTION table");
      return;
    }
    if (std::find(table_names_.begin(), table_names_.end(), e.name) == table_names_.end()) {
      diags_.report(DiagCode::MissingTable, e.span, "no FUNCTION card gives the table " + e.name);
      return;
    }
    if (std::find(model_.table_names.begin(), model_.table_names.end(), e.name) == model_.table_names.end()) {
      model_.table_names.push_back(e.name);
    }
  }

  // DELAY(N,P,X): N, the number of points kept (and so of hidden slots), is
  // a whole number written as a constant.
  void CheckPointCount(const stdlib::Block& block, const Expr& e) {
    bool ok = e.kind == ExprKind::Number && e.number >= 1.0 && e.number <= 100000.0 &&
              e.number == static_cast<double>(static_cast<long>(e.number));
    if (!ok) {
      diags_.report(DiagCode::BadDataValue, e.span,
                    std::string(block.name) +
                        "'s first argument is the number of points kept, a whole number from 1 "
                        "to 100000 written as a constant");
    }
  }

  void CheckIntgrl(const Stmt& s, const stdlib::Block& block, SortUnit& unit, int if_depth) {
    const Expr& call = *s.value;
    bool array_form = IsArrayIntgrl(s);
    if (!array_form && !ArityOk(block, call.args.size())) {
      diags_.report(DiagCode::ArgumentCount, call.span,
                    std::string(block.name) + " is used as " + std::string(block.signature) +
                        (block.kind == stdlib::BlockKind::Integrator ? " or Y=INTGRL(IC,X,N)" : ""));
      return;
    }
    if (const Expr& ic = *call.args[0]; ic.kind == ExprKind::Number && ic.span.length > kMaxLiteralLength) {
      diags_.report(DiagCode::LongNumber, ic.span,
                    "the initial condition has " + std::to_string(ic.span.length) +
                        " characters; a number there may have at most 12 (CSMP message 121)");
    }
    if (segment_ != DerivativeSegment() || in_procedure_) {
      diags_.report(DiagCode::BlockMisplaced, call.span,
                    std::string(block.name) + " must stand in " + SegmentName(DerivativeSegment()) +
                        (in_procedure_ ? ", outside any PROCEDURE" : ""));
      return;
    }
    if (if_depth > 0) {
      diags_.report(DiagCode::BlockMisplaced, call.span,
                    std::string(block.name) + " cannot be controlled by an IF");
      return;
    }
    // The IC is evaluated once when the run starts; the derivative (for
    // MODINT, the mode and rate arguments) at every evaluation. Only those
    // order the sort.
    SortUnit ic_uses;
    if (array_form) {
      const ArrayInfo* x = model_.find_array(call.args[1]->name);
      if (x == nullptr) return;  // reported by DeclareIntgrlArrays
      if (call.args[0]->kind != ExprKind::Name) UseExpr(*call.args[0], ic_uses);
      UseElements(x->first, x->length, call.args[1]->span, unit);
      return;
    }
    UseExpr(*call.args[0], ic_uses);
    for (std::size_t i = 1; i < call.args.size(); ++i) UseExpr(*call.args[i], unit);
    // MODINT's reset reads its IC at run time too.
    if (block.kind == stdlib::BlockKind::ModeIntegrator) UseExpr(*call.args[0], unit);
  }

  void UseExpr(const Expr& e, SortUnit& unit) {
    switch (e.kind) {
      case ExprKind::Number:
      case ExprKind::Logical: return;
      case ExprKind::Name:
        if (!IsArray(e.name, e.span)) UseName(e.name, e.span, unit);
        return;
      case ExprKind::Call:
        if (const ArrayInfo* a = model_.find_array(e.name)) {
          UseElement(e, *a, unit);
          return;
        }
        CheckCall(e, unit);
        return;
      case ExprKind::Unary:
      case ExprKind::Binary:
        for (const ExprPtr& a : e.args) UseExpr(*a, unit);
        return;
    }
  }

  void UseName(const std::string& name, SourceSpan span, SortUnit& unit) {
    int id = Intern(name, SymbolKind::Variable);
    Symbol& s = model_.symbols[id];
    if (!s.first_use.loc.valid()) s.first_use = span;
    unit.uses.add(id);
  }

  void CheckCall(const Expr& e, SortUnit& unit) {
    const stdlib::Block* block = stdlib::FindBlock(e.name);
    if (block != nullptr && block->kind == stdlib::BlockKind::Table) {
      CheckTableLookup(e, *block, unit);
      return;
    }
    for (const ExprPtr& a : e.args) UseExpr(*a, unit);
    if (const stdlib::Intrinsic* f = stdlib::FindIntrinsic(e.name)) {
      int n = static_cast<int>(e.args.size());
      if (n < f->min_args || (f->max_args >= 0 && n > f->max_args)) {
        diags_.report(DiagCode::ArgumentCount, e.span,
                      fmt_args(e.name, f->min_args, f->max_args, n));
      }
      return;
    }
    if (block != nullptr) {
      diags_.report(DiagCode::BlockInExpression, e.span,
                    e.name + " must be the whole right-hand side: " + std::string(block->signature));
      return;
    }
    diags_.report(DiagCode::UnknownFunction, NameSpan(e),
                  "unknown function " + e.name + " (or an array that no STORAGE card declares)" +
                      DidYouMean(e.name, CallableNames()));
  }

  // What a call may name: the library's functions and blocks, the listing's
  // macros and arrays.
  std::vector<std::string> CallableNames() const {
    std::vector<std::string> names = MacroNames();
    for (const stdlib::Intrinsic& f : stdlib::AllIntrinsics()) names.emplace_back(f.name);
    for (const stdlib::Block& b : stdlib::AllBlocks()) names.emplace_back(b.name);
    for (const ArrayInfo& a : model_.arrays) names.push_back(a.name);
    return names;
  }

  // The name of a call, `FRICT` in `FRICT(A, B)`.
  static SourceSpan NameSpan(const Expr& call) {
    return SourceSpan{call.span.loc, static_cast<std::uint32_t>(call.name.size())};
  }

  std::vector<std::string> MacroNames() const {
    std::vector<std::string> names;
    for (const MacroDef& m : listing_.macros) names.push_back(m.name);
    return names;
  }

  static std::string fmt_args(const std::string& name, int lo, int hi, int n) {
    std::string want = lo == hi ? std::to_string(lo)
                       : hi < 0 ? "at least " + std::to_string(lo)
                                : std::to_string(lo) + " to " + std::to_string(hi);
    return name + " takes " + want + " argument" + (lo == 1 && hi == 1 ? "" : "s") + ", not " +
           std::to_string(n);
  }

  // Message 115 and the procedural statements a sorted section cannot hold.
  void CheckSortedSection(const CheckedSection& section) {
    for (const SortUnit& u : section.units) {
      for (const Stmt* s : u.statements) {
        bool jumps = s->kind == StmtKind::Goto || s->kind == StmtKind::Do ||
                     s->kind == StmtKind::ArithmeticIf;
        if (jumps || s->label != 0 || HasGoto(*s)) {
          diags_.report(DiagCode::ProceduralInSorted, s->span,
                        "GO TO, DO, the arithmetic IF and statement numbers belong in a NOSORT "
                        "section or a PROCEDURE");
        }
      }
      for (int d : u.defs) {
        if (u.uses.contains(d)) {
          // Message 115 is about the input: point at where the name is read.
          diags_.report(DiagCode::InputSameAsOutput, UseSpan(u, d),
                        model_.symbol_name(d) +
                            " is both set and read by this statement in a sorted section; "
                            "put it in a NOSORT section if it is meant to keep its old value");
        }
      }
    }
  }

  // Where the unit reads symbol `id` (a name, or an element of an array),
  // or the unit's span if no such read is found.
  SourceSpan UseSpan(const SortUnit& u, int id) const {
    for (const Stmt* s : u.statements) {
      if (const Expr* e = FindRead(*s, id)) return e->span;
    }
    return u.span;
  }

  const Expr* FindRead(const Stmt& s, int id) const {
    for (const Expr* e : {s.index.get(), s.value.get(), s.condition.get()}) {
      if (const Expr* found = e != nullptr ? FindRead(*e, id) : nullptr) return found;
    }
    for (const ExprPtr& a : s.args) {
      if (const Expr* found = FindRead(*a, id)) return found;
    }
    for (const IfBranch& br : s.branches) {
      if (const Expr* found = br.condition ? FindRead(*br.condition, id) : nullptr) return found;
      for (const StmtPtr& b : br.body) {
        if (const Expr* found = FindRead(*b, id)) return found;
      }
    }
    for (const StmtPtr& b : s.body) {
      if (const Expr* found = FindRead(*b, id)) return found;
    }
    return nullptr;
  }

  const Expr* FindRead(const Expr& e, int id) const {
    if (e.kind == ExprKind::Name && model_.find(e.name) == id) return &e;
    if (e.kind == ExprKind::Call) {
      const ArrayInfo* a = model_.find_array(e.name);
      if (a != nullptr && id >= a->first && id < a->first + a->length) return &e;
    }
    for (const ExprPtr& a : e.args) {
      if (const Expr* found = FindRead(*a, id)) return found;
    }
    return nullptr;
  }

  static bool HasGoto(const Stmt& s) {
    if (s.kind == StmtKind::Procedure) return false;  // a procedure is procedural inside
    for (const StmtPtr& b : s.body) {
      if (b->kind == StmtKind::Goto || b->kind == StmtKind::ArithmeticIf) return true;
    }
    for (const IfBranch& br : s.branches) {
      for (const StmtPtr& b : br.body) {
        if (b->kind == StmtKind::Goto || HasGoto(*b)) return true;
      }
    }
    return false;
  }

  // Every GO TO must name a statement number of its own procedural section
  // (a PROCEDURE is a scope of its own).
  void CheckLabels(const Section& section, bool sorted) {
    if (!sorted) CheckLabelScope(section.statements);
  }

  void CheckLabelScope(const std::vector<StmtPtr>& body) {
    std::unordered_map<int, const Stmt*> labels;
    CollectLabels(body, labels);
    CheckGotos(body, labels);
  }

  void CollectLabels(const std::vector<StmtPtr>& body, std::unordered_map<int, const Stmt*>& labels) {
    for (const StmtPtr& s : body) {
      if (s->label != 0) {
        auto [it, inserted] = labels.emplace(s->label, s.get());
        if (!inserted) {
          diags_.report(DiagCode::DuplicateLabel, s->span,
                        "statement number " + std::to_string(s->label) + " is used twice")
              .notes.push_back(DiagNote{it->second->span, "its first use"});
        }
      }
      for (const IfBranch& br : s->branches) CollectLabels(br.body, labels);
    }
  }

  void CheckGotos(const std::vector<StmtPtr>& body,
                  const std::unordered_map<int, const Stmt*>& labels) {
    for (const StmtPtr& s : body) {
      if (s->kind == StmtKind::Procedure) continue;
      if ((s->kind == StmtKind::Goto || s->kind == StmtKind::Do) && !labels.contains(s->goto_target)) {
        diags_.report(DiagCode::BadLabel, s->target_span,
                      std::string(s->kind == StmtKind::Do ? "DO " : "GO TO ") +
                          std::to_string(s->goto_target) +
                          ": no statement with that number in this section");
      }
      for (int label : s->labels) {
        if (!labels.contains(label)) {
          diags_.report(DiagCode::BadLabel, s->target_span,
                        "IF: no statement numbered " + std::to_string(label) + " in this section");
        }
      }
      CheckGotos(s->body, labels);
      for (const IfBranch& br : s->branches) CheckGotos(br.body, labels);
    }
  }

  void CheckOutputNames() {
    for (const RunDeck& deck : listing_.runs) {
      for (const OutputCard& card : deck.outputs) {
        for (const NameRef& n : card.names) CheckOutputName(n);
      }
      for (const GraphCard& card : deck.graphs) {
        for (const GraphAxis& axis : card.axes) CheckOutputName(axis.variable);
      }
      for (const NameListCard& card : deck.ranges) {
        for (const NameRef& n : card.names) CheckOutputName(n);
      }
      for (const PrtpltCard& card : deck.prtplts) {
        for (const PrtpltItem& item : card.items) {
          CheckOutputName(item.variable);
          for (const NameRef& n : item.beside) CheckOutputName(n);
        }
      }
    }
  }

  // An output name: a variable, or an element C(3) of an array (never a
  // whole array: its elements are listed as C(1-5)).
  void CheckOutputName(const NameRef& n) {
    SortUnit ignored;
    if (IsArray(n.name, n.span, "list its elements, ")) return;
    if (CheckElementName(n.name, n.span)) UseName(n.name, n.span, ignored);
  }

  // W1081: `PARM MU=0.05` read as PARMMU=0.05 (lang/card_typos.h). Only
  // when nothing reads or prints what it sets: then the statement does
  // nothing but lose the value meant for the card.
  void WarnCardTypos(const std::vector<StmtPtr>& body) {
    for (const StmtPtr& s : body) {
      WarnCardTypos(s->body);
      for (const IfBranch& br : s->branches) WarnCardTypos(br.body);
      if (s->card_like.empty() || s->targets.size() != 1 || s->index) continue;
      int id = model_.find(s->targets[0].name);
      if (id < 0 || model_.symbols[id].first_use.loc.valid()) continue;
      diags_.report(DiagCode::MisspelledCard, s->card_like_span,
                    "this card is read as the statement " + s->text + ", and nothing uses " +
                        s->targets[0].name + "; did you mean " + s->card_like + "?");
    }
  }

  // '_' in names is FORTRAN 90 and DSL/VS (lang/lexer.cpp); a CSMP III deck
  // has letters and digits only (message 111), unless it is one of intgrl's
  // own files (it has an INCLUDE card) and the dialect was not forced.
  // An array is named once, where it is declared, not at each element
  // (most of which no statement names).
  void RefuseUnderscores() {
    auto refuse = [this](const std::string& name, const SourceSpan& at) {
      if (name.find('_') == std::string::npos) return;
      diags_.report(DiagCode::IllegalCharacter, at,
                    "'_' in the name " + name + " is a DSL/VS extension; CSMP III names are "
                    "letters and digits (CSMP message 111)");
    };
    for (const ArrayInfo& a : model_.arrays) refuse(a.name, a.span);
    ForEachNonElement([&](const Symbol& s) { refuse(NonElementName(s), s.first_def.loc.valid() ? s.first_def : s.first_use); });
  }

  // Message 130: names read but never set are zero. PI is predefined.
  // Message 138, CSMP III only (lang/csmp_rules.h). Generated names (ZZnnnn)
  // and system names are within the limit. An array element's symbol is
  // named A(10), but the name the listing gives is the array's: that is the
  // one checked, once.
  void CheckNameLengths() {
    // intgrl's own files (an INCLUDE card) are held to neither rule.
    if (!strict_csmp3_) return;
    RefuseUnderscores();
    for (const ArrayInfo& a : model_.arrays) {
      if (a.name.size() <= kMaxNameLength) continue;
      diags_.report(DiagCode::NameTooLong, a.span,
                    "SYMBOLIC NAME EXCEEDS 6 CHARACTERS: " + a.name + " has " +
                        std::to_string(a.name.size()) + " (CSMP message 138)");
    }
    ForEachNonElement([&](const Symbol& s) {
      const std::string& name = NonElementName(s);
      if (name.size() <= kMaxNameLength || name.back() == ')') return;
      SourceSpan at = s.first_def.loc.valid() ? s.first_def : s.first_use;
      diags_.report(DiagCode::NameTooLong, at,
                    "SYMBOLIC NAME EXCEEDS 6 CHARACTERS: " + name + " has " +
                        std::to_string(name.size()) + " (CSMP message 138)");
    });
  }

  // Calls f(symbol) for every symbol that is not an array element, in id
  // order. The elements, [first, first + length) of each array, are passed
  // over a run at a time: a large model has hundreds of thousands of them
  // and a few dozen other names.
  template <typename F>
  void ForEachNonElement(F f) {
    std::vector<std::pair<int, int>> elements;
    for (const ArrayInfo& a : model_.arrays) elements.emplace_back(a.first, a.first + a.length);
    std::sort(elements.begin(), elements.end());
    auto run = elements.begin();
    const int count = static_cast<int>(model_.symbols.size());
    for (int id = 0; id < count; ++id) {
      while (run != elements.end() && run->second <= id) ++run;
      if (run != elements.end() && run->first <= id) {
        id = run->second - 1;
        continue;
      }
      f(model_.symbols[id]);
    }
  }

  void ReportUndefined() {
    for (const ArrayInfo& a : model_.arrays) ReportUndefinedArray(a);
    ForEachNonElement([&](Symbol& s) {
      if (s.kind != SymbolKind::Variable || s.assigned) return;
      const std::string& name = NonElementName(s);
      if (name == "PI") {
        s.kind = SymbolKind::Predefined;
        return;
      }
      diags_.report(DiagCode::UndefinedName, s.first_use,
                    AsWritten(name) + " is used but never set; it is zero (CSMP message 130)" +
                        DidYouMean(name.substr(name.find('.') + 1), NamesBeside(name, KnownNames())));
    });
  }

  // The names a listing gives values to: what a misspelt name may have meant.
  std::vector<std::string> KnownNames() const {
    std::vector<std::string> names;
    for (const Symbol& s : model_.symbols) {
      if (s.element()) continue;
      const std::string& name = NonElementName(s);
      if (name.back() == ')' || name.starts_with("ZZ")) continue;  // elements, generated names
      if (s.kind != SymbolKind::Variable || s.assigned) names.push_back(name);
    }
    for (const ArrayInfo& a : model_.arrays) names.push_back(a.name);
    names.push_back("PI");  // predefined unless the listing sets it
    return names;
  }

  // Message 130 for an array: once, when it is read and no element of it is
  // ever set (by a statement, a TABLE card or an integrator).
  void ReportUndefinedArray(const ArrayInfo& a) {
    SourceSpan used;
    for (int k = 0; k < a.length; ++k) {
      const Symbol& s = model_.symbols[a.first + k];
      if (s.kind != SymbolKind::Variable || s.assigned) return;
      if (!used.loc.valid()) used = s.first_use;
    }
    if (!used.loc.valid()) return;
    if (a.characters) {
      // Codes 0, which compare unequal to a blank-padded constant.
      diags_.report(DiagCode::UndefinedName, used,
                    "the CHARACTER variable " + AsWritten(a.name) +
                        " is used but never set; its characters are code 0, not blanks (CSMP message 130)");
      return;
    }
    diags_.report(DiagCode::UndefinedName, used,
                  "no element of the array " + AsWritten(a.name) + " is ever set; they are zero (CSMP message 130)");
  }

  const Listing& listing_;
  DiagnosticSink& diags_;
  CheckedModel model_;
  std::vector<std::string> table_names_;  // every FUNCTION card's table
  std::vector<int> data_assigned_;        // data-card names W1082 has warned about
  std::size_t array_elements_ = 0;        // of the arrays declared so far
  SegmentKind segment_ = SegmentKind::Dynamic;
  bool in_procedure_ = false;
  bool sorted_section_ = false;  // the section being checked is sorted
  bool strict_csmp3_ = false;    // CSMP III's own rules, no intgrl extensions
  const Stmt* implicit_loop_ = nullptr;  // the IMPL whose loop is being checked
};

}  // namespace

const char* PhaseName(Phase p) {
  switch (p) {
    case Phase::Initial: return "INITIAL";
    case Phase::StepStart: return "DYNAMIC";
    case Phase::Derivative: return "DERIVATIVE";
    case Phase::Terminal: return "TERMINAL";
  }
  return "DYNAMIC";
}

const ArrayInfo* CheckedModel::find_array(const std::string& name) const {
  for (const ArrayInfo& a : arrays) {
    if (a.name == name) return &a;
  }
  return nullptr;
}

std::optional<long> ConstantSubscript(const Expr& e) {
  if (e.kind == ExprKind::Number && std::fabs(e.number) < 1e9) return static_cast<long>(e.number);
  if (e.kind == ExprKind::Unary && e.op != TokenKind::Not && e.args[0]->kind == ExprKind::Number) {
    std::optional<long> k = ConstantSubscript(*e.args[0]);
    if (k && e.op == TokenKind::Minus) return -*k;
    return k;
  }
  return std::nullopt;
}

std::string CheckedModel::symbol_name(int id) const {
  const Symbol& s = symbols[static_cast<std::size_t>(id)];
  if (!s.element()) return names[s.name_ref];
  const ArrayInfo& a = arrays[s.name_ref & ~Symbol::kElement];
  return ElementName(a.name, id - a.first + 1);
}

int CheckedModel::find(const std::string& name) const {
  auto it = symbol_index.find(name);
  return it != symbol_index.end() ? it->second : FindElement(*this, name);
}

bool CheckedModel::is_system_name(const std::string& name) const {
  return std::find(system_names.begin(), system_names.end(), name) != system_names.end();
}

CheckedModel Check(const Listing& listing, Dialect dialect, DiagnosticSink& diags) {
  return Checker(listing, dialect, diags).Run(dialect != Dialect::Auto);
}

}  // namespace intgrl::lang
