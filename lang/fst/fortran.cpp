// Fixed-form FORTRAN 77 subprograms (see fortran.h).
#include "lang/fst/fortran.h"

#include <cctype>
#include <cmath>
#include <cstdlib>

#include "lang/ast_util.h"
#include "lang/card_reader.h"
#include "lang/fst/fortran_character_syntax.h"
#include "lang/fst/fortran_io.h"
#include "lang/fst/fortran_text.h"
#include "lang/limits.h"
#include "lang/statement_parser.h"

namespace intgrl::lang::fst {
namespace {

constexpr int kFirstGeneratedLabel = 100000;  // above FORTRAN's 99999

bool IsBlank(char c) { return c == ' ' || c == '\t' || c == '\r'; }

bool IsCommentLine(std::string_view line) {
  if (line.empty()) return true;
  char c = line[0];
  if (c == 'C' || c == 'c' || c == '*' || c == '!') return true;
  for (char ch : line) {
    if (!IsBlank(ch)) return ch == '!';
  }
  return true;
}

bool IsContinuation(std::string_view line) { return line.size() > 5 && !IsBlank(line[5]) && line[5] != '0'; }

void AppendLine(LocatedText& out, std::string_view line, std::size_t from, std::uint32_t file_id, std::uint32_t n) {
  // A `!` outside a string ends the line's text.
  char quote = 0;
  for (std::size_t i = from; i < line.size(); ++i) {
    char c = line[i];
    if (quote == 0 && c == '!') break;
    if (quote != 0 && c == quote) quote = 0;
    else if (quote == 0 && (c == '\'' || c == '"')) quote = c;
    out.text += c == '\t' ? ' ' : c;
    out.locs.push_back(SourceLoc{file_id, n, static_cast<std::uint32_t>(i + 1)});
  }
  out.end_loc = SourceLoc{file_id, n, static_cast<std::uint32_t>(line.size() + 1)};
}

// ENDJOB (a CSMP card, free form): the end of the job.
bool IsEndjob(std::string_view line) {
  std::size_t i = line.find_first_not_of(" \t");
  if (i == std::string_view::npos || line.size() - i < 6) return false;
  std::string word(line.substr(i, 6));
  for (char& c : word) c = static_cast<char>(std::toupper(static_cast<unsigned char>(c)));
  return word == "ENDJOB" && (line.size() - i == 6 || IsBlank(line[i + 6]));
}

// Fixed-form lines to statements: the label columns, then the text. ENDJOB
// ends them.
std::vector<Card> ReadStatements(const SourceFile& file, std::uint32_t first_line) {
  std::vector<Card> out;
  for (std::uint32_t n = first_line; n <= file.line_count(); ++n) {
    std::string_view line = file.line(n);
    if (IsEndjob(line)) break;
    if (IsCommentLine(line)) continue;
    if (IsContinuation(line) && !out.empty()) {
      AppendLine(out.back().raw, line, 6, file.id(), n);
      continue;
    }
    Card c;
    std::string head(line.substr(0, std::min<std::size_t>(5, line.size())));
    for (std::size_t i = 0; i < head.size(); ++i) {
      c.raw.text += head[i] == '\t' ? ' ' : head[i];
      c.raw.locs.push_back(SourceLoc{file.id(), n, static_cast<std::uint32_t>(i + 1)});
    }
    if (line.size() > 5) {
      c.raw.text += ' ';
      c.raw.locs.push_back(SourceLoc{file.id(), n, 6});
      AppendLine(c.raw, line, 6, file.id(), n);
    }
    out.push_back(std::move(c));
  }
  return out;
}

std::optional<double> ToNumber(const std::string& s) {
  if (s.empty()) return std::nullopt;
  std::string t = s;
  for (char& c : t) {
    if (c == 'D') c = 'E';  // 1.D0
  }
  char* end = nullptr;
  double v = std::strtod(t.c_str(), &end);
  if (*end != '\0' || !std::isfinite(v)) return std::nullopt;
  return v;
}

// The first `c` at or after `from` outside quotes, or npos.
std::size_t FindOutsideQuotes(const std::string& s, char c, std::size_t from) {
  char quote = 0;
  for (std::size_t i = from; i < s.size(); ++i) {
    if (quote != 0) {
      if (s[i] == quote) quote = 0;
    } else if (s[i] == '\'' || s[i] == '"') {
      quote = s[i];
    } else if (s[i] == c) {
      return i;
    }
  }
  return std::string::npos;
}

// The codes of string `text` cut or padded with blanks to `length`.
std::vector<double> PaddedCodes(const std::string& quoted, long length) {
  std::vector<double> codes = StringCodes(quoted);
  codes.resize(static_cast<std::size_t>(length), 32.0);
  return codes;
}

// Top-level comma split of a squeezed text; nothing after a last comma.
std::vector<LocatedText> SplitCommas(const LocatedText& t) {
  std::vector<LocatedText> out = SplitTopLevel(t, ",");
  if (out.back().text.empty()) out.pop_back();
  return out;
}

struct TypeWord {
  std::string_view word;
  FortranType type;
};
constexpr TypeWord kTypeWords[] = {{"DOUBLEPRECISION", FortranType::Real}, {"REAL", FortranType::Real},
                                   {"INTEGER", FortranType::Integer}, {"LOGICAL", FortranType::Logical},
                                   {"CHARACTER", FortranType::Character}};

// The type word a declaration starts with, and its length (with *n).
std::optional<FortranType> TypePrefix(const std::string& s, std::size_t& length) {
  for (const TypeWord& w : kTypeWords) {
    if (!s.starts_with(w.word)) continue;
    length = w.word.size();
    if (length < s.size() && s[length] == '*') {
      ++length;
      while (length < s.size() && std::isdigit(static_cast<unsigned char>(s[length]))) ++length;
    }
    return w.type;
  }
  return std::nullopt;
}

class FortranParser {
 public:
  FortranParser(const SourceFile& file, DiagnosticSink& diags, std::vector<OutputStatement>& writes)
      : file_(file), diags_(diags), io_(diags, writes) {}

  std::vector<Subprogram> Run(std::uint32_t first_line) {
    for (const Card& card : ReadStatements(file_, first_line)) OnStatement(card);
    if (current_) {
      diags_.report(DiagCode::FortranSyntax, current_->span, current_->name + " has no END");
      Finish();
    }
    return std::move(out_);
  }

 private:
  Diagnostic& Error(DiagCode code, SourceSpan span, std::string message) {
    return diags_.report(code, span, std::move(message));
  }

  void OnStatement(const Card& card) {
    LocatedText s = card.Squeezed();
    int label = 0;
    std::size_t body = 0;
    while (body < s.text.size() && std::isdigit(static_cast<unsigned char>(s.text[body])) && body < 5) ++body;
    if (body > 0 && body < s.text.size()) label = std::atoi(s.text.substr(0, body).c_str());
    LocatedText text = s.substr(body);
    if (text.text.empty()) return;
    if (!current_) {
      StartSubprogram(text);
      return;
    }
    const std::string& t = text.text;
    if (t == "END" || t == "ENDSUBROUTINE" || t == "ENDFUNCTION") return Finish();
    if (t.starts_with("IMPLICIT")) return Implicit(text);
    std::size_t type_length = 0;
    if (!HasTopLevelEquals(t) && !t.starts_with("FUNCTION")) {
      if (t.starts_with("CHARACTER")) return DeclareCharacter(text.substr(9));
      if (std::optional<FortranType> type = TypePrefix(t, type_length)) {
        return Declare(text.substr(type_length), *type, true);
      }
      if (t.starts_with("DIMENSION")) return Declare(text.substr(9), FortranType::Real, false);
      if (t.starts_with("DATA")) return Data(text.substr(4));
      if (t == "SAVE" || t.starts_with("SAVE")) return;  // every local is kept (fortran.h)
      if (t.starts_with("EXTERNAL") || t.starts_with("INTRINSIC")) return;
    }
    if (t.starts_with("PARAMETER(")) return Parameter(text);
    if (std::size_t close = LogicalIfEnd(t); close != 0) {
      std::string rest = t.substr(close + 1);
      for (std::string_view word : {"STOP", "RETURN", "CALL", "WRITE", "PRINT", "READ"}) {
        if (rest.starts_with(word) && !HasTopLevelEquals(rest)) return SplitLogicalIf(text, close, label);
      }
    }
    Dispatch(card, text, label);
  }

  // Where the condition of `IF (...) statement` ends, or 0.
  static std::size_t LogicalIfEnd(const std::string& t) {
    if (!t.starts_with("IF(")) return 0;
    int depth = 0;
    char quote = 0;
    for (std::size_t i = 2; i < t.size(); ++i) {
      if (quote != 0) {
        if (t[i] == quote) quote = 0;
        continue;
      }
      if (t[i] == '\'' || t[i] == '"') quote = t[i];
      if (t[i] == '(') ++depth;
      if (t[i] == ')' && --depth == 0) return i;
    }
    return 0;
  }

  static Card SqueezedCard(LocatedText text) {
    Card c;
    c.raw = std::move(text);
    return c;
  }

  // IF (c) STOP / RETURN / CALL ...: read as IF (c) THEN, the statement, END IF.
  void SplitLogicalIf(const LocatedText& text, std::size_t close, int label) {
    LocatedText head = text.substr(0, close + 1);
    for (char c : std::string("THEN")) {
      head.text += c;
      head.locs.push_back(text.loc(close));
    }
    if (label != 0) {
      LocatedText numbered;
      for (char c : std::to_string(label)) {
        numbered.text += c;
        numbered.locs.push_back(text.loc(0));
      }
      numbered.text += head.text;
      numbered.locs.insert(numbered.locs.end(), head.locs.begin(), head.locs.end());
      head = numbered;
    }
    Executable(SqueezedCard(head));
    LocatedText body = text.substr(close + 1);
    Dispatch(SqueezedCard(body), body, 0);
    LocatedText end;
    for (char c : std::string("ENDIF")) {
      end.text += c;
      end.locs.push_back(text.loc(close));
    }
    Executable(SqueezedCard(end));
  }

  void Dispatch(const Card& card, const LocatedText& text, int label) {
    const std::string& t = text.text;
    if (t == "RETURN") return Add(Goto(current_->return_label, text.span(0, t.size()), label, "RETURN"));
    if (t.starts_with("STOP") && !HasTopLevelEquals(t)) return Stop(text, label);
    if (t.starts_with("CALL") && !HasTopLevelEquals(t)) return Call(text, label);
    if (t == "ENDDO") return EndDo(text, label);
    if (OutputStatements::IsOutputStatement(t)) {
      if (StmtPtr s = io_.Read(card, text, label, *current_)) Add(std::move(s));
      return;
    }
    for (std::string_view word : {"WRITE", "PRINT", "FORMAT"}) {
      if (t.starts_with(word) && !HasTopLevelEquals(t)) {
        Error(DiagCode::FortranSyntax, text.span(0, word.size()),
              std::string(word) + " is written WRITE (*,*) list, PRINT *, list or label FORMAT (...)");
        return;
      }
    }
    for (std::string_view word : {"READ", "OPEN", "CLOSE", "COMMON",
                                  "EQUIVALENCE", "ENTRY", "INQUIRE", "REWIND", "BACKSPACE", "PAUSE",
                                  "ASSIGN", "BLOCKDATA"}) {
      if (t.starts_with(word) && !HasTopLevelEquals(t)) {
        Error(DiagCode::FortranUnsupported, text.span(0, word.size()),
              std::string(word) + " statements are not supported in FORTRAN subprograms yet");
        return;
      }
    }
    if (t.starts_with("DO") && !HasTopLevelEquals(t.substr(0, 2)) && IsUnlabelledDo(t)) {
      return StartDo(card, text, label);
    }
    if (IsStatementFunction(t)) {
      const std::string name = t.substr(0, t.find('('));
      Error(DiagCode::FortranUnsupported, text.span(0, name.size()),
            name + "(...) = ... before the first executable statement is a statement function, which "
                   "intgrl does not support yet; write " + name + " as a FUNCTION subprogram");
      return;
    }
    Executable(card);
  }

  // NAME(A, B) = expression before any executable statement, NAME not an
  // array or a CHARACTER variable: FORTRAN 77's statement function.
  bool IsStatementFunction(const std::string& t) const {
    if (!current_->body.empty() || !blocks_.empty()) return false;
    const std::size_t open = t.find('(');
    const std::size_t close = t.find(')');
    if (open == 0 || open == std::string::npos || close == std::string::npos || close + 1 >= t.size() ||
        t[close + 1] != '=') {
      return false;
    }
    const std::string name = t.substr(0, open);
    if (!IsFortranName(name) || current_->arrays.contains(name) || current_->char_lengths.contains(name)) {
      return false;
    }
    std::string_view dummies(t.data() + open + 1, close - open - 1);
    for (std::size_t from = 0;;) {
      const std::size_t comma = dummies.find(',', from);
      if (!IsFortranName(dummies.substr(from, comma - from))) return false;
      if (comma == std::string_view::npos) return true;
      from = comma + 1;
    }
  }

  // SUBROUTINE NAME(args) / [type] FUNCTION NAME(args)
  void StartSubprogram(const LocatedText& text) {
    const std::string& t = text.text;
    Subprogram sp;
    std::size_t at = 0;
    std::optional<FortranType> type;  // of a FUNCTION's result, when given before FUNCTION
    ExprPtr char_length;              // of a CHARACTER FUNCTION's result; null: *(*)
    if (t.starts_with("SUBROUTINE")) {
      at = 10;
    } else if (t.starts_with("CHARACTER")) {
      // CHARACTER FUNCTION F, CHARACTER*8 FUNCTION F, CHARACTER*(*) FUNCTION F
      type = FortranType::Character;
      bool ok = true;
      at = 9;
      char_length = MakeNumber(1.0, text.span(0, 9));
      char_length->is_integer = true;
      if (at < t.size() && t[at] == '*') {
        char_length = LengthSpec(text, at + 1, at, ok);
      } else if (at < t.size() && t[at] == '(') {
        std::size_t close = t.find(')', at);
        LocatedText inside = text.substr(at + 1, close == std::string::npos ? t.size() : close);
        if (inside.text.starts_with("LEN=")) inside = inside.substr(4);
        char_length = LengthValue(inside, ok);
        at = close == std::string::npos ? t.size() : close + 1;
      }
      if (!ok) return;
    } else {
      std::size_t type_length = 0;
      type = TypePrefix(t, type_length);
      if (type) at = type_length;
    }
    if (!t.starts_with("SUBROUTINE")) {
      if (t.compare(at, 8, "FUNCTION") != 0) {
        Error(DiagCode::FortranSyntax, text.span(0, t.size()),
              "after STOP come FORTRAN subprograms; this line is neither SUBROUTINE nor FUNCTION");
        return;
      }
      at += 8;
      sp.is_function = true;
    }
    std::size_t open = t.find('(', at);
    std::string name = t.substr(at, open == std::string::npos ? std::string::npos : open - at);
    if (!IsFortranName(name)) {
      Error(DiagCode::FortranSyntax, text.span(at, t.size()), "expected the subprogram's name");
      return;
    }
    sp.name = name;
    sp.span = text.span(at, at + name.size());
    if (sp.is_function && type) sp.declared[name] = *type;  // REAL FUNCTION F(X): the result's type
    if (type == FortranType::Character) sp.char_lengths[name] = std::move(char_length);
    if (open != std::string::npos) {
      if (t.back() != ')') {
        Error(DiagCode::FortranSyntax, text.span(open, t.size()), "expected ')' after the arguments");
        return;
      }
      for (const LocatedText& a : SplitCommas(text.substr(open + 1, t.size() - 1))) {
        if (!IsFortranName(a.text)) {
          Error(DiagCode::FortranSyntax, a.span(0, a.text.size()), "a dummy argument is a name");
          continue;
        }
        sp.dummies.push_back(Target{a.text, a.span(0, a.text.size())});
      }
    }
    for (const Subprogram& other : out_) {
      if (other.name == sp.name) {
        Error(DiagCode::FortranSyntax, sp.span, sp.name + " is defined twice")
            .notes.push_back(DiagNote{other.span, "the first definition"});
      }
    }
    sp.return_label = next_label_++;
    current_ = std::move(sp);
    blocks_.clear();
  }

  void Finish() {
    io_.EndSubprogram();
    CheckAssumedLengths();
    for (OpenBlock& b : blocks_) {
      Error(DiagCode::UnbalancedIf, b.span, b.is_do ? "DO has no matching ENDDO" : "IF (...) THEN has no matching END IF");
    }
    blocks_.clear();
    auto end = std::make_unique<Stmt>();
    end->kind = StmtKind::Continue;
    end->label = current_->return_label;
    end->span = current_->span;
    end->text = "END";
    current_->body.push_back(std::move(end));
    out_.push_back(std::move(*current_));
    current_.reset();
  }

  // CHARACTER*(*) is for dummy arguments and PARAMETERs (which have a
  // length by now); a local needs a constant length.
  void CheckAssumedLengths() {
    for (const auto& [name, at] : assumed_) {
      auto length = current_->char_lengths.find(name);
      bool dummy = false;
      for (const Target& d : current_->dummies) dummy = dummy || d.name == name;
      if (dummy || length == current_->char_lengths.end() || length->second) continue;
      Error(DiagCode::FortranUnsupported, at,
            "CHARACTER*(*) " + name + " is neither a dummy argument nor a PARAMETER; a local CHARACTER variable "
            "needs a constant length");
      length->second = MakeNumber(1.0, at);  // reported here, not again at each copy
      length->second->is_integer = true;
    }
    assumed_.clear();
  }

  // IMPLICIT NONE; IMPLICIT REAL (A-H,O-Z), INTEGER (I-N)
  void Implicit(const LocatedText& text) {
    const std::string& t = text.text;
    if (t == "IMPLICITNONE") {
      current_->implicit_none = true;
      return;
    }
    LocatedText rest = text.substr(8);
    for (const LocatedText& spec : SplitCommas(rest)) {
      std::size_t length = 0;
      std::optional<FortranType> type = TypePrefix(spec.text, length);
      if (type == FortranType::Character) {
        Error(DiagCode::FortranUnsupported, spec.span(0, 9),
              "IMPLICIT CHARACTER is not supported: declare CHARACTER variables with CHARACTER");
        continue;
      }
      if (!type || length >= spec.text.size() || spec.text[length] != '(' || spec.text.back() != ')') {
        Error(DiagCode::FortranSyntax, spec.span(0, spec.text.size()),
              "IMPLICIT is written IMPLICIT NONE or IMPLICIT REAL (A-Z)");
        continue;
      }
      for (const LocatedText& range : SplitCommas(spec.substr(length + 1, spec.text.size() - 1))) {
        const std::string& r = range.text;
        bool ok = (r.size() == 1 && std::isalpha(static_cast<unsigned char>(r[0]))) ||
                  (r.size() == 3 && r[1] == '-' && std::isalpha(static_cast<unsigned char>(r[0])) &&
                   std::isalpha(static_cast<unsigned char>(r[2])) && r[0] <= r[2]);
        if (!ok) {
          Error(DiagCode::FortranSyntax, range.span(0, r.size()), "expected a letter or a range of letters, A-Z");
          continue;
        }
        for (char c = r[0]; c <= r.back(); ++c) current_->implicit[c] = *type;
      }
    }
  }

  // REAL A, B(3), C(N); DIMENSION X(10)
  void Declare(const LocatedText& list, FortranType type, bool typed) {
    for (const LocatedText& item : SplitCommas(list)) {
      std::size_t open = item.text.find('(');
      std::string name = item.text.substr(0, open);
      if (!IsFortranName(name)) {
        Error(DiagCode::FortranSyntax, item.span(0, item.text.size()), "expected a name in the declaration");
        continue;
      }
      if (typed) current_->declared[name] = type;
      if (open == std::string::npos) continue;
      if (item.text.back() != ')') {
        Error(DiagCode::FortranSyntax, item.span(open, item.text.size()), "expected ')' after the bounds");
        continue;
      }
      FortranArray a;
      a.span = item.span(0, name.size());
      std::vector<LocatedText> dims = SplitCommas(item.substr(open + 1, item.text.size() - 1));
      bool ok = true;
      for (std::size_t k = 0; k < dims.size(); ++k) {
        const LocatedText& dim = dims[k];
        std::size_t colon = dim.text.find(':');
        FortranBound b;
        if (colon != std::string::npos) {
          b.lower = Bound(dim.substr(0, colon), false);
          if (!b.lower) ok = false;
        }
        b.upper = Bound(colon == std::string::npos ? dim : dim.substr(colon + 1), k + 1 == dims.size());
        if (!b.upper) ok = false;
        a.dims.push_back(std::move(b));
      }
      if (a.dims.size() > kMaxFortranDimensions) {
        Error(DiagCode::FortranUnsupported, a.span,
              name + " has " + std::to_string(a.dims.size()) + " dimensions; FORTRAN 77 allows at most 7");
        continue;
      }
      if (!ok) continue;
      current_->arrays[name] = std::move(a);
    }
  }

  // CHARACTER*8 A, B*4, C(3)*2; CHARACTER*(*) S; CHARACTER(LEN=8) A;
  // CHARACTER(8) A; CHARACTER*(N) A (N a PARAMETER). `text` follows CHARACTER.
  void DeclareCharacter(const LocatedText& text) {
    LocatedText rest = text;
    bool ok = true;
    ExprPtr length = MakeNumber(1.0, text.span(0, 0));
    length->is_integer = true;
    if (!rest.text.empty() && rest.text[0] == '*') {
      std::size_t end = 0;
      length = LengthSpec(rest, 1, end, ok);
      rest = rest.substr(end);
      if (!rest.text.empty() && rest.text[0] == ',') rest = rest.substr(1);
    } else if (!rest.text.empty() && rest.text[0] == '(') {
      std::size_t close = rest.text.find(')');
      LocatedText inside = rest.substr(1, close == std::string::npos ? rest.text.size() : close);
      if (inside.text.starts_with("LEN=")) inside = inside.substr(4);
      length = LengthValue(inside, ok);
      rest = rest.substr(close == std::string::npos ? rest.text.size() : close + 1);
    }
    if (rest.text.starts_with("::")) rest = rest.substr(2);
    if (!ok) return;
    for (const LocatedText& item : SplitCommas(rest)) {
      ok = true;
      const std::string& t = item.text;
      std::size_t name_end = 0;
      while (name_end < t.size() && (std::isalnum(static_cast<unsigned char>(t[name_end])) || t[name_end] == '_')) ++name_end;
      std::string name = t.substr(0, name_end);
      if (!IsFortranName(name)) {
        Error(DiagCode::FortranSyntax, item.span(0, t.size()), "expected a name in the declaration");
        continue;
      }
      ExprPtr item_length = length ? CloneExpr(*length) : nullptr;
      std::optional<LocatedText> bounds;
      std::size_t at = name_end;
      while (ok && at < t.size()) {
        if (t[at] == '(' && !bounds) {
          std::size_t close = t.find(')', at);
          if (close == std::string::npos) break;
          bounds = item.substr(at, close + 1);
          at = close + 1;
        } else if (t[at] == '*') {
          std::size_t end = 0;
          item_length = LengthSpec(item, at + 1, end, ok);
          at = end;
        } else {
          break;
        }
      }
      if (!ok) continue;
      if (at != t.size()) {
        Error(DiagCode::FortranSyntax, item.span(at, t.size()), "expected NAME, NAME(bounds) or NAME*length");
        continue;
      }
      current_->declared[name] = FortranType::Character;
      if (!item_length) assumed_[name] = item.span(0, name_end);
      current_->char_lengths[name] = std::move(item_length);
      if (bounds) {
        LocatedText array = item.substr(0, name_end);
        array.text += bounds->text;
        array.locs.insert(array.locs.end(), bounds->locs.begin(), bounds->locs.end());
        array.end_loc = bounds->end_loc;
        Declare(array, FortranType::Character, true);
      }
    }
  }

  // The length after a `*` at `at`: digits, or (*), (digits), (NAME); `end`
  // is where it ends. Null: assumed, *(*).
  ExprPtr LengthSpec(const LocatedText& t, std::size_t at, std::size_t& end, bool& ok) {
    if (at < t.text.size() && t.text[at] == '(') {
      std::size_t close = t.text.find(')', at);
      if (close == std::string::npos) {
        Error(DiagCode::FortranSyntax, t.span(at, t.text.size()), "expected ')' after the length");
        ok = false;
        end = t.text.size();
        return nullptr;
      }
      end = close + 1;
      return LengthValue(t.substr(at + 1, close), ok);
    }
    end = at;
    while (end < t.text.size() && std::isdigit(static_cast<unsigned char>(t.text[end]))) ++end;
    return LengthValue(t.substr(at, end), ok);
  }

  ExprPtr LengthValue(const LocatedText& v, bool& ok) {
    const SourceSpan at = v.span(0, v.text.size());
    if (v.text == "*") return nullptr;
    std::optional<double> n = ToNumber(v.text);
    if (n && *n == std::floor(*n) && *n >= 1 && *n <= static_cast<double>(kMaxCharacterLength)) {
      ExprPtr e = MakeNumber(*n, at);
      e->is_integer = true;
      return e;
    }
    if (IsFortranName(v.text)) return MakeName(v.text, at);
    Error(DiagCode::FortranUnsupported, at,
          "a CHARACTER length is a whole number from 1 to " + std::to_string(kMaxCharacterLength) +
              ", a PARAMETER or * here");
    ok = false;
    return nullptr;
  }

  // One bound: a number, or a name (a PARAMETER or a dummy argument); `*`
  // for the upper bound of the last dimension (assumed size).
  ExprPtr Bound(const LocatedText& text, bool may_be_assumed) {
    SourceSpan at = text.span(0, text.text.size());
    std::optional<double> v = ToNumber(text.text);
    if (v && *v == std::floor(*v) && std::fabs(*v) <= static_cast<double>(kMaxArrayElements)) return MakeNumber(*v, at);
    if (IsFortranName(text.text) || (may_be_assumed && text.text == "*")) return MakeName(text.text, at);
    Error(DiagCode::FortranUnsupported, at,
          "an array bound is a whole number, a PARAMETER or a dummy argument (or * for the last upper bound)");
    return nullptr;
  }

  // A value of a DATA list: a number or a quoted string.
  struct DataValue {
    double number = 0.0;
    std::string quoted;  // empty: a number
    SourceSpan span;
  };

  // Values of a DATA list: numbers and strings, with n*v repeats.
  bool DataValues(const LocatedText& list, std::vector<DataValue>& out) {
    for (const LocatedText& v : SplitCommas(list)) {
      std::size_t star = FindOutsideQuotes(v.text, '*', 0);
      double count = 1;
      std::string number = v.text;
      if (star != std::string::npos) {
        std::optional<double> n = ToNumber(v.text.substr(0, star));
        if (!n || *n < 1 || *n != std::floor(*n)) {
          Error(DiagCode::FortranSyntax, v.span(0, star), "a DATA repeat count is a whole number");
          return false;
        }
        count = *n;
        number = v.text.substr(star + 1);
      }
      const SourceSpan at = v.span(0, v.text.size());
      if (IsQuotedString(number)) {
        for (int k = 0; k < count; ++k) out.push_back(DataValue{0.0, number, at});
        continue;
      }
      std::optional<double> x = number == ".TRUE." ? 1.0 : number == ".FALSE." ? 0.0 : ToNumber(number);
      if (!x) {
        Error(DiagCode::FortranUnsupported, at, "a DATA value is a number, .TRUE./.FALSE. or a quoted string");
        return false;
      }
      for (int k = 0; k < count; ++k) out.push_back(DataValue{*x, "", at});
    }
    return true;
  }

  // DATA A /1./, B, C /2., 3./
  void Data(const LocatedText& text) {
    std::size_t i = 0;
    const std::string& t = text.text;
    while (i < t.size()) {
      if (t[i] == ',') ++i;
      std::size_t slash = t.find('/', i);
      std::size_t close = slash == std::string::npos ? std::string::npos : FindOutsideQuotes(t, '/', slash + 1);
      if (close == std::string::npos) {
        Error(DiagCode::FortranSyntax, text.span(i, t.size()), "DATA is written DATA NAME /values/");
        return;
      }
      std::vector<DataValue> values;
      if (!DataValues(text.substr(slash + 1, close), values)) return;
      std::size_t used = 0;
      for (const LocatedText& n : SplitCommas(text.substr(i, slash))) {
        if (!IsFortranName(n.text)) {
          Error(DiagCode::FortranUnsupported, n.span(0, n.text.size()),
                "DATA names whole variables or arrays here, not " + n.text);
          return;
        }
        std::size_t length = 1;
        if (auto a = current_->arrays.find(n.text); a != current_->arrays.end()) {
          std::optional<long> size = current_->ConstantSize(a->second);
          length = size && *size > 0 ? static_cast<std::size_t>(*size) : 0;
        }
        if (length == 0 || used + length > values.size()) {
          Error(DiagCode::FortranSyntax, n.span(0, n.text.size()), "DATA gives too few values for " + n.text);
          return;
        }
        const bool character = current_->TypeOf(n.text) == FortranType::Character;
        std::optional<long> char_length = current_->CharLength(n.text);
        if (character && !char_length) {
          Error(DiagCode::FortranUnsupported, n.span(0, n.text.size()), "DATA for " + n.text + " needs its length to be constant");
          return;
        }
        std::vector<double> codes;
        for (std::size_t k = used; k < used + length; ++k) {
          const DataValue& v = values[k];
          if (character != !v.quoted.empty()) {
            Error(DiagCode::FortranSyntax, v.span,
                  character ? "CHARACTER " + n.text + " takes a quoted string in DATA"
                            : n.text + " is not CHARACTER; its DATA value is a number");
            return;
          }
          if (character) {
            for (double code : PaddedCodes(v.quoted, *char_length)) codes.push_back(code);
          } else {
            codes.push_back(v.number);
          }
        }
        current_->data.push_back(DataInit{n.text, std::move(codes), n.span(0, n.text.size())});
        used += length;
      }
      if (used != values.size()) {
        Error(DiagCode::FortranSyntax, text.span(slash, close + 1), "DATA gives more values than the names hold");
      }
      i = close + 1;
    }
  }

  // PARAMETER (N=3, X=1.5)
  void Parameter(const LocatedText& text) {
    const std::string& t = text.text;
    if (t.back() != ')') {
      Error(DiagCode::FortranSyntax, text.span(0, t.size()), "PARAMETER is written PARAMETER (NAME=value)");
      return;
    }
    for (const LocatedText& item : SplitCommas(text.substr(10, t.size() - 1))) {
      std::size_t eq = item.text.find('=');
      if (eq != std::string::npos && (IsQuotedString(item.text.substr(eq + 1)) ||
                                      current_->TypeOf(item.text.substr(0, eq)) == FortranType::Character)) {
        CharacterParameter(item, eq);
        continue;
      }
      std::optional<double> v = eq == std::string::npos ? std::nullopt : ToNumber(item.text.substr(eq + 1));
      if (!v || !IsFortranName(item.text.substr(0, eq))) {
        Error(DiagCode::FortranUnsupported, item.span(0, item.text.size()),
              "a PARAMETER value is a number here (NAME=3.5)");
        continue;
      }
      current_->data.push_back(DataInit{item.text.substr(0, eq), {*v}, item.span(0, eq)});
    }
  }

  // PARAMETER (NAME='text') of a CHARACTER NAME; CHARACTER*(*) takes the string's length.
  void CharacterParameter(const LocatedText& item, std::size_t eq) {
    const std::string name = item.text.substr(0, eq);
    const std::string value = item.text.substr(eq + 1);
    const SourceSpan at = item.span(0, item.text.size());
    if (current_->TypeOf(name) != FortranType::Character || !IsQuotedString(value)) {
      Error(DiagCode::FortranSyntax, at,
            current_->TypeOf(name) == FortranType::Character
                ? "CHARACTER " + name + " takes a quoted string as its PARAMETER value"
                : "a string PARAMETER is declared CHARACTER first: CHARACTER*(*) " + name);
      return;
    }
    auto length = current_->char_lengths.find(name);
    if (length != current_->char_lengths.end() && !length->second) {
      const auto n = static_cast<double>(StringCodes(value).size());
      if (n < 1) {
        Error(DiagCode::FortranSyntax, at, "CHARACTER*(*) " + name + " is given an empty string");
        return;
      }
      length->second = MakeNumber(n, at);
      length->second->is_integer = true;
    }
    std::optional<long> n = current_->CharLength(name);
    if (!n) {
      Error(DiagCode::FortranUnsupported, at, "PARAMETER " + name + " needs its CHARACTER length to be constant");
      return;
    }
    current_->data.push_back(DataInit{name, PaddedCodes(value, *n), item.span(0, eq)});
  }

  StmtPtr Goto(int target, SourceSpan span, int label, std::string text) {
    auto s = std::make_unique<Stmt>();
    s->kind = StmtKind::Goto;
    s->goto_target = target;
    s->target_span = span;
    s->span = span;
    s->label = label;
    s->text = std::move(text);
    return s;
  }

  // STOP ['message']: the statement ZZSTOP = 1 (lang::kStopFlag), a
  // run-time error reported with the statement's text.
  void Stop(const LocatedText& text, int label) {
    std::string message = text.text.substr(4);
    std::string shown = message.empty() ? "STOP" : "STOP " + message;
    StmtPtr s = MakeAssignment(kStopFlag, MakeNumber(1.0, text.span(0, 4)), text.span(0, text.text.size()), shown);
    s->label = label;
    Add(std::move(s));
  }

  // CALL NAME(args): a Procedure marker the inliner replaces.
  void Call(const LocatedText& text, int label) {
    const std::string& t = text.text;
    std::size_t open = t.find('(');
    std::string name = t.substr(4, open == std::string::npos ? std::string::npos : open - 4);
    auto s = std::make_unique<Stmt>();
    s->kind = StmtKind::Procedure;
    s->block_name = name;
    s->span = text.span(4, 4 + name.size());
    s->label = label;
    s->text = t;
    if (open != std::string::npos && t.back() == ')') {
      for (const LocatedText& a : SplitCommas(text.substr(open + 1, t.size() - 1))) {
        if (!IsFortranName(a.text) && !IsQuotedString(a.text)) {
          Error(DiagCode::FortranUnsupported, a.span(0, a.text.size()),
                "intgrl passes only variable and array names and quoted strings to subroutines, not " + a.text);
          return;
        }
        s->inputs.push_back(Target{a.text, a.span(0, a.text.size())});
      }
    }
    Add(std::move(s));
  }

  static bool IsUnlabelledDo(const std::string& t) {
    // DOI=1,N (no statement number after DO)
    return t.size() > 2 && std::isalpha(static_cast<unsigned char>(t[2])) && t.find('=') != std::string::npos &&
           t.find(',') != std::string::npos;
  }

  // DO I=1,N ... ENDDO: a generated statement number closes the loop.
  void StartDo(const Card& card, const LocatedText& text, int label) {
    int target = next_label_++;
    LocatedText numbered;
    std::string prefix = (label ? std::to_string(label) : "") + "DO" + std::to_string(target);
    for (char c : prefix) {
      numbered.text += c;
      numbered.locs.push_back(text.loc(0));
    }
    LocatedText rest = text.substr(2);
    numbered.text += rest.text;
    numbered.locs.insert(numbered.locs.end(), rest.locs.begin(), rest.locs.end());
    numbered.end_loc = text.end_loc;
    Card c;
    c.raw = numbered;
    Executable(c);
    blocks_.push_back(OpenBlock{true, text.span(0, 2), {}, target});
    (void)card;
  }

  void EndDo(const LocatedText& text, int label) {
    if (blocks_.empty() || !blocks_.back().is_do) {
      Error(DiagCode::UnbalancedIf, text.span(0, text.text.size()), "ENDDO without a DO");
      return;
    }
    int target = blocks_.back().do_label;
    blocks_.pop_back();
    auto s = std::make_unique<Stmt>();
    s->kind = StmtKind::Continue;
    s->label = target;
    s->span = text.span(0, text.text.size());
    s->text = "ENDDO";
    if (label) {
      auto l = std::make_unique<Stmt>();
      l->kind = StmtKind::Continue;
      l->label = label;
      l->span = s->span;
      l->text = "CONTINUE";
      Add(std::move(l));
    }
    Add(std::move(s));
  }

  // The card with its CHARACTER syntax rewritten (fortran_character_syntax.h).
  static Card WithCharacterSyntax(const Card& card) {
    LocatedText s = card.Squeezed();
    std::size_t body = 0;
    while (body < s.text.size() && body < 5 && std::isdigit(static_cast<unsigned char>(s.text[body]))) ++body;
    LocatedText statement = s.substr(body);
    LocatedText rewritten = RewriteCharacterSyntax(statement);
    if (rewritten.text == statement.text) return card;
    LocatedText out = s.substr(0, body);
    out.text += rewritten.text;
    out.locs.insert(out.locs.end(), rewritten.locs.begin(), rewritten.locs.end());
    out.end_loc = s.end_loc;
    return SqueezedCard(std::move(out));
  }

  void Executable(const Card& card) {
    ParsedStatement ps = ParseStatementCard(WithCharacterSyntax(card), diags_);
    if (ps.stmt) ps.stmt->text = card.Squeezed().text;  // as written, for messages
    switch (ps.kind) {
      case ParsedStatement::Kind::Statement: Add(std::move(ps.stmt)); break;
      case ParsedStatement::Kind::IfThen: {
        auto s = std::make_unique<Stmt>();
        s->kind = StmtKind::BlockIf;
        s->span = ps.span;
        s->label = ps.label;
        s->text = card.Squeezed().text;
        s->branches.push_back(IfBranch{std::move(ps.condition), ps.span, {}});
        blocks_.push_back(OpenBlock{false, ps.span, std::move(s), 0});
        break;
      }
      case ParsedStatement::Kind::ElseIf:
      case ParsedStatement::Kind::Else:
        if (blocks_.empty() || blocks_.back().is_do) {
          Error(DiagCode::UnbalancedIf, ps.span, "ELSE without a matching IF (...) THEN");
          break;
        }
        blocks_.back().stmt->branches.push_back(IfBranch{std::move(ps.condition), ps.span, {}});
        break;
      case ParsedStatement::Kind::EndIf: {
        if (blocks_.empty() || blocks_.back().is_do) {
          Error(DiagCode::UnbalancedIf, ps.span, "END IF without a matching IF (...) THEN");
          break;
        }
        StmtPtr s = std::move(blocks_.back().stmt);
        blocks_.pop_back();
        Add(std::move(s));
        break;
      }
      case ParsedStatement::Kind::Invalid: break;
    }
  }

  void Add(StmtPtr s) {
    for (auto it = blocks_.rbegin(); it != blocks_.rend(); ++it) {
      if (!it->is_do) {
        it->stmt->branches.back().body.push_back(std::move(s));
        return;
      }
    }
    current_->body.push_back(std::move(s));
  }

  struct OpenBlock {
    bool is_do = false;
    SourceSpan span;
    StmtPtr stmt;  // the block IF
    int do_label = 0;
  };

  const SourceFile& file_;
  DiagnosticSink& diags_;
  OutputStatements io_;
  std::vector<Subprogram> out_;
  std::optional<Subprogram> current_;
  std::vector<OpenBlock> blocks_;
  std::map<std::string, SourceSpan> assumed_;  // this subprogram's CHARACTER*(*) names, where declared
  int next_label_ = kFirstGeneratedLabel;
};

}  // namespace

FortranType Subprogram::TypeOf(const std::string& name) const {
  if (auto d = declared.find(name); d != declared.end()) return d->second;
  if (auto i = implicit.find(name[0]); i != implicit.end()) return i->second;
  return name[0] >= 'I' && name[0] <= 'N' ? FortranType::Integer : FortranType::Real;
}

std::optional<long> Subprogram::CharLength(const std::string& name) const {
  auto it = char_lengths.find(name);
  if (it == char_lengths.end()) return 1;
  if (!it->second) return std::nullopt;
  return ConstantBound(*it->second);
}

std::optional<long> Subprogram::ConstantBound(const Expr& bound) const {
  if (bound.kind == ExprKind::Number) return static_cast<long>(bound.number);
  for (const DataInit& d : data) {
    if (d.name == bound.name && d.values.size() == 1 && d.values[0] == std::floor(d.values[0]) && !arrays.contains(d.name) &&
        !char_lengths.contains(d.name)) {
      return static_cast<long>(d.values[0]);
    }
  }
  return std::nullopt;
}

std::optional<long> Subprogram::ConstantSize(const FortranArray& array) const {
  long size = 1;
  for (const FortranBound& b : array.dims) {
    std::optional<long> lower = b.lower ? ConstantBound(*b.lower) : 1L;
    std::optional<long> upper = ConstantBound(*b.upper);
    if (!lower || !upper || *upper < *lower) return std::nullopt;
    size *= *upper - *lower + 1;
    if (size > static_cast<long>(kMaxArrayElements)) return size;  // too large; no overflow past here
  }
  return size;
}

std::vector<Subprogram> ParseFortran(const SourceFile& file, std::uint32_t first_line, DiagnosticSink& diags,
                                     std::vector<OutputStatement>& writes) {
  return FortranParser(file, diags, writes).Run(first_line);
}

}  // namespace intgrl::lang::fst
