// The AST of a listing: what the parser hands to the checker.
//
// A Listing has the structure part (segments made of sections of statements)
// and, for every run, the data and control cards in force (RunDeck): the
// cards before the first END make run 1, the cards between END cards change
// the data for the runs after it. Nodes own their children and carry the
// source span of their text.
#pragma once

#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "lang/source.h"
#include "lang/token.h"

namespace intgrl::lang {

// ---- Expressions -----------------------------------------------------------

enum class ExprKind {
  Number,   // 10., 2 (integer if is_integer)
  Logical,  // .TRUE. / .FALSE.
  Name,     // a variable
  Call,     // NAME(args): a function, a functional block or an array element (sema tells)
  Unary,    // op is Minus, Plus or Not
  Binary,   // op is an arithmetic, relational or logical operator
};

struct Expr;
using ExprPtr = std::unique_ptr<Expr>;

struct Expr {
  ExprKind kind = ExprKind::Number;
  SourceSpan span;
  double number = 0.0;
  bool is_integer = false;
  std::string name;
  TokenKind op = TokenKind::End;
  std::vector<ExprPtr> args;
};

// ---- Statements ------------------------------------------------------------

enum class StmtKind {
  Assign,      // targets = value
  LogicalIf,   // IF (cond) body[0]
  BlockIf,     // IF (c1) THEN ... ELSE IF (c2) THEN ... ELSE ... ENDIF
  Goto,        // GO TO target
  Continue,    // nn CONTINUE
  Procedure,   // PROCEDURE outs=NAME(ins) ... ENDPRO: one sort unit, body in written order
  Do,          // DO n I=start,end[,step]: targets[0] is I, args the range, goto_target n
  ArithmeticIf,  // IF (e) n1,n2,n3: condition e, labels {n1,n2,n3}
};

struct Stmt;
using StmtPtr = std::unique_ptr<Stmt>;

struct Target {
  std::string name;
  SourceSpan span;
};

struct IfBranch {
  ExprPtr condition;  // null for the ELSE branch
  SourceSpan span;
  std::vector<StmtPtr> body;
};

struct Stmt {
  StmtKind kind = StmtKind::Assign;
  SourceSpan span;
  int label = 0;           // FORTRAN statement number, 0 if none
  std::string text;        // the squeezed card text, for dumps and messages
  std::vector<Target> targets;
  ExprPtr index;           // Assign to an array element A(I)=...: the subscript, else null
  ExprPtr value;           // Assign
  ExprPtr condition;       // LogicalIf
  std::vector<StmtPtr> body;       // LogicalIf: the one controlled statement
  std::vector<IfBranch> branches;  // BlockIf
  int goto_target = 0;     // Goto
  SourceSpan target_span;  // Goto
  std::vector<ExprPtr> args;   // Do: start, end [, step]
  std::vector<int> labels;     // ArithmeticIf: the three statement numbers
  std::string block_name;      // Procedure: the name after '=' (only a label)
  std::vector<Target> inputs;  // Procedure: the declared inputs
  // For a statement made by expanding a macro or a block (REALPL, ...): the
  // call it came from; invalid for a statement written in the listing.
  SourceSpan expanded_at;
  // An assignment whose first letters read like a card keyword, `PARM MU=.05`
  // read as PARMMU=.05: the keyword (PARAM) and where those letters stand.
  // The checker warns if nothing uses what it sets (message W1081).
  std::string card_like;
  SourceSpan card_like_span;
};

// CALL RERUN (TERMINAL only) is the statement `ZZRERN = 1`: the run control
// reads this translator variable after TERMINAL and makes the run again.
inline constexpr const char* kRerunFlag = "ZZRERN";
// CALL DEBUG(N, T) is the statement `ZZDEBG = DEBUG(N, T)`, a call of the
// DEBUG block (stdlib/blocks.def); the dumps leave this variable out.
inline constexpr const char* kDebugFlag = "ZZDEBG";
// STOP in a FORTRAN subprogram (FST, lang/fst/fortran.h) is the statement
// `ZZSTOP = 1`: the compiler makes it a run-time error that ends the run
// there, reported with the statement's text ("STOP 'message'").
inline constexpr const char* kStopFlag = "ZZSTOP";
// WRITE and PRINT in a FORTRAN subprogram (FST, lang/fst/fortran_io.h) are
// the statement `ZZWRIT = FSTWRT(k, n, values)`, a call of the FSTWRT
// block; like ZZDEBG, the variable orders nothing and is never printed.
inline constexpr const char* kWriteFlag = "ZZWRIT";

// ---- Structure -------------------------------------------------------------

enum class SegmentKind { Initial, Dynamic, Derivative, Terminal };
constexpr int kSegmentCount = 4;
const char* SegmentName(SegmentKind kind);

// A run of statements between NOSORT/SORT cards: sorted (parallel) or in
// written order (procedural).
struct Section {
  bool sorted = true;
  SourceSpan span;
  std::vector<StmtPtr> statements;
};

struct Segment {
  SegmentKind kind = SegmentKind::Dynamic;
  bool present = false;  // a card opened it
  SourceSpan span;
  std::vector<Section> sections;
};

// ---- Data and control cards ------------------------------------------------

enum class DataKind { Const, Param, Incon, Table };  // Table: items name array elements, A(3)

struct DataItem {
  std::string name;
  SourceSpan span;
  std::vector<double> values;  // more than one makes a family of runs
  bool is_integer = false;
  SourceSpan list_span;        // the parenthesised list, if there is one
};

// What `n*v` means in a list of values (csmp-language.md 2.7, 11 item 5):
// Stenstrom's CSMP III reading, n further values each v more than the last
// (`(0.1,0.3,4*0.2)` is 0.1, 0.3, 0.5, 0.7, 0.9, 1.1), or the S/360 FORTRAN
// DATA reading, the value v n times.
enum class NStarReading { Increment, Repeat };

struct DataCard {
  DataKind kind = DataKind::Param;
  SourceSpan span;
  std::vector<DataItem> items;
};

// TIMER (CSMP) or CONTRL (DSL/VS): FINTIM=1.0, DELT=0.001, ...
struct TimerCard {
  SourceSpan span;
  std::vector<DataItem> items;
};

struct MethodCard {
  std::string name;
  SourceSpan span;
};

enum class OutputKind { Print, Save, Output };

struct NameRef {
  std::string name;
  SourceSpan span;
};

// PRINT [interval,] names; SAVE [interval,] names; OUTPUT names.
struct OutputCard {
  OutputKind kind = OutputKind::Print;
  SourceSpan span;
  std::optional<double> interval;
  SourceSpan interval_span;
  std::vector<NameRef> names;
};

// One KEY=value[,value...] or a bare flag inside GRAPH parentheses.
struct GraphOption {
  std::string key;                 // empty for a bare value
  std::vector<std::string> values; // literal text of each value (strings unquoted)
  SourceSpan span;
};

struct GraphAxis {
  NameRef variable;
  std::vector<GraphOption> options;
};

// GRAPH (id, options) X(options) Y1(options) Y2(options) ...
struct GraphCard {
  SourceSpan span;
  std::string id;
  std::vector<GraphOption> options;
  std::vector<GraphAxis> axes;  // axes[0] is the X variable
};

// LABEL (ids) text, or LABEL text.
struct LabelCard {
  SourceSpan span;
  std::vector<std::string> ids;
  std::string text;
};

// FUNCTION NAME = x1,y1, x2,y2, ...  (or (x1,y1),(x2,y2),...): a table for
// AFGEN and NLFGEN.
struct FunctionTable {
  std::string name;
  SourceSpan span;
  std::vector<double> x;
  std::vector<double> y;
};

// The data and control cards read for one run, in card order.
// FINISH name=limit, ...: the run stops when the variable reaches the limit,
// a number or another variable (csmp-language.md 5.2).
struct FinishItem {
  NameRef variable;
  double value = 0.0;
  NameRef limit_name;  // an empty name: the limit is `value`
  // The condition as the listing wrote it, where the item stands for one
  // (FST's FINISH DVS > 2., the item ZZFINk=0.5); empty for NAME=limit.
  std::string condition;
};

struct FinishCard {
  SourceSpan span;
  std::vector<FinishItem> items;
};

// RELERR / ABSERR [name=]value, ...: the error bounds of integrator outputs
// for the variable-step methods; an item without a name sets the default.
struct ErrorBoundItem {
  NameRef name;  // empty: every integrator without a bound of its own
  double value = 0.0;
};

struct ErrorBoundCard {
  bool relative = true;  // RELERR; false for ABSERR
  SourceSpan span;
  std::vector<ErrorBoundItem> items;
};

// PAGE options for the OUTPUT card before it (csmp-language.md 6.2):
// XYPLOT, GROUP, HEIGHT=h, WIDTH=w; other options are kept in `others`.
struct PageCard {
  SourceSpan span;
  std::size_t output_count = 0;  // RunDeck::outputs.size() when the card was read
  bool xyplot = false;
  bool group = false;
  std::optional<double> height;
  std::optional<double> width;
  std::vector<std::string> others;
};

// PRTPLT X(Y1,Y2), Z(3.0,4.0,Y3), W: print-plots of S/360 CSMP.
struct PrtpltItem {
  NameRef variable;
  std::optional<double> low, high;  // fixed limits, both or neither
  std::vector<NameRef> beside;      // printed beside the plot
};

struct PrtpltCard {
  SourceSpan span;
  std::vector<PrtpltItem> items;
};

// RANGE A, B / PREPAR A, B: a list of names.
struct NameListCard {
  SourceSpan span;
  std::vector<NameRef> names;
};

// RESET name, ...: output and finish specifications cancelled for the runs
// that follow (csmp-language.md 2.7; lang/run_decks.h applies them).
enum class ResetKind { Print, Output, Prtplt, Prepar, Finish, Range, Label, Title };

struct RunDeck {
  SourceSpan end_span;  // the END card that closed it (invalid if none)
  // Closed by CONTINUE instead of END: this run goes on from where the run
  // before it stopped (no TIME 0, no INITIAL, no IC reload; FINTIM absolute).
  bool continues = false;
  std::vector<ResetKind> resets;  // RESET cards read in this deck
  std::vector<DataCard> data;
  std::vector<TimerCard> timers;
  std::vector<MethodCard> methods;
  std::vector<OutputCard> outputs;
  std::vector<GraphCard> graphs;
  std::vector<LabelCard> labels;
  std::vector<FunctionTable> functions;
  std::vector<FinishCard> finishes;
  std::vector<ErrorBoundCard> error_bounds;
  std::optional<std::string> title;
  std::vector<PageCard> pages;          // PAGE
  std::vector<PrtpltCard> prtplts;      // PRTPLT
  std::vector<NameListCard> ranges;     // RANGE
  std::vector<NameListCard> prepares;   // PREPAR / PREPARE
};

// MACRO outs=NAME(dummies) ... ENDMAC
struct MacroDef {
  std::string name;
  SourceSpan span;
  std::vector<Target> outputs;
  std::vector<Target> dummies;
  std::vector<StmtPtr> body;
};

// STORAGE A(10), B(5): one-dimensional REAL arrays (csmp-language.md 2.6, 4.5).
struct ArrayDecl {
  std::string name;
  int length = 0;
  SourceSpan span;
  // A FORTRAN CHARACTER variable's codes, one a slot (FST's front end,
  // lang/fst/fortran_characters.cpp): named so in messages.
  bool characters = false;
};

// MEMORY RHO(9), GADGET / HISTORY PARI(4): storage for user-written memory
// subprograms (csmp-language.md 4.5). Kept for the record; see sema.cpp.
struct MemoryDecl {
  bool history = false;
  ArrayDecl item;  // length 0 for a name without a size
};

// RENAME TIME=DISP, DELT=DELTX: a system variable known by another name
// (csmp-language.md 2.6, 5.5); the old name is then free for the model.
struct RenameItem {
  NameRef from;  // the system variable's own name
  NameRef to;    // the name the listing uses for it
};

struct Listing {
  std::uint32_t file_id = 0;
  bool has_derivative = false;  // a DERIVATIVE card: the DSL/VS dialect
  bool has_dslvs_cards = false; // a CONTRL or SAVE card, which only DSL/VS has
  bool has_include = false;     // an INCLUDE card: intgrl's own file, not strict CSMP III
  Segment segments[kSegmentCount];
  std::vector<RunDeck> runs;    // at least one
  std::vector<NameRef> fixed;   // FIXED: integer variables
  std::vector<ArrayDecl> storage;  // STORAGE: arrays
  std::vector<MemoryDecl> memory;  // MEMORY / HISTORY
  std::vector<MacroDef> macros;
  std::vector<RenameItem> renames;  // RENAME cards, in card order

  Segment& segment(SegmentKind k) { return segments[static_cast<int>(k)]; }
  const Segment& segment(SegmentKind k) const { return segments[static_cast<int>(k)]; }
};

}  // namespace intgrl::lang
