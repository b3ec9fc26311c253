// The compiler from checked statements to register code.
#include "runtime/compile/compile.h"

#include <algorithm>
#include <bit>
#include <cmath>
#include <limits>
#include <optional>
#include <unordered_map>

#include "lang/array_cards.h"
#include "lang/element_name.h"
#include "runtime/common/ibm_float.h"
#include "runtime/compile/time_events.h"

namespace intgrl::runtime {
namespace {

using lang::Expr;
using lang::ExprKind;
using lang::Stmt;
using lang::StmtKind;
using lang::TokenKind;

enum class Type { Real, Integer, Logical };

struct Operand {
  std::uint32_t slot;
  Type type;
};

struct Constant {
  double value;
  Type type;
};

// Temporaries are numbered apart while compiling and placed after the
// constants at the end, when the number of constants is known.
constexpr std::uint32_t kTempBit = 0x80000000u;

constexpr double kPi = 3.14159265358979;

bool IsArithmetic(TokenKind op) {
  return op == TokenKind::Plus || op == TokenKind::Minus || op == TokenKind::Star ||
         op == TokenKind::Slash || op == TokenKind::Power;
}

// FORTRAN integer ** integer: a negative exponent gives 0 unless the base is +-1.
double IntegerPower(double base, double exponent) {
  if (exponent >= 0) return stdlib::PowInteger(base, static_cast<long long>(exponent));
  if (base == 1.0) return 1.0;
  if (base == -1.0) return std::fmod(exponent, 2.0) == 0.0 ? 1.0 : -1.0;
  return 0.0;
}

std::optional<Constant> FoldBinary(TokenKind op, Constant x, Constant y) {
  bool ints = x.type == Type::Integer && y.type == Type::Integer;
  Type arith = ints ? Type::Integer : Type::Real;
  double a = x.value, b = y.value;
  switch (op) {
    case TokenKind::Plus: return Constant{a + b, arith};
    case TokenKind::Minus: return Constant{a - b, arith};
    case TokenKind::Star: return Constant{a * b, arith};
    case TokenKind::Slash:
      if (b == 0.0) return std::nullopt;  // left for run time to report
      return Constant{ints ? std::trunc(a / b) : a / b, arith};
    case TokenKind::Power:
      if (ints) return Constant{IntegerPower(a, b), Type::Integer};
      if (y.type == Type::Integer) return Constant{stdlib::PowInteger(a, static_cast<long long>(b)), Type::Real};
      return Constant{std::pow(a, b), Type::Real};
    case TokenKind::Lt: return Constant{a < b ? 1.0 : 0.0, Type::Logical};
    case TokenKind::Le: return Constant{a <= b ? 1.0 : 0.0, Type::Logical};
    case TokenKind::Eq: return Constant{a == b ? 1.0 : 0.0, Type::Logical};
    case TokenKind::Ne: return Constant{a != b ? 1.0 : 0.0, Type::Logical};
    case TokenKind::Gt: return Constant{a > b ? 1.0 : 0.0, Type::Logical};
    case TokenKind::Ge: return Constant{a >= b ? 1.0 : 0.0, Type::Logical};
    case TokenKind::And: return Constant{(a != 0.0 && b != 0.0) ? 1.0 : 0.0, Type::Logical};
    case TokenKind::Or: return Constant{(a != 0.0 || b != 0.0) ? 1.0 : 0.0, Type::Logical};
    default: return std::nullopt;
  }
}

Op BinaryOp(TokenKind op, bool integer_division) {
  switch (op) {
    case TokenKind::Plus: return Op::Add;
    case TokenKind::Minus: return Op::Sub;
    case TokenKind::Star: return Op::Mul;
    case TokenKind::Slash: return integer_division ? Op::IDiv : Op::Div;
    case TokenKind::Power: return Op::Pow;
    case TokenKind::Lt: return Op::Lt;
    case TokenKind::Le: return Op::Le;
    case TokenKind::Eq: return Op::Eq;
    case TokenKind::Ne: return Op::Ne;
    case TokenKind::Gt: return Op::Gt;
    case TokenKind::Ge: return Op::Ge;
    case TokenKind::And: return Op::And;
    default: return Op::Or;
  }
}

class Compiler {
 public:
  Compiler(const lang::CheckedModel& model, lang::DiagnosticSink& diags, const CompileOptions& options)
      : model_(model), diags_(diags), options_(options) {}

  Program Run() {
    p_.table_names = model_.table_names;
    p_.hex_float = options_.hex_float;
    p_.float32 = options_.float32;
    LayOutSlots();
    CompilePhase(lang::Phase::Initial, p_.initial);
    CompileInitialConditions();
    CompilePhase(lang::Phase::StepStart, p_.step_start);
    CompilePhase(lang::Phase::Derivative, p_.derivative);
    CompilePhase(lang::Phase::Terminal, p_.terminal);
    if (options_.time_events) CompileTimeEvents();
    PlaceTemporaries();
    return std::move(p_);
  }

 private:
  // ---- slots ----

  // A new slot; its name (if any) goes into the slot table unless `indexed`
  // is false (an array element, named by NameElementSlots).
  std::uint32_t AddSlot(const std::string& name, lang::SymbolKind kind, double value = 0.0,
                        bool indexed = true) {
    auto slot = static_cast<std::uint32_t>(p_.slots.size());
    p_.slots.push_back(SlotInfo{kind});
    p_.initial_values.push_back(value);
    if (indexed && !name.empty()) {
      p_.slots.back().name_ref = NewName(name);
      p_.slot_of.emplace(name, slot);
    }
    return slot;
  }

  std::uint32_t NewName(const std::string& name) {
    p_.names.push_back(name);
    return static_cast<std::uint32_t>(p_.names.size() - 1);
  }

  void LayOutSlots() {
    const std::vector<char> element = ElementSymbols();
    symbol_slot_.assign(model_.symbols.size(), kNoSlot);
    p_.state_count = static_cast<std::uint32_t>(model_.integrators.size());
    // The slots allocated at once, with room for the constants and
    // temporaries that follow: doubling would write a large model's 500,000
    // slots two times over, and each new page is a fault (capacity never
    // written is never touched).
    const std::size_t laid_out = 3 * model_.integrators.size() + model_.system_names.size() + model_.symbols.size();
    p_.slots.reserve(laid_out + laid_out / 4 + 64);
    p_.initial_values.reserve(laid_out + laid_out / 4 + 64);
    for (const lang::Integrator& in : model_.integrators) {
      symbol_slot_[in.state] =
          AddSlot(element[in.state] ? std::string() : model_.symbol_name(in.state), lang::SymbolKind::State, 0.0,
                  !element[in.state]);
    }
    for (const lang::Integrator& in : model_.integrators) {
      AddSlot("", lang::SymbolKind::Variable);  // d(state)/dt
      (void)in;
    }
    // By the names the listing uses (RENAME), in SystemSlot order.
    for (const std::string& name : model_.system_names) AddSlot(name, lang::SymbolKind::System);
    // Every symbol a slot (a large model's arrays: hundreds of thousands);
    // a state has its slot already, and a system variable's symbol is its
    // slot (the names that are not elements are hashed once).
    p_.slot_of.reserve(p_.slot_of.size() + model_.symbols.size() -
                       static_cast<std::size_t>(std::count(element.begin(), element.end(), 1)));
    for (std::size_t id = 0; id < model_.symbols.size(); ++id) {
      if (symbol_slot_[id] != kNoSlot) continue;
      const lang::Symbol& s = model_.symbols[id];
      const auto slot = static_cast<std::uint32_t>(p_.slots.size());
      if (!element[id]) {
        auto [it, added] = p_.slot_of.try_emplace(model_.names[s.name_ref], slot);
        if (!added) {
          symbol_slot_[id] = it->second;
          continue;
        }
      }
      symbol_slot_[id] = slot;
      p_.slots.push_back(SlotInfo{s.kind, s.is_integer});
      if (!element[id]) p_.slots.back().name_ref = NewName(model_.names[s.name_ref]);
      p_.initial_values.push_back(s.kind == lang::SymbolKind::Predefined ? RealValue(kPi) : 0.0);
    }
    NameElementSlots();
    for (std::size_t i = 0; i < model_.integrators.size(); ++i) {
      p_.ic_slots.push_back(AddSlot("", lang::SymbolKind::Variable));
    }
  }

  // Which symbols are array elements.
  std::vector<char> ElementSymbols() const {
    std::vector<char> element(model_.symbols.size(), 0);
    for (const lang::ArrayInfo& a : model_.arrays) {
      std::fill_n(element.begin() + a.first, a.length, 1);
    }
    return element;
  }

  // The slot table names an array's first element, and the others only
  // where their slot is not the first's plus k - 1: Program::find computes
  // those, which leaves nearly all of a large model's element names out of
  // the table (they took more time and memory than the rest of the layout).
  // The slots name their elements by runs of consecutive slots
  // (Program::element_runs), one a whole array as a rule.
  void NameElementSlots() {
    for (const lang::ArrayInfo& a : model_.arrays) {
      const std::uint32_t first = symbol_slot_[a.first];
      p_.slot_of.try_emplace(model_.symbol_name(a.first), first);
      std::uint32_t run = 0;
      for (int k = 0; k < a.length; ++k) {
        const std::uint32_t slot = symbol_slot_[a.first + k];
        if (k > 0 && slot != first + static_cast<std::uint32_t>(k)) {
          p_.slot_of.try_emplace(model_.symbol_name(a.first + k), slot);
        }
        if (k == 0 || slot != symbol_slot_[a.first + k - 1] + 1) {
          run = static_cast<std::uint32_t>(p_.element_runs.size());
          p_.element_runs.push_back(ElementRun{a.name, slot, k + 1L});
        }
        p_.slots[slot].name_ref = SlotInfo::kElement | run;
      }
    }
  }

  // The slot of a symbol, by its name (one an array element's, "A(3)").
  std::uint32_t SlotOf(const std::string& name) const {
    const int id = model_.find(name);
    return id >= 0 ? symbol_slot_[id] : p_.slot_of.at(name);
  }
  std::uint32_t SlotOfSymbol(int id) const { return symbol_slot_[id]; }

  std::uint32_t ConstantSlot(double value) {
    std::uint64_t bits = std::bit_cast<std::uint64_t>(value);
    auto it = constants_.find(bits);
    if (it != constants_.end()) return it->second;
    std::uint32_t slot = AddSlot("", lang::SymbolKind::Variable, value);
    constants_.emplace(bits, slot);
    return slot;
  }

  std::uint32_t NewTemp() {
    std::uint32_t t = kTempBit | temp_top_++;
    if (temp_top_ > temp_max_) temp_max_ = temp_top_;
    return t;
  }

  void PlaceTemporaries() {
    auto base = static_cast<std::uint32_t>(p_.slots.size());
    for (std::uint32_t i = 0; i < temp_max_; ++i) AddSlot("", lang::SymbolKind::Variable);
    auto fix = [base](std::uint32_t& s) {
      if (s & kTempBit) s = base + (s & ~kTempBit);
    };
    for (Code* code : {&p_.initial, &p_.ic, &p_.step_start, &p_.derivative, &p_.terminal,
                       &p_.event_times}) {
      for (Instr& in : code->instrs) {
        if (in.op == Op::Jump) continue;
        fix(in.d);
        // a is a slot except in Jump; b is a slot except in PowK (an
        // exponent), Call (a count) and JumpIfZero (a target).
        fix(in.a);
        if (in.op != Op::PowK && in.op != Op::JumpIfZero && in.op != Op::Call) fix(in.b);
      }
    }
    p_.slot_count = static_cast<std::uint32_t>(p_.slots.size());
  }

  // ---- emission ----

  // Room for `more` instructions at once, where a statement makes one per
  // array element (a vector doubled to 100,000 writes them twice over);
  // still at least doubling, so that many small arrays grow geometrically.
  void ReserveCode(std::size_t more) {
    const std::size_t needed = code_->instrs.size() + more;
    if (needed <= code_->instrs.capacity()) return;
    const std::size_t capacity = std::max(needed, 2 * code_->instrs.capacity());
    code_->instrs.reserve(capacity);
    code_->statement_of.reserve(capacity);
  }

  void Emit(Instr in) {
    code_->instrs.push_back(in);
    code_->statement_of.push_back(statement_);
  }

  std::uint32_t Here() const { return static_cast<std::uint32_t>(code_->instrs.size()); }

  void BeginStatement(const Stmt& s) {
    statement_ = static_cast<std::uint32_t>(p_.statements.size());
    p_.statements.push_back(StatementInfo{s.span, s.text, s.expanded_at});
  }

  // ---- expressions ----

  // A REAL value as the model's arithmetic stores it.
  double RealValue(double v) const {
    return options_.hex_float ? HexFloatTruncate(v) : options_.float32 ? Ieee32Round(v) : v;
  }

  // Under --ibm-float a REAL result is truncated where it is made, as the
  // S/360 did after every floating-point instruction; INTEGER and LOGICAL
  // values are exact.
  Operand Rounded(Operand x) {
    if (options_.hex_float && x.type == Type::Real) Emit(Instr{Op::HexRound, 0, x.slot, x.slot, 0});
    if (options_.float32 && x.type == Type::Real) Emit(Instr{Op::F32Round, 0, x.slot, x.slot, 0});
    return x;
  }

  std::optional<Constant> Fold(const Expr& e) {
    std::optional<Constant> c = FoldExact(e);
    if (c && c->type == Type::Real) c->value = RealValue(c->value);
    return c;
  }

  // Folds one operation on folded operands, in double; Fold rounds it.
  std::optional<Constant> FoldExact(const Expr& e) {
    switch (e.kind) {
      case ExprKind::Number:
        return Constant{e.number, e.is_integer ? Type::Integer : Type::Real};
      case ExprKind::Logical: return Constant{e.number, Type::Logical};
      case ExprKind::Name: return std::nullopt;
      case ExprKind::Unary: {
        auto x = Fold(*e.args[0]);
        if (!x) return std::nullopt;
        if (e.op == TokenKind::Minus) return Constant{-x->value, x->type};
        if (e.op == TokenKind::Not) return Constant{x->value == 0.0 ? 1.0 : 0.0, Type::Logical};
        return x;
      }
      case ExprKind::Binary: {
        auto x = Fold(*e.args[0]);
        auto y = Fold(*e.args[1]);
        if (!x || !y) return std::nullopt;
        return FoldBinary(e.op, *x, *y);
      }
      case ExprKind::Call: return FoldCall(e);
    }
    return std::nullopt;
  }

  std::optional<Constant> FoldCall(const Expr& e) {
    if (model_.find_array(e.name) != nullptr) return std::nullopt;
    const stdlib::Intrinsic* f = stdlib::FindIntrinsic(e.name);
    if (f == nullptr || f->reads_time) return std::nullopt;
    std::vector<double> args;
    bool all_int = true;
    for (const auto& a : e.args) {
      auto c = Fold(*a);
      if (!c) return std::nullopt;
      args.push_back(c->value);
      all_int = all_int && c->type == Type::Integer;
    }
    double v = f->fn(args.data(), static_cast<int>(args.size()));
    if (!std::isfinite(v)) return std::nullopt;  // left for run time to report
    return Constant{v, ResultTypeOf(*f, all_int)};
  }

  static Type ResultTypeOf(const stdlib::Intrinsic& f, bool all_int) {
    switch (f.result) {
      case stdlib::ResultType::Real: return Type::Real;
      case stdlib::ResultType::Integer: return Type::Integer;
      case stdlib::ResultType::Generic: return all_int ? Type::Integer : Type::Real;
    }
    return Type::Real;
  }

  Type TypeOfSymbol(const std::string& name) const {
    int id = model_.find(name);
    return id >= 0 && model_.symbols[id].is_integer ? Type::Integer : Type::Real;
  }

  // Compiles `e`; the result goes to `dest` if given, else to a temporary or,
  // for a plain name or constant, stays where it is.
  Operand CompileExpr(const Expr& e, std::optional<std::uint32_t> dest) {
    if (auto c = Fold(e)) return Place(Operand{ConstantSlot(c->value), c->type}, dest);
    switch (e.kind) {
      case ExprKind::Name: return Place(Operand{SlotOf(e.name), TypeOfSymbol(e.name)}, dest);
      case ExprKind::Unary: return CompileUnary(e, dest);
      case ExprKind::Binary: return CompileBinary(e, dest);
      case ExprKind::Call:
        if (const lang::ArrayInfo* a = model_.find_array(e.name)) return CompileElement(e, *a, dest);
        return CompileCall(e, dest);
      default: return Place(Operand{ConstantSlot(e.number), Type::Real}, dest);
    }
  }

  Operand Place(Operand x, std::optional<std::uint32_t> dest) {
    if (!dest || *dest == x.slot) return x;
    Emit(Instr{Op::Mov, 0, *dest, x.slot, 0});
    return Operand{*dest, x.type};
  }

  std::uint32_t Target(std::optional<std::uint32_t> dest) { return dest ? *dest : NewTemp(); }

  Operand CompileUnary(const Expr& e, std::optional<std::uint32_t> dest) {
    Operand x = CompileExpr(*e.args[0], std::nullopt);
    if (e.op == TokenKind::Plus) return Place(x, dest);
    std::uint32_t d = Target(dest);
    if (e.op == TokenKind::Not) {
      Emit(Instr{Op::Not, 0, d, x.slot, 0});
      return Operand{d, Type::Logical};
    }
    Emit(Instr{Op::Neg, 0, d, x.slot, 0});
    return Operand{d, x.type};
  }

  Operand CompileBinary(const Expr& e, std::optional<std::uint32_t> dest) {
    Operand x = CompileExpr(*e.args[0], std::nullopt);
    if (e.op == TokenKind::Power) {
      // An integer base to a negative power is FORTRAN integer arithmetic
      // (2**(-1) is 0), which PowK does not do: leave it to PowI below.
      bool integer_reciprocal = x.type == Type::Integer;
      if (auto k = Fold(*e.args[1]); k && k->type == Type::Integer &&
                                     std::fabs(k->value) < 2147483647.0 &&
                                     !(integer_reciprocal && k->value < 0)) {
        std::uint32_t d = Target(dest);
        Emit(Instr{Op::PowK, 0, d, x.slot,
                   static_cast<std::uint32_t>(static_cast<std::int32_t>(k->value))});
        return Rounded(Operand{d, x.type});
      }
    }
    Operand y = CompileExpr(*e.args[1], std::nullopt);
    bool ints = x.type == Type::Integer && y.type == Type::Integer;
    std::uint32_t d = Target(dest);
    Op op = BinaryOp(e.op, ints);
    if (op == Op::Pow && y.type == Type::Integer) op = Op::PowI;
    Emit(Instr{op, 0, d, x.slot, y.slot});
    // INTEGER ** INTEGER is an integer: 2**(-1) is 0.
    if (op == Op::PowI && ints) Emit(Instr{Op::Trunc, 0, d, d, 0});
    Type t = IsArithmetic(e.op) ? (ints ? Type::Integer : Type::Real) : Type::Logical;
    return Rounded(Operand{d, t});
  }

  // ---- arrays ----

  std::uint32_t ElementSlot(const lang::ArrayInfo& a, long k) const {
    return SlotOfSymbol(a.first + static_cast<int>(k) - 1);
  }

  Type ElementType(const lang::ArrayInfo& a) const {
    return model_.symbols[a.first].is_integer ? Type::Integer : Type::Real;
  }

  // A(k): the element's own slot when k is known now (the checker tested
  // its bounds); otherwise a Load, which tests them at run time.
  Operand CompileElement(const Expr& e, const lang::ArrayInfo& a, std::optional<std::uint32_t> dest) {
    if (std::optional<long> k = lang::ConstantSubscript(*e.args[0])) {
      return Place(Operand{ElementSlot(a, *k), ElementType(a)}, dest);
    }
    Operand index = CompileExpr(*e.args[0], std::nullopt);
    std::uint32_t d = Target(dest);
    Emit(Instr{Op::Load, static_cast<std::uint32_t>(a.length), d, ElementSlot(a, 1), index.slot});
    return Operand{d, ElementType(a)};
  }

  // A(k) = value.
  void CompileElementAssignment(const Stmt& s) {
    const lang::ArrayInfo& a = *model_.find_array(s.targets[0].name);
    bool integer = ElementType(a) == Type::Integer;
    if (std::optional<long> k = lang::ConstantSubscript(*s.index)) {
      std::uint32_t target = ElementSlot(a, *k);
      Operand v = CompileExpr(*s.value, integer ? std::nullopt : std::optional<std::uint32_t>(target));
      if (integer) Emit(Instr{v.type == Type::Integer ? Op::Mov : Op::Trunc, 0, target, v.slot, 0});
      return;
    }
    Operand v = CompileExpr(*s.value, std::nullopt);
    if (integer && v.type != Type::Integer) {
      std::uint32_t t = NewTemp();
      Emit(Instr{Op::Trunc, 0, t, v.slot, 0});
      v = Operand{t, Type::Integer};
    }
    Operand index = CompileExpr(*s.index, std::nullopt);
    Emit(Instr{Op::Store, static_cast<std::uint32_t>(a.length), ElementSlot(a, 1), v.slot, index.slot});
  }

  std::uint32_t FunctionIndex(const stdlib::Intrinsic* f) {
    auto it = function_index_.find(f);
    if (it != function_index_.end()) return it->second;
    auto index = static_cast<std::uint32_t>(p_.functions.size());
    p_.functions.push_back(f->fn);
    p_.function_names.emplace_back(f->name);
    function_index_.emplace(f, index);
    return index;
  }

  Operand CompileCall(const Expr& e, std::optional<std::uint32_t> dest) {
    const stdlib::Intrinsic* f = stdlib::FindIntrinsic(e.name);
    if (f == nullptr) return CompileTableLookup(e, *stdlib::FindBlock(e.name), dest);
    // The arguments go to consecutive temporaries: the intrinsic reads an array.
    std::uint32_t first = 0;
    std::vector<std::uint32_t> arg_slots;
    std::size_t count = e.args.size() + (f->reads_time ? 1 : 0);
    for (std::size_t i = 0; i < count; ++i) arg_slots.push_back(NewTemp());
    if (!arg_slots.empty()) first = arg_slots.front();
    bool all_int = true;
    for (std::size_t i = 0; i < e.args.size(); ++i) {
      Operand a = CompileExpr(*e.args[i], arg_slots[i]);
      all_int = all_int && a.type == Type::Integer;
    }
    if (f->reads_time) {
      Emit(Instr{Op::Mov, 0, arg_slots.back(), p_.system_slot(SystemSlot::Time), 0});
    }
    std::uint32_t d = Target(dest);
    Emit(Instr{Op::Call, static_cast<std::uint32_t>(FunctionIndex(f)), d, first,
               static_cast<std::uint32_t>(count)});
    return Rounded(Operand{d, ResultTypeOf(*f, all_int)});
  }

  // AFGEN or NLFGEN in an expression (the checker lets only these blocks
  // stand there): the block call into a temporary, with hidden slots of its
  // own for this use.
  Operand CompileTableLookup(const Expr& e, const stdlib::Block& block, std::optional<std::uint32_t> dest) {
    std::uint32_t args = CompileBlockArguments(e, true);
    std::uint32_t state = AllocateBlockState(block, e);
    std::uint32_t d = Target(dest);
    Emit(Instr{Op::Block, static_cast<std::uint32_t>(BlockIndex(block)), d, args, state});
    return Rounded(Operand{d, Type::Real});
  }

  // ---- statements ----

  void CompileStatement(const Stmt& s) {
    if (s.label != 0) labels_[s.label] = Here();
    temp_top_ = 0;
    CompileStatementBody(s);
    if (s.label != 0) CloseLoops(s.label);
  }

  void CompileStatementBody(const Stmt& s) {
    switch (s.kind) {
      case StmtKind::Assign: CompileAssignment(s); break;
      case StmtKind::LogicalIf: CompileLogicalIf(s); break;
      case StmtKind::BlockIf: CompileBlockIf(s); break;
      case StmtKind::Goto:
        BeginStatement(s);
        gotos_.push_back(PendingGoto{Here(), s.goto_target});
        Emit(Instr{Op::Jump, 0, 0, 0, 0});
        break;
      case StmtKind::Continue: break;
      case StmtKind::Procedure: CompileProcedure(s); break;
      case StmtKind::Do: CompileDo(s); break;
      case StmtKind::ArithmeticIf: CompileArithmeticIf(s); break;
    }
  }

  // DO n I=start,end,step as IBM FORTRAN IV compiles it: the limits are
  // evaluated once, the body runs at least once, and after statement n the
  // loop goes on while (end - I) * step >= 0.
  void CompileDo(const Stmt& s) {
    BeginStatement(s);
    std::uint32_t var = SlotOf(s.targets[0].name);
    Operand start = CompileExpr(*s.args[0], std::nullopt);
    Emit(Instr{TypeOfSymbol(s.targets[0].name) == Type::Integer && start.type != Type::Integer
                   ? Op::Trunc : Op::Mov, 0, var, start.slot, 0});
    std::uint32_t end = AddSlot("", lang::SymbolKind::Variable);
    CompileExpr(*s.args[1], end);
    std::uint32_t step = AddSlot("", lang::SymbolKind::Variable, 1.0);
    if (s.args.size() > 2) CompileExpr(*s.args[2], step);
    loops_.push_back(OpenLoop{s.goto_target, var, end, step, Here(), statement_});
  }

  void CloseLoops(int label) {
    while (!loops_.empty() && loops_.back().label == label) {
      OpenLoop loop = loops_.back();
      loops_.pop_back();
      statement_ = loop.statement;
      temp_top_ = 0;
      std::uint32_t left = NewTemp(), signed_left = NewTemp(), go_on = NewTemp();
      Emit(Instr{Op::Add, 0, loop.var, loop.var, loop.step});
      Emit(Instr{Op::Sub, 0, left, loop.end, loop.var});
      Emit(Instr{Op::Mul, 0, signed_left, left, loop.step});
      Emit(Instr{Op::Ge, 0, go_on, signed_left, ConstantSlot(0.0)});
      Emit(Instr{Op::JumpIfZero, 0, 0, go_on, Here() + 2});
      Emit(Instr{Op::Jump, 0, 0, loop.body, 0});
    }
  }

  // IF (e) n1,n2,n3: to n1 if e < 0, n2 if e = 0, n3 if e > 0.
  void CompileArithmeticIf(const Stmt& s) {
    BeginStatement(s);
    Operand e = CompileExpr(*s.condition, std::nullopt);
    std::uint32_t zero = ConstantSlot(0.0);
    Op tests[2] = {Op::Lt, Op::Eq};
    for (int k = 0; k < 2; ++k) {
      std::uint32_t c = NewTemp();
      Emit(Instr{tests[k], 0, c, e.slot, zero});
      Emit(Instr{Op::JumpIfZero, 0, 0, c, Here() + 2});
      gotos_.push_back(PendingGoto{Here(), s.labels[k]});
      Emit(Instr{Op::Jump, 0, 0, 0, 0});
    }
    gotos_.push_back(PendingGoto{Here(), s.labels[2]});
    Emit(Instr{Op::Jump, 0, 0, 0, 0});
  }

  // A procedure's statements in written order; its labels are its own.
  void CompileProcedure(const Stmt& s) {
    auto outer_labels = std::move(labels_);
    auto outer_gotos = std::move(gotos_);
    auto outer_loops = std::move(loops_);
    labels_.clear();
    gotos_.clear();
    loops_.clear();
    for (const auto& b : s.body) CompileStatement(*b);
    for (const PendingGoto& g : gotos_) code_->instrs[g.at].a = labels_.at(g.label);
    labels_ = std::move(outer_labels);
    gotos_ = std::move(outer_gotos);
    loops_ = std::move(outer_loops);
  }

  void CompileAssignment(const Stmt& s) {
    BeginStatement(s);
    const stdlib::Block* block =
        s.value->kind == ExprKind::Call ? stdlib::FindBlock(s.value->name) : nullptr;
    if (block != nullptr) {
      CompileBlock(s, *block);
      return;
    }
    if (s.index) {
      CompileElementAssignment(s);
      return;
    }
    if (s.targets[0].name == lang::kStopFlag) {
      // FORTRAN's STOP: the run ends here (run_loop.cpp reports the statement).
      Emit(Instr{Op::Fail, static_cast<std::uint16_t>(FaultKind::Stop), 0, ConstantSlot(0.0), 0});
      return;
    }
    std::uint32_t target = SlotOf(s.targets[0].name);
    Type want = TypeOfSymbol(s.targets[0].name);
    if (want == Type::Integer) {
      Operand v = CompileExpr(*s.value, std::nullopt);
      Emit(Instr{v.type == Type::Integer ? Op::Mov : Op::Trunc, 0, target, v.slot, 0});
      return;
    }
    CompileExpr(*s.value, target);
  }

  std::uint32_t BlockIndex(const stdlib::Block& block) {
    auto it = block_index_.find(block.fn);
    if (it != block_index_.end()) return it->second;
    auto index = static_cast<std::uint32_t>(p_.blocks.size());
    p_.blocks.push_back(block.fn);
    p_.block_names.emplace_back(block.name);
    block_index_.emplace(block.fn, index);
    return index;
  }

  // The block's arguments in consecutive temporaries; a table block's first
  // argument (the table's name) is not compiled.
  std::uint32_t CompileBlockArguments(const Expr& call, bool table) {
    std::vector<std::uint32_t> slots;
    for (std::size_t i = 0; i < call.args.size(); ++i) slots.push_back(NewTemp());
    for (std::size_t i = table ? 1 : 0; i < call.args.size(); ++i) CompileExpr(*call.args[i], slots[i]);
    return slots.front();
  }

  // Hidden slots for one use of a memory or table block, reset at each run.
  std::uint32_t AllocateBlockState(const stdlib::Block& block, const Expr& call) {
    int count = block.state_slots;
    if (count == stdlib::kSlotsFromFirstArgument) {
      count = stdlib::DelayStateSlots(static_cast<int>(call.args[0]->number));
    }
    auto first = static_cast<std::uint32_t>(p_.slots.size());
    for (int i = 0; i < count; ++i) AddSlot("", lang::SymbolKind::Variable);
    if (block.kind == stdlib::BlockKind::Table) {
      const auto& names = p_.table_names;
      auto index = std::find(names.begin(), names.end(), call.args[0]->name) - names.begin();
      p_.initial_values[first] = static_cast<double>(index);
    }
    p_.block_state.emplace_back(first, first + static_cast<std::uint32_t>(count));
    return first;
  }

  // Y=INTGRL(IC,X,N): each derivative slot of Y(k) receives X(k).
  void CompileArrayIntegrator(const Stmt& s) {
    ReserveCode(static_cast<std::size_t>(std::count_if(model_.integrators.begin(), model_.integrators.end(),
                                                       [&](const lang::Integrator& in) { return in.stmt == &s; })));
    for (const lang::Integrator& in : model_.integrators) {
      if (in.stmt != &s) continue;
      Emit(Instr{Op::Mov, 0, p_.derivative_slot(SlotOfSymbol(in.state)), SlotOfSymbol(in.rate_symbol), 0});
    }
  }

  void CompileBlock(const Stmt& s, const stdlib::Block& block) {
    const Expr& call = *s.value;
    if (block.kind == stdlib::BlockKind::Integrator && call.args.size() == 3) {
      CompileArrayIntegrator(s);
      return;
    }
    std::uint32_t target = SlotOf(s.targets[0].name);
    switch (block.kind) {
      case stdlib::BlockKind::Integrator:
        // Y = INTGRL(IC, X): the derivative slot of Y receives X.
        CompileExpr(*call.args[1], p_.derivative_slot(target));
        return;
      case stdlib::BlockKind::ModeIntegrator: {
        // MODINT computes Y's derivative and may reset Y itself.
        std::uint32_t args = CompileBlockArguments(call, false);
        Emit(Instr{Op::Block, static_cast<std::uint32_t>(BlockIndex(block)),
                   p_.derivative_slot(target), args, target});
        Rounded(Operand{p_.derivative_slot(target), Type::Real});
        return;
      }
      case stdlib::BlockKind::Memory:
      case stdlib::BlockKind::Subroutine:
      case stdlib::BlockKind::Table: {
        bool table = block.kind == stdlib::BlockKind::Table;
        std::uint32_t args = CompileBlockArguments(call, table);
        std::uint32_t state = AllocateBlockState(block, call);
        Emit(Instr{Op::Block, static_cast<std::uint32_t>(BlockIndex(block)), target, args, state});
        Rounded(Operand{target, TypeOfSymbol(s.targets[0].name)});
        return;
      }
      case stdlib::BlockKind::Expansion:
        return;  // rewritten before checking
    }
  }

  // Evaluates a condition and returns the index of its JumpIfZero, to patch.
  std::uint32_t CompileCondition(const Expr& cond) {
    temp_top_ = 0;
    Operand c = CompileExpr(cond, SwitchSlot());
    std::uint32_t at = Here();
    Emit(Instr{Op::JumpIfZero, 0, 0, c.slot, 0});
    return at;
  }

  // A condition in DERIVATIVE keeps its value in a slot of its own: the
  // variable-step methods watch these switches for chattering.
  std::optional<std::uint32_t> SwitchSlot() {
    if (code_ != &p_.derivative) return std::nullopt;
    std::uint32_t slot = AddSlot("", lang::SymbolKind::Variable);
    p_.switches.push_back(Program::Switch{slot, statement_});
    return slot;
  }

  // The times of the model's time events (runtime/solve/events.h), each part into
  // a slot of its own, computed once per run after INITIAL.
  void CompileTimeEvents() {
    code_ = &p_.event_times;
    for (const TimeEventSource& e :
         FindTimeEvents(model_, options_.impuls_times_are_events)) {
      Program::TimeEvent event;
      if (e.kind == TimeEventSource::Kind::PulseEnd) {
        std::uint32_t state = PulseState(*e.stmt);
        if (state == Program::TimeEvent::kNone) continue;
        event.base = state + kPulseTriggerSlot;
        event.active = state + kPulseOnSlot;
      }
      BeginStatement(*e.stmt);
      temp_top_ = 0;
      event.time = AddSlot("", lang::SymbolKind::Variable);
      CompileExpr(*e.time, event.time);
      if (e.period != nullptr) {
        temp_top_ = 0;
        event.period = AddSlot("", lang::SymbolKind::Variable);
        CompileExpr(*e.period, event.period);
      }
      p_.time_events.push_back(event);
      for (std::uint32_t slot : {event.time, event.period, event.base, event.active}) {
        if (slot != Program::TimeEvent::kNone) p_.event_slots.push_back(slot);
      }
    }
  }

  // The first hidden slot of the pulse block (PULSE, blocks.def's PulseEnd
  // row) compiled from `s`.
  std::uint32_t PulseState(const Stmt& s) const {
    const stdlib::Block* pulse = nullptr;
    for (const stdlib::Block& b : stdlib::AllBlocks()) {
      if (b.time_event == stdlib::BlockTimeEvent::PulseEnd) pulse = &b;
    }
    for (const Code* code : {&p_.step_start, &p_.derivative}) {
      for (std::size_t i = 0; i < code->instrs.size(); ++i) {
        const Instr& in = code->instrs[i];
        if (in.op != Op::Block || pulse == nullptr || p_.blocks[in.aux] != pulse->fn) continue;
        if (p_.statements[code->statement_of[i]].span.loc == s.span.loc) return in.b;
      }
    }
    return Program::TimeEvent::kNone;
  }

  void CompileLogicalIf(const Stmt& s) {
    BeginStatement(s);
    std::uint32_t jump = CompileCondition(*s.condition);
    for (const auto& b : s.body) CompileStatement(*b);
    code_->instrs[jump].b = Here();
  }

  void CompileBlockIf(const Stmt& s) {
    std::vector<std::uint32_t> to_end;
    for (const lang::IfBranch& br : s.branches) {
      statement_ = static_cast<std::uint32_t>(p_.statements.size());
      p_.statements.push_back(StatementInfo{br.span, s.text, s.expanded_at});
      std::optional<std::uint32_t> skip;
      if (br.condition) skip = CompileCondition(*br.condition);
      for (const auto& b : br.body) CompileStatement(*b);
      if (skip) {
        to_end.push_back(Here());
        Emit(Instr{Op::Jump, 0, 0, 0, 0});
        code_->instrs[*skip].b = Here();
      }
    }
    for (std::uint32_t j : to_end) code_->instrs[j].a = Here();
  }

  void CompilePhase(lang::Phase phase, Code& code) {
    code_ = &code;
    for (const lang::CheckedSection& section : model_.phase(phase)) {
      labels_.clear();
      gotos_.clear();
      loops_.clear();
      for (const lang::SortUnit& unit : section.units) {
        // The checker makes Y=IMPL(...) and its loop one unit (lang/sema.cpp).
        if (unit.implicit_loop) {
          CompileImplicitLoop(unit);
          continue;
        }
        for (const Stmt* s : unit.statements) CompileStatement(*s);
      }
      for (const PendingGoto& g : gotos_) code.instrs[g.at].a = labels_.at(g.label);
    }
  }

  // Y=IMPL(IC,P,FOFY) and its loop (csmp-language.md 7.1), by plain
  // substitution, the reading chosen where the spec says the scheme is
  // unknown (11.8): Y starts at IC at every evaluation (so the result does
  // not depend on the evaluations before it), the loop's statements run in
  // written order, and the loop ends when |Y-FOFY| <= P*|Y|, Y keeping the
  // value its statements were computed from; otherwise Y = FOFY and the
  // loop runs again, at most 100 times in all, after which the run stops
  // with message 109.
  void CompileImplicitLoop(const lang::SortUnit& unit) {
    const Stmt& impl = *unit.statements[0];
    const Expr& call = *impl.value;
    BeginStatement(impl);
    const std::uint32_t impl_statement = statement_;
    temp_top_ = 0;
    const std::uint32_t y = SlotOf(impl.targets[0].name);
    const std::uint32_t fofy = SlotOf(call.args[2]->name);
    CompileExpr(*call.args[0], y);
    const std::uint32_t count = AddSlot("", lang::SymbolKind::Variable);
    Emit(Instr{Op::Mov, 0, count, ConstantSlot(0.0), 0});
    const std::uint32_t top = Here();
    for (std::size_t i = 1; i < unit.statements.size(); ++i) CompileStatement(*unit.statements[i]);
    statement_ = impl_statement;
    temp_top_ = 0;
    Operand p = CompileExpr(*call.args[1], std::nullopt);
    const std::uint32_t abs = FunctionIndex(stdlib::FindIntrinsic("ABS"));
    std::uint32_t diff = NewTemp(), error = NewTemp(), size = NewTemp(), bound = NewTemp(), done = NewTemp();
    Emit(Instr{Op::Sub, 0, diff, y, fofy});
    Emit(Instr{Op::Call, static_cast<std::uint32_t>(abs), error, diff, 1});
    Emit(Instr{Op::Call, static_cast<std::uint32_t>(abs), size, y, 1});
    Emit(Instr{Op::Mul, 0, bound, p.slot, size});
    Emit(Instr{Op::Le, 0, done, error, bound});
    Emit(Instr{Op::JumpIfZero, 0, 0, done, Here() + 2});
    std::uint32_t to_end = Here();
    Emit(Instr{Op::Jump, 0, 0, 0, 0});
    Emit(Instr{Op::Mov, 0, y, fofy, 0});
    Emit(Instr{Op::Add, 0, count, count, ConstantSlot(1.0)});
    std::uint32_t more = NewTemp();
    Emit(Instr{Op::Lt, 0, more, count, ConstantSlot(kImplMaxIterations)});
    Emit(Instr{Op::JumpIfZero, 0, 0, more, Here() + 2});
    Emit(Instr{Op::Jump, 0, 0, top, 0});
    Emit(Instr{Op::Fail, static_cast<std::uint32_t>(FaultKind::ImplIterations), 0, error, 0});
    code_->instrs[to_end].a = Here();
  }

  void CompileInitialConditions() {
    code_ = &p_.ic;
    ReserveCode(model_.integrators.size());
    p_.state_statements.reserve(model_.integrators.size());
    for (std::size_t i = 0; i < model_.integrators.size(); ++i) {
      const lang::Integrator& in = model_.integrators[i];
      // The elements of an array INTGRL share its statement's line, as
      // their derivatives' copies do (one per element was 100,000 copies
      // of its text in a large model).
      if (i == 0 || in.stmt != model_.integrators[i - 1].stmt) BeginStatement(*in.stmt);
      p_.state_statements.push_back(statement_);
      temp_top_ = 0;
      if (in.ic_symbol >= 0) {
        Emit(Instr{Op::Mov, 0, p_.ic_slots[i], SlotOfSymbol(in.ic_symbol), 0});
      } else {
        CompileExpr(*in.ic, p_.ic_slots[i]);
      }
    }
  }

  struct PendingGoto {
    std::uint32_t at;
    int label;
  };

  // A DO loop whose terminal statement has not been compiled yet.
  struct OpenLoop {
    int label;
    std::uint32_t var, end, step, body, statement;
  };

  const lang::CheckedModel& model_;
  lang::DiagnosticSink& diags_;
  CompileOptions options_;
  Program p_;
  Code* code_ = nullptr;
  std::uint32_t statement_ = 0;
  static constexpr std::uint32_t kNoSlot = std::numeric_limits<std::uint32_t>::max();
  std::vector<std::uint32_t> symbol_slot_;  // by symbol id
  std::uint32_t temp_top_ = 0;
  std::uint32_t temp_max_ = 0;
  std::unordered_map<std::uint64_t, std::uint32_t> constants_;
  std::unordered_map<const stdlib::Intrinsic*, std::uint32_t> function_index_;
  std::unordered_map<stdlib::BlockFn, std::uint32_t> block_index_;
  std::unordered_map<int, std::uint32_t> labels_;
  std::vector<PendingGoto> gotos_;
  std::vector<OpenLoop> loops_;
};

}  // namespace

std::uint32_t Program::find(const std::string& name) const {
  constexpr std::uint32_t kNone = std::numeric_limits<std::uint32_t>::max();
  auto it = slot_of.find(name);
  if (it != slot_of.end()) return it->second;
  // An array element the table leaves out (NameElementSlots): k - 1 slots
  // after the first element, whose slot has the name.
  lang::ElementRef e;
  if (!lang::SplitElementName(name, e) || e.index < 2) return kNone;
  std::string first_name(e.array);
  first_name += "(1)";
  auto first = slot_of.find(first_name);
  if (first == slot_of.end()) return kNone;
  const std::uint64_t slot = std::uint64_t{first->second} + static_cast<std::uint64_t>(e.index - 1);
  return slot < slots.size() && slot_name(static_cast<std::uint32_t>(slot)) == name ? static_cast<std::uint32_t>(slot) : kNone;
}

std::string Program::slot_name(std::uint32_t slot) const {
  const std::uint32_t ref = slots[slot].name_ref;
  if (ref == SlotInfo::kUnnamed) return {};
  if ((ref & SlotInfo::kElement) == 0) return names[ref];
  const ElementRun& run = element_runs[ref & ~SlotInfo::kElement];
  return lang::ElementName(run.array, run.first_index + static_cast<long>(slot - run.slot));
}

const char* OpName(Op op) {
  switch (op) {
#define OP(name, effect) \
  case Op::name: return #name;
#include "runtime/compile/opcodes.def"
#undef OP
  }
  return "?";
}

Program Compile(const lang::CheckedModel& model, lang::DiagnosticSink& diags,
                const CompileOptions& options) {
  return Compiler(model, diags, options).Run();
}

}  // namespace intgrl::runtime
