// CHARACTER values of FORTRAN subprograms (inliner.h, docs/fst.md).
//
// A CHARACTER*n variable is a STORAGE array of n slots, one character code
// (a byte) each; an array of m such values has m*n slots, element k's
// characters from slot (k-1)*n+1, so a dummy sees the actual's characters
// in sequence, as FORTRAN associates them. Every length is known when the
// copy is made: an assumed length (*(*)) is the actual argument's. So a
// CHARACTER expression becomes the list of its character codes, each an
// ordinary expression, and every operation on it the operations on those:
//   - an assignment is one assignment per character of the target, the
//     right side cut or padded with blanks (through a temporary when it
//     reads the target's own storage: S(2:4) = S(1:3));
//   - a relation compares the two values padded with blanks to the same
//     length, by character code (ASCII, as gfortran);
//   - LEN is a constant, ICHAR a code, INDEX and LEN_TRIM expressions over
//     the codes; CHAR(I) is the code I.
// No instruction is new: the interpreter and the JIT run the result alike.
#include <algorithm>
#include <set>

#include "lang/ast_util.h"
#include "lang/fst/fortran_character_syntax.h"
#include "lang/fst/fortran_io.h"
#include "lang/fst/inliner.h"
#include "lang/limits.h"

namespace intgrl::lang::fst {
namespace {

constexpr double kBlank = 32.0;
// Characters per term of a comparison: a sum of signs times powers of two
// below 2**16 is exact in IEEE single and IBM hexadecimal floats too
// (--float32, --ibm-float).
constexpr std::size_t kCompareChunk = 16;

ExprPtr Call(const char* name, std::vector<ExprPtr> args, SourceSpan at) { return MakeCall(name, std::move(args), at); }

template <typename... A>
std::vector<ExprPtr> List(A... a) {
  std::vector<ExprPtr> out;
  (out.push_back(std::move(a)), ...);
  return out;
}

// terms[lo, hi) combined with `op`, as a balanced tree (no deep nesting).
ExprPtr Balanced(TokenKind op, std::vector<ExprPtr>& terms, std::size_t lo, std::size_t hi) {
  if (hi - lo == 1) return std::move(terms[lo]);
  std::size_t mid = lo + (hi - lo) / 2;
  ExprPtr a = Balanced(op, terms, lo, mid);
  return MakeBinary(op, std::move(a), Balanced(op, terms, mid, hi));
}

// The largest of `terms` (at least one), as an INTEGER.
ExprPtr Largest(std::vector<ExprPtr> terms, SourceSpan at) {
  if (terms.size() == 1) terms.push_back(WholeNumber(0, at));
  return MakeCall("MAX0", std::move(terms), at);
}

bool SameExpr(const Expr& a, const Expr& b) {
  if (a.kind != b.kind || a.number != b.number || a.name != b.name || a.op != b.op || a.args.size() != b.args.size()) {
    return false;
  }
  for (std::size_t i = 0; i < a.args.size(); ++i) {
    if (!SameExpr(*a.args[i], *b.args[i])) return false;
  }
  return true;
}

bool Reads(const Expr& e, const std::string& array) {
  if ((e.kind == ExprKind::Name || e.kind == ExprKind::Call) && e.name == array) return true;
  for (const ExprPtr& a : e.args) {
    if (Reads(*a, array)) return true;
  }
  return false;
}

// LEN_TRIM of `chars`: the last position that is not a blank, or 0.
ExprPtr LenTrim(const std::vector<ExprPtr>& chars, SourceSpan at) {
  if (chars.empty()) return WholeNumber(0, at);
  std::vector<ExprPtr> terms;
  for (std::size_t p = 0; p < chars.size(); ++p) {
    ExprPtr code = MakeBinary(TokenKind::Minus, CloneExpr(*chars[p]), WholeNumber(kBlank, at));
    auto pos = static_cast<double>(p + 1);
    terms.push_back(Call("FCNSW", List(std::move(code), WholeNumber(pos, at), WholeNumber(0, at), WholeNumber(pos, at)), at));
  }
  return Largest(std::move(terms), at);
}

}  // namespace

bool Inliner::IsCharacter(const Expr& e, const Copy& c) const {
  return c.sub != nullptr && IsCharacterExpr(e, *c.sub);
}

bool Inliner::RefusedCharacterFunction(const Expr& e, const Copy& c) {
  static const std::set<std::string> kRefused = {"ADJUSTL", "ADJUSTR", "REPEAT", "LGE",   "LGT",
                                                 "LLE",     "LLT",     "SCAN",   "VERIFY"};
  if (c.sub == nullptr || e.kind != ExprKind::Call || !kRefused.contains(e.name) || c.names.contains(e.name) ||
      c.sub->arrays.contains(e.name) || setup_.find_subprogram(e.name) != nullptr) {
    return false;
  }
  diags_.report(DiagCode::FortranUnsupported, e.span,
                "the CHARACTER function " + e.name + " is not supported (intgrl has LEN, INDEX, CHAR, ICHAR, "
                "LEN_TRIM and TRIM)");
  return true;
}

long Inliner::CharLength(const Copy& c, const std::string& n) const {
  auto it = c.char_lengths.find(n);
  return it == c.char_lengths.end() ? 1 : it->second;
}

void Inliner::DeclareCharacter(Copy& c, const std::string& name) {
  const Subprogram& sub = *c.sub;
  const SourceSpan at = sub.arrays.contains(name) ? sub.arrays.at(name).span : sub.span;
  // A CHARACTER*(*) FUNCTION's result has the length the reference gives it.
  auto preset = c.char_lengths.find(name);
  std::optional<long> length = preset != c.char_lengths.end() ? std::optional<long>(preset->second) : sub.CharLength(name);
  if (!length || *length < 1 || *length > kMaxCharacterLength) {
    diags_.report(DiagCode::FortranUnsupported, at,
                  length ? name + " has length " + std::to_string(*length) + "; a CHARACTER variable has 1 to " +
                               std::to_string(kMaxCharacterLength)
                         : "CHARACTER*(*) " + name + " is neither a dummy argument nor a PARAMETER; a local "
                           "CHARACTER variable needs a constant length");
    return;
  }
  long elements = 1;
  if (auto a = sub.arrays.find(name); a != sub.arrays.end()) {
    std::optional<long> size = sub.ConstantSize(a->second);
    if (!size) {
      diags_.report(DiagCode::FortranUnsupported, at,
                    "a local array needs constant bounds (numbers or PARAMETERs, upper >= lower); " + name + "'s are not");
      return;
    }
    elements = *size;
  }
  const long slots = elements * *length;
  if (elements > static_cast<long>(kMaxArrayElements) || slots > static_cast<long>(kMaxArrayElements)) {
    diags_.report(DiagCode::ArrayTooLarge, at,
                  name + " has " + std::to_string(slots) + " characters; an array holds at most " +
                      std::to_string(kMaxArrayElements));
    return;
  }
  std::string local = c.prefix + name;
  c.names[name] = local;
  c.char_lengths[name] = *length;
  listing_.storage.push_back(ArrayDecl{local, static_cast<int>(slots), at, true});
}

void Inliner::BindCharacterDummy(Copy& c, const std::string& dummy, long actual_length, SourceSpan at) {
  const Subprogram& sub = *c.sub;
  const std::string what = std::string(sub.is_function ? "FUNCTION " : "SUBROUTINE ") + sub.name;
  const bool character = sub.TypeOf(dummy) == FortranType::Character;
  if (character != (actual_length >= 0)) {
    diags_.report(DiagCode::FstCall, at,
                  character ? what + " takes a CHARACTER argument " + dummy + "; this one is not CHARACTER"
                            : what + "'s argument " + dummy + " is not CHARACTER; this one is")
        .notes.push_back(DiagNote{sub.span, what});
    return;
  }
  if (!character) return;
  std::optional<long> declared = sub.CharLength(dummy);
  auto length = sub.char_lengths.find(dummy);
  if (length != sub.char_lengths.end() && length->second && !declared) {
    diags_.report(DiagCode::FortranUnsupported, at,
                  dummy + "'s length is neither a number, a PARAMETER nor *: it is not supported");
    return;
  }
  if (declared && *declared > actual_length) {
    diags_.report(DiagCode::FstCall, at,
                  what + "'s " + dummy + " is CHARACTER*" + std::to_string(*declared) +
                      ", longer than the actual argument's " + std::to_string(actual_length) + " characters")
        .notes.push_back(DiagNote{sub.span, what});
    return;
  }
  c.char_lengths[dummy] = declared.value_or(actual_length);
}

void Inliner::HoldCharacters(Copy& c, const std::string& dummy, std::vector<ExprPtr> codes, SourceSpan at,
                             std::vector<StmtPtr>& out) {
  BindCharacterDummy(c, dummy, static_cast<long>(codes.size()), at);
  auto length = c.char_lengths.find(dummy);
  if (length == c.char_lengths.end()) return;  // refused
  codes.resize(static_cast<std::size_t>(length->second));
  std::string local = c.prefix + dummy;
  c.names[dummy] = local;
  listing_.storage.push_back(ArrayDecl{local, static_cast<int>(std::max<std::size_t>(codes.size(), 1)), at});
  StoreCodes(local, codes, at, c.call, c.sub->name + " argument " + dummy, out);
}

void Inliner::StoreCodes(const std::string& local, const std::vector<ExprPtr>& codes, SourceSpan at, SourceSpan call,
                         const std::string& text, std::vector<StmtPtr>& out) {
  for (std::size_t k = 0; k < codes.size(); ++k) {
    StmtPtr s = MakeAssignment(local, CloneExpr(*codes[k]), at, text);
    s->index = WholeNumber(static_cast<double>(k + 1), at);
    s->expanded_at = call;
    out.push_back(std::move(s));
  }
}

std::vector<ExprPtr> Inliner::RunCharacters(const CharRun& run, SourceSpan at) {
  std::vector<ExprPtr> out;
  for (long p = 0; p < run.length; ++p) {
    ExprPtr element = FoldInteger(TokenKind::Plus, CloneExpr(*run.first), WholeNumber(static_cast<double>(p), at));
    out.push_back(MakeCall(run.array, List(std::move(element)), at));
  }
  return out;
}

std::optional<CharRun> Inliner::RunOf(const Expr& e, Copy& c, FunctionValues& needs, int depth,
                                      std::optional<DynamicSubstring>* dynamic) {
  const Subprogram& sub = *c.sub;
  if (e.kind == ExprKind::Name && sub.TypeOf(e.name) == FortranType::Character) {
    if (sub.arrays.contains(e.name)) {
      diags_.report(DiagCode::FortranUnsupported, e.span,
                    e.name + " is a whole CHARACTER array; only its elements are values here");
      return std::nullopt;
    }
    return CharRun{Rename(c, e.name), WholeNumber(1, e.span), CharLength(c, e.name)};
  }
  if (e.kind != ExprKind::Call) return std::nullopt;
  if (sub.arrays.contains(e.name) && sub.TypeOf(e.name) == FortranType::Character) {
    std::vector<const Expr*> subscripts;
    for (const ExprPtr& a : e.args) subscripts.push_back(a.get());
    const long length = CharLength(c, e.name);
    ExprPtr element = ElementNumber(e.name, sub.arrays.at(e.name), subscripts, e.span, c, needs, depth);
    ExprPtr before = FoldInteger(TokenKind::Minus, std::move(element), WholeNumber(1, e.span));
    ExprPtr first = FoldInteger(TokenKind::Plus, FoldInteger(TokenKind::Star, std::move(before), WholeNumber(length, e.span)),
                                WholeNumber(1, e.span));
    return CharRun{Rename(c, e.name), std::move(first), length};
  }
  if (e.name != kSubstringCall || e.args.size() != 3) return std::nullopt;
  std::optional<CharRun> base = RunOf(*e.args[0], c, needs, depth);
  if (!base) {
    diags_.report(DiagCode::FortranUnsupported, e.span,
                  "a substring is taken of a CHARACTER variable or array element here");
    return std::nullopt;
  }
  const Expr& lower = *e.args[1];
  const Expr& upper = *e.args[2];
  const bool to_end = upper.kind == ExprKind::Name && upper.name == kSubstringEnd;
  auto constant = [&](const Expr& b) -> std::optional<long> {
    if (b.kind == ExprKind::Number && b.is_integer) return static_cast<long>(b.number);
    if (b.kind == ExprKind::Name && sub.TypeOf(b.name) == FortranType::Integer) return sub.ConstantBound(b);
    return std::nullopt;
  };
  std::optional<long> lo = constant(lower);
  std::optional<long> hi = to_end ? std::optional<long>(base->length) : constant(upper);
  if (lo && hi) {
    if (*hi < *lo) return CharRun{base->array, std::move(base->first), 0};
    if (*lo < 1 || *hi > base->length) {
      diags_.report(DiagCode::FortranSyntax, e.span,
                    "the substring (" + std::to_string(*lo) + ":" + std::to_string(*hi) + ") is outside its value, of " +
                        std::to_string(base->length) + " characters");
      return std::nullopt;
    }
    ExprPtr first = FoldInteger(TokenKind::Plus, std::move(base->first), WholeNumber(static_cast<double>(*lo - 1), e.span));
    return CharRun{base->array, std::move(first), *hi - *lo + 1};
  }
  // S(I:I), S(I:I+k): the length is known, the place is not.
  long length = 0;
  if (SameExpr(lower, upper)) {
    length = 1;
  } else if (upper.kind == ExprKind::Binary && upper.op == TokenKind::Plus && SameExpr(*upper.args[0], lower) &&
             IsWhole(*upper.args[1]) && upper.args[1]->number >= 0) {
    length = static_cast<long>(upper.args[1]->number) + 1;
  } else {
    auto integer = [&](const Expr& b) {
      ExprPtr v = CopyExpr(b, c, needs, depth);
      const bool whole = IsWhole(b) || (b.kind == ExprKind::Name && sub.TypeOf(b.name) == FortranType::Integer);
      return whole ? std::move(v) : MakeCall("INT", List(std::move(v)), b.span);
    };
    if (dynamic == nullptr) {
      diags_.report(DiagCode::FortranUnsupported, e.span,
                    "this substring's length is not known when the subprogram is read, which intgrl supports in an "
                    "assignment, a comparison and an output list; not here (constant bounds, S(I:I) or S(I:I+3) "
                    "are supported everywhere)");
      return std::nullopt;
    }
    ExprPtr lo = integer(lower);
    ExprPtr hi = to_end ? WholeNumber(static_cast<double>(base->length), e.span) : integer(upper);
    *dynamic = DynamicSubstring{std::move(*base), std::move(lo), std::move(hi), e.span};
    return std::nullopt;
  }
  ExprPtr at = CopyExpr(lower, c, needs, depth);
  const bool integer = IsWhole(lower) || (lower.kind == ExprKind::Name && sub.TypeOf(lower.name) == FortranType::Integer);
  if (!integer) at = MakeCall("INT", List(std::move(at)), lower.span);
  ExprPtr first = FoldInteger(TokenKind::Plus, std::move(base->first),
                              FoldInteger(TokenKind::Minus, std::move(at), WholeNumber(1, e.span)));
  return CharRun{base->array, std::move(first), length};
}

// Position k of the base (k an expression), read only where it is in
// lower..upper; where the substring is empty, position 1, so that only a
// non-empty substring outside its value faults (E1060).
ExprPtr DynamicElement(const DynamicSubstring& d, ExprPtr k) {
  const SourceSpan at = d.span;
  ExprPtr within = MakeCall("MIN0", List(std::move(k), CloneExpr(*d.upper)), at);
  ExprPtr empty_test = MakeBinary(TokenKind::Minus, CloneExpr(*d.upper), CloneExpr(*d.lower));
  ExprPtr position = MakeCall("INSW", List(std::move(empty_test), WholeNumber(1, at), std::move(within)), at);
  ExprPtr element = FoldInteger(TokenKind::Plus, FoldInteger(TokenKind::Minus, CloneExpr(*d.base.first), WholeNumber(1, at)),
                                std::move(position));
  return MakeCall(d.base.array, List(std::move(element)), at);
}

std::vector<ExprPtr> Inliner::DynamicCharacters(const DynamicSubstring& d) {
  const SourceSpan at = d.span;
  std::vector<ExprPtr> out;
  for (long p = 1; p <= d.base.length; ++p) {
    // Position k = lower + p - 1 of the base; a blank past upper.
    ExprPtr k = FoldInteger(TokenKind::Plus, CloneExpr(*d.lower), WholeNumber(static_cast<double>(p - 1), at));
    ExprPtr past = MakeBinary(TokenKind::Minus, CloneExpr(*d.upper), CloneExpr(*k));
    out.push_back(MakeCall("INSW", List(std::move(past), WholeNumber(kBlank, at), DynamicElement(d, std::move(k))), at));
  }
  return out;
}

void Inliner::AssignDynamic(const DynamicSubstring& d, std::vector<ExprPtr> value, const Stmt& s, Copy& c,
                            std::vector<StmtPtr>& statements) {
  const SourceSpan at = s.span;
  // The value first (it may read the target), then each position p of the
  // base with lower <= p <= upper gets character p - lower + 1 of it.
  const auto n = static_cast<long>(value.size());
  std::string temp = c.prefix + "ZZCH" + std::to_string(++char_temps_);
  listing_.storage.push_back(ArrayDecl{temp, static_cast<int>(std::max<long>(n, 1)), at});
  StoreCodes(temp, value, at, c.call, s.text, statements);
  // A non-empty substring outside its value faults here, as it reads its ends (E1060).
  std::string check = c.prefix + "ZZCHK";
  ExprPtr ends = MakeBinary(TokenKind::Plus, DynamicElement(d, CloneExpr(*d.lower)), DynamicElement(d, CloneExpr(*d.upper)));
  StmtPtr read = MakeAssignment(check, std::move(ends), at, s.text);
  read->expanded_at = c.call;
  statements.push_back(std::move(read));
  for (long p = 1; p <= d.base.length; ++p) {
    ExprPtr m = FoldInteger(TokenKind::Minus, WholeNumber(static_cast<double>(p + 1), at), CloneExpr(*d.lower));
    ExprPtr code = WholeNumber(kBlank, at);
    if (n > 0) {
      ExprPtr past = MakeBinary(TokenKind::Minus, WholeNumber(static_cast<double>(n), at), CloneExpr(*m));
      ExprPtr held = MakeCall(temp, List(MakeCall("MAX0", List(WholeNumber(1, at), MakeCall("MIN0", List(std::move(m), WholeNumber(static_cast<double>(n), at)), at)), at)), at);
      code = MakeCall("INSW", List(std::move(past), WholeNumber(kBlank, at), std::move(held)), at);
    }
    StmtPtr a = MakeAssignment(d.base.array, std::move(code), at, s.text);
    a->index = FoldInteger(TokenKind::Plus, CloneExpr(*d.base.first), WholeNumber(static_cast<double>(p - 1), at));
    a->expanded_at = c.call;
    ExprPtr from = MakeBinary(TokenKind::Le, CloneExpr(*d.lower), WholeNumber(static_cast<double>(p), at));
    ExprPtr to = MakeBinary(TokenKind::Le, WholeNumber(static_cast<double>(p), at), CloneExpr(*d.upper));
    auto guard = std::make_unique<Stmt>();
    guard->kind = StmtKind::BlockIf;
    guard->span = at;
    guard->text = s.text;
    guard->expanded_at = c.call;
    guard->branches.push_back(IfBranch{MakeBinary(TokenKind::And, std::move(from), std::move(to)), at, {}});
    guard->branches.back().body.push_back(std::move(a));
    statements.push_back(std::move(guard));
  }
}

std::vector<ExprPtr> Inliner::Characters(const Expr& e, Copy& c, FunctionValues& needs, int depth, ExprPtr* trimmed) {
  std::vector<ExprPtr> out;
  if (e.kind == ExprKind::Call && e.name == kStringCall) {
    for (std::size_t k = 1; k < e.args.size(); ++k) out.push_back(CloneExpr(*e.args[k]));
    return out;
  }
  if (e.kind == ExprKind::Call && e.name == kConcatCall) {
    for (const ExprPtr& a : e.args) {
      for (ExprPtr& ch : Characters(*a, c, needs, depth)) out.push_back(std::move(ch));
      if (out.size() > static_cast<std::size_t>(kMaxCharacterLength)) {
        diags_.report(DiagCode::FortranUnsupported, e.span,
                      "this concatenation is longer than " + std::to_string(kMaxCharacterLength) +
                          " characters, the longest CHARACTER value intgrl holds");
        out.clear();
        return out;
      }
    }
    return out;
  }
  if (RefusedCharacterFunction(e, c)) return out;
  const bool code = e.kind == ExprKind::Call && (e.name == "CHAR" || e.name == "ACHAR");
  if (e.kind == ExprKind::Call && (code || e.name == "TRIM") && e.args.size() != 1) {
    diags_.report(DiagCode::ArgumentCount, e.span, e.name + " takes one argument");
    return out;
  }
  if (code) {
    const Expr& a = *e.args[0];
    if (IsCharacter(a, c)) {
      diags_.report(DiagCode::FortranSyntax, a.span, e.name + " takes an INTEGER code, not a CHARACTER value");
      return out;
    }
    ExprPtr value = CopyExpr(a, c, needs, depth);
    if (!IsWhole(*value)) value = MakeCall("INT", List(std::move(value)), e.span);
    out.push_back(std::move(value));
    return out;
  }
  if (e.kind == ExprKind::Call && e.name == "TRIM") {
    if (trimmed == nullptr) {
      diags_.report(DiagCode::FortranUnsupported, e.span,
                    "TRIM is supported in an output list, an assignment and a comparison, where the trimmed length "
                    "is not needed when the subprogram is read; not here");
      return out;
    }
    out = Characters(*e.args[0], c, needs, depth);
    *trimmed = LenTrim(out, e.span);
    return out;
  }
  if (e.kind == ExprKind::Call && !c.names.contains(e.name) && !c.sub->arrays.contains(e.name)) {
    const Subprogram* f = setup_.find_subprogram(e.name);
    if (f != nullptr && f->is_function) {
      long length = c.sub->TypeOf(e.name) == FortranType::Character ? c.sub->CharLength(e.name).value_or(-1) : -1;
      ExprPtr result = ExpandFunction(*f, e, c, needs, depth, &length);
      if (result->kind != ExprKind::Name) return out;  // refused
      return RunCharacters(CharRun{result->name, WholeNumber(1, e.span), length}, e.span);
    }
  }
  std::optional<DynamicSubstring> dynamic;
  if (std::optional<CharRun> run = RunOf(e, c, needs, depth, trimmed ? &dynamic : nullptr)) {
    return RunCharacters(*run, e.span);
  }
  if (dynamic) {
    // Where trailing blanks do not matter; an output list writes MAX(0, J - I + 1) of them.
    out = DynamicCharacters(*dynamic);
    if (!out.empty()) {
      // A non-empty substring past its value's end faults (E1060) as it reads its last position.
      ExprPtr end = DynamicElement(*dynamic, CloneExpr(*dynamic->upper));
      out[0] = MakeBinary(TokenKind::Plus, std::move(out[0]), MakeBinary(TokenKind::Star, WholeNumber(0, e.span), std::move(end)));
    }
    ExprPtr count = MakeBinary(TokenKind::Minus, FoldInteger(TokenKind::Plus, CloneExpr(*dynamic->upper), WholeNumber(1, e.span)),
                               CloneExpr(*dynamic->lower));
    *trimmed = MakeCall("MAX0", List(WholeNumber(0, e.span), std::move(count)), e.span);
    return out;
  }
  if (!IsCharacter(e, c)) {
    diags_.report(DiagCode::FortranSyntax, e.span, "expected a CHARACTER value here");
  }
  return out;
}

ExprPtr Inliner::CompareCharacters(const Expr& e, Copy& c, FunctionValues& needs, int depth) {
  for (const ExprPtr& a : e.args) {
    if (!IsCharacter(*a, c)) {
      diags_.report(DiagCode::FortranSyntax, a->span, "a CHARACTER value is compared only with a CHARACTER value");
      return MakeNumber(0, e.span);
    }
  }
  ExprPtr ignored;
  std::vector<ExprPtr> a = Characters(*e.args[0], c, needs, depth, &ignored);
  std::vector<ExprPtr> b = Characters(*e.args[1], c, needs, depth, &ignored);
  const SourceSpan at = e.span;
  const std::size_t length = std::max(a.size(), b.size());
  while (a.size() < length) a.push_back(WholeNumber(kBlank, at));
  while (b.size() < length) b.push_back(WholeNumber(kBlank, at));
  if (length == 0) return MakeBinary(e.op, WholeNumber(0, at), WholeNumber(0, at));
  if (e.op == TokenKind::Eq || e.op == TokenKind::Ne) {
    std::vector<ExprPtr> same;
    for (std::size_t p = 0; p < length; ++p) same.push_back(MakeBinary(TokenKind::Eq, std::move(a[p]), std::move(b[p])));
    ExprPtr all = Balanced(TokenKind::And, same, 0, same.size());
    if (e.op == TokenKind::Eq) return all;
    auto n = std::make_unique<Expr>();
    n->kind = ExprKind::Unary;
    n->op = TokenKind::Not;
    n->span = at;
    n->args.push_back(std::move(all));
    return n;
  }
  // The sign of the first difference: per chunk, the signs of the
  // differences weighted by falling powers of two; the chunks' signs then
  // taken in order with FCNSW.
  std::vector<ExprPtr> chunks;
  for (std::size_t from = 0; from < length; from += kCompareChunk) {
    const std::size_t to = std::min(length, from + kCompareChunk);
    std::vector<ExprPtr> terms;
    for (std::size_t p = from; p < to; ++p) {
      ExprPtr difference = MakeBinary(TokenKind::Minus, std::move(a[p]), std::move(b[p]));
      ExprPtr sign = Call("FCNSW", List(std::move(difference), WholeNumber(-1, at), WholeNumber(0, at), WholeNumber(1, at)), at);
      terms.push_back(MakeBinary(TokenKind::Star, std::move(sign), WholeNumber(static_cast<double>(1L << (to - 1 - p)), at)));
    }
    chunks.push_back(Balanced(TokenKind::Plus, terms, 0, terms.size()));
  }
  ExprPtr order = std::move(chunks.back());
  for (std::size_t k = chunks.size() - 1; k-- > 0;) {
    order = Call("FCNSW", List(std::move(chunks[k]), WholeNumber(-1, at), std::move(order), WholeNumber(1, at)), at);
  }
  return MakeBinary(e.op, std::move(order), WholeNumber(0, at));
}

ExprPtr Inliner::CharacterFunction(const Expr& e, Copy& c, FunctionValues& needs, int depth) {
  static const std::set<std::string> kNames = {"LEN", "LEN_TRIM", "ICHAR", "IACHAR", "INDEX"};
  if (e.kind != ExprKind::Call || !kNames.contains(e.name)) return nullptr;
  const std::size_t arity = e.name == "INDEX" ? 2 : 1;
  if (e.args.size() != arity) {
    diags_.report(DiagCode::ArgumentCount, e.span, e.name + " takes " + (arity == 1 ? "one argument" : "two arguments"));
    return WholeNumber(0, e.span);
  }
  for (const ExprPtr& a : e.args) {
    if (!IsCharacter(*a, c)) {
      diags_.report(DiagCode::FortranSyntax, a->span, e.name + " takes CHARACTER arguments");
      return WholeNumber(0, e.span);
    }
  }
  const SourceSpan at = e.span;
  const Expr& first = *e.args[0];
  if (e.name == "LEN" && first.kind == ExprKind::Name && c.sub->arrays.contains(first.name)) {
    return WholeNumber(static_cast<double>(CharLength(c, first.name)), at);  // LEN of a whole array: of an element
  }
  std::vector<ExprPtr> s = Characters(first, c, needs, depth);
  if (e.name == "LEN") return WholeNumber(static_cast<double>(s.size()), at);
  if (e.name == "LEN_TRIM") return LenTrim(s, at);
  if (e.name == "ICHAR" || e.name == "IACHAR") {
    if (s.size() != 1) {
      diags_.report(DiagCode::FortranSyntax, first.span,
                    e.name + " takes one character; this value has " + std::to_string(s.size()));
      return WholeNumber(0, at);
    }
    return std::move(s[0]);
  }
  // INDEX(S, T): the first position p at which T stands in S, or 0: the
  // largest of (|S| + 1 - p) over the positions that match, turned back.
  std::vector<ExprPtr> t = Characters(*e.args[1], c, needs, depth);
  if (t.empty()) return WholeNumber(1, at);
  if (t.size() > s.size()) return WholeNumber(0, at);
  if ((s.size() - t.size() + 1) * t.size() > kMaxIndexWork) {
    diags_.report(DiagCode::FortranUnsupported, at,
                  "INDEX of values this long (" + std::to_string(s.size()) + " and " + std::to_string(t.size()) +
                      " characters) is not supported: it compares more than " + std::to_string(kMaxIndexWork) +
                      " pairs of characters");
    return WholeNumber(0, at);
  }
  const auto big = static_cast<double>(s.size() + 1);
  std::vector<ExprPtr> terms;
  for (std::size_t p = 0; p + t.size() <= s.size(); ++p) {
    std::vector<ExprPtr> differences;
    for (std::size_t q = 0; q < t.size(); ++q) {
      ExprPtr d = MakeBinary(TokenKind::Minus, CloneExpr(*s[p + q]), CloneExpr(*t[q]));
      differences.push_back(MakeCall("ABS", List(std::move(d)), at));
    }
    ExprPtr mismatch = Balanced(TokenKind::Plus, differences, 0, differences.size());
    terms.push_back(Call("FCNSW", List(std::move(mismatch), WholeNumber(0, at), WholeNumber(big - static_cast<double>(p + 1), at),
                                       WholeNumber(0, at)),
                         at));
  }
  ExprPtr best = Largest(std::move(terms), at);
  ExprPtr position = MakeBinary(TokenKind::Minus, WholeNumber(big, at), CloneExpr(*best));
  return Call("FCNSW", List(std::move(best), WholeNumber(0, at), WholeNumber(0, at), std::move(position)), at);
}

ExprPtr Inliner::CopyWriteCall(const Expr& e, Copy& c, FunctionValues& needs, int depth) {
  const auto k = static_cast<std::size_t>(e.args[0]->number);
  std::set<std::size_t> characters;
  if (k < setup_.writes.size()) {
    for (const OutputOp& op : setup_.writes[k].ops) {
      if (op.kind == OutputOp::Kind::Value && op.type == ValueType::Character) characters.insert(op.value);
    }
  }
  std::vector<ExprPtr> args;
  args.push_back(CloneExpr(*e.args[0]));
  args.push_back(nullptr);  // the count, below
  for (std::size_t i = 2; i < e.args.size(); ++i) {
    const Expr& v = *e.args[i];
    if (!characters.contains(i - 2)) {
      args.push_back(CopyExpr(v, c, needs, depth));
      continue;
    }
    ExprPtr trimmed;
    std::vector<ExprPtr> chars = Characters(v, c, needs, depth, &trimmed);
    args.push_back(WholeNumber(static_cast<double>(chars.size()), v.span));
    args.push_back(trimmed ? std::move(trimmed) : WholeNumber(static_cast<double>(chars.size()), v.span));
    for (ExprPtr& ch : chars) args.push_back(std::move(ch));
  }
  const std::size_t values = args.size() - 2;
  if (values > kMaxWriteValues) {
    diags_.report(DiagCode::FortranUnsupported, e.span,
                  "this output list holds " + std::to_string(values) + " values (a CHARACTER value counts 2 + its length); "
                  "intgrl writes at most " + std::to_string(kMaxWriteValues));
  }
  args[1] = WholeNumber(static_cast<double>(values), e.span);
  return MakeCall(e.name, std::move(args), e.span);
}

bool Inliner::CopyCharacterAssignment(const Stmt& s, Copy& c, std::vector<StmtPtr>& out, int depth) {
  if (c.sub == nullptr || s.kind != StmtKind::Assign || s.targets.size() != 1 || !s.value) return false;
  const Target& target = s.targets[0];
  const bool substring = target.name == kSubstringCall && s.index;
  const bool character = substring || c.sub->TypeOf(target.name) == FortranType::Character;
  if (!character) {
    if (!IsCharacter(*s.value, c)) return false;
    diags_.report(DiagCode::FortranSyntax, s.value->span,
                  "a CHARACTER value is assigned to " + target.name + ", which is not CHARACTER");
    return true;
  }
  FunctionValues needs;
  // The target as the expression it names: S, A(I), A(I, J) or ZZSUB(...).
  ExprPtr named;
  if (substring || (s.index && s.index->kind == ExprKind::Call && s.index->name == target.name)) {
    named = CloneExpr(*s.index);
  } else if (s.index) {
    named = MakeCall(target.name, List(CloneExpr(*s.index)), target.span);
  } else {
    named = MakeName(target.name, target.span);
  }
  if (substring) {
    const Expr* base = named->args.empty() ? nullptr : named->args[0].get();
    while (base != nullptr && base->kind == ExprKind::Call && base->name == kSubstringCall) base = base->args[0].get();
    if (base != nullptr) CheckNotData(c, Target{base->name, target.span});
  } else {
    CheckNotData(c, target);
  }
  std::optional<DynamicSubstring> dynamic;
  std::optional<CharRun> run = RunOf(*named, c, needs, depth, &dynamic);
  if (!run && !dynamic) return true;
  if (RefusedCharacterFunction(*s.value, c)) return true;
  if (!IsCharacter(*s.value, c)) {
    diags_.report(DiagCode::FortranSyntax, s.value->span, "CHARACTER " + target.name + " is assigned a value that is not CHARACTER");
    return true;
  }
  ExprPtr ignored;
  std::vector<ExprPtr> value = Characters(*s.value, c, needs, depth, &ignored);
  const SourceSpan at = s.span;
  std::vector<StmtPtr> statements = std::move(needs.statements);
  if (dynamic) {
    AssignDynamic(*dynamic, std::move(value), s, c, statements);
    StmtPtr last = std::move(statements.back());
    statements.pop_back();
    last->label = MoveLabel(s.label, c);
    Place(std::move(statements), std::move(last), out);
    return true;
  }
  bool overlaps = false;
  for (const ExprPtr& ch : value) overlaps = overlaps || Reads(*ch, run->array);
  if (overlaps) {
    std::string temp = c.prefix + "ZZCH" + std::to_string(++char_temps_);
    listing_.storage.push_back(ArrayDecl{temp, static_cast<int>(value.size()), at});
    StoreCodes(temp, value, at, c.call, s.text, statements);
    value = RunCharacters(CharRun{temp, WholeNumber(1, at), static_cast<long>(value.size())}, at);
  }
  for (long p = 0; p < run->length; ++p) {
    ExprPtr ch = static_cast<std::size_t>(p) < value.size() ? std::move(value[static_cast<std::size_t>(p)]) : WholeNumber(kBlank, at);
    StmtPtr a = MakeAssignment(run->array, std::move(ch), at, s.text);
    a->index = FoldInteger(TokenKind::Plus, CloneExpr(*run->first), WholeNumber(static_cast<double>(p), at));
    a->expanded_at = c.call;
    statements.push_back(std::move(a));
  }
  if (statements.empty()) {
    auto none = std::make_unique<Stmt>();
    none->kind = StmtKind::Continue;
    none->span = at;
    none->text = s.text;
    none->expanded_at = c.call;
    statements.push_back(std::move(none));
  }
  StmtPtr last = std::move(statements.back());
  statements.pop_back();
  last->label = MoveLabel(s.label, c);
  Place(std::move(statements), std::move(last), out);
  return true;
}

}  // namespace intgrl::lang::fst
