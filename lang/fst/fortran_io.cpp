// WRITE, PRINT and FORMAT in FORTRAN subprograms (see fortran_io.h).
#include "lang/fst/fortran_io.h"

#include <cctype>

#include "lang/ast_util.h"
#include "lang/fst/fortran_character_syntax.h"
#include "lang/fst/fortran_text.h"
#include "lang/statement_parser.h"
#include "stdlib/functions.h"

namespace intgrl::lang::fst {
namespace {

// Where the parenthesis opened at `open` closes (outside strings), or npos.
std::size_t Closing(const std::string& s, std::size_t open) {
  int depth = 0;
  char quote = 0;
  for (std::size_t i = open; i < s.size(); ++i) {
    char c = s[i];
    if (quote != 0) {
      if (c == quote) quote = 0;
      continue;
    }
    if (c == '\'' || c == '"') quote = c;
    else if (c == '(') ++depth;
    else if (c == ')' && --depth == 0) return i;
  }
  return std::string::npos;
}

// The characters of a quoted string, its doubled quotes made single.
std::string Unquote(const std::string& s) {
  std::string out;
  for (std::size_t i = 1; i + 1 < s.size(); ++i) {
    out += s[i];
    if (s[i] == s.front() && s[i + 1] == s.front()) ++i;
  }
  return out;
}

// The quoted string's inside, with the locations of its characters.
LocatedText Inside(const LocatedText& quoted) {
  LocatedText in = quoted.substr(1, quoted.text.size() - 1);
  in.text = Unquote(quoted.text);  // a doubled quote shifts the later locations by one; close enough
  in.locs.resize(in.text.size(), quoted.loc(0));
  return in;
}

bool IsDigits(const std::string& s) {
  if (s.empty()) return false;
  for (char c : s) {
    if (!std::isdigit(static_cast<unsigned char>(c))) return false;
  }
  return true;
}

ValueType FromFortran(FortranType t) {
  switch (t) {
    case FortranType::Integer: return ValueType::Integer;
    case FortranType::Logical: return ValueType::Logical;
    case FortranType::Character: return ValueType::Character;
    default: return ValueType::Real;
  }
}

// The FORTRAN type of an expression in `sub` (FORTRAN 77 6.1.4: INTEGER
// only when every operand is).
ValueType TypeOf(const Expr& e, const Subprogram& sub) {
  if (IsCharacterExpr(e, sub)) return ValueType::Character;
  switch (e.kind) {
    case ExprKind::Number: return e.is_integer ? ValueType::Integer : ValueType::Real;
    case ExprKind::Logical: return ValueType::Logical;
    case ExprKind::Name: return FromFortran(sub.TypeOf(e.name));
    case ExprKind::Unary: return e.op == TokenKind::Not ? ValueType::Logical : TypeOf(*e.args[0], sub);
    case ExprKind::Binary: {
      switch (e.op) {
        case TokenKind::Plus: case TokenKind::Minus: case TokenKind::Star: case TokenKind::Slash:
        case TokenKind::Power: {
          bool integer = TypeOf(*e.args[0], sub) == ValueType::Integer && TypeOf(*e.args[1], sub) == ValueType::Integer;
          return integer ? ValueType::Integer : ValueType::Real;
        }
        default: return ValueType::Logical;  // relations, .AND., .OR.
      }
    }
    case ExprKind::Call: {
      if (sub.arrays.contains(e.name)) return FromFortran(sub.TypeOf(e.name));
      const stdlib::Intrinsic* f = stdlib::FindIntrinsic(e.name);
      if (f == nullptr) return FromFortran(sub.TypeOf(e.name));  // a FUNCTION: typed by its name
      if (f->result == stdlib::ResultType::Integer) return ValueType::Integer;
      if (f->result == stdlib::ResultType::Real) return ValueType::Real;
      for (const ExprPtr& a : e.args) {
        if (TypeOf(*a, sub) != ValueType::Integer) return ValueType::Real;
      }
      return ValueType::Integer;
    }
  }
  return ValueType::Real;
}

// The expression `item` as the parser reads the right side of `ZZWRIT=item`.
ExprPtr ParseItem(const LocatedText& written, DiagnosticSink& diags) {
  const LocatedText item = RewriteCharacterSyntax(written);
  Card card;
  card.raw.text = std::string(kWriteFlag) + "=";
  card.raw.locs.assign(card.raw.text.size(), item.loc(0));
  card.raw.text += item.text;
  card.raw.locs.insert(card.raw.locs.end(), item.locs.begin(), item.locs.end());
  card.raw.end_loc = item.end_loc;
  std::size_t errors = diags.error_count();
  ParsedStatement ps = ParseStatementCard(card, diags);
  if (ps.kind != ParsedStatement::Kind::Statement || ps.stmt->kind != StmtKind::Assign || ps.stmt->index ||
      diags.error_count() != errors) {
    if (diags.error_count() == errors) {
      diags.report(DiagCode::FortranSyntax, item.span(0, item.text.size()), "expected an expression in the output list");
    }
    return nullptr;
  }
  return std::move(ps.stmt->value);
}

}  // namespace

bool OutputStatements::IsOutputStatement(const std::string& t) {
  if (HasTopLevelEquals(t)) return false;
  if (t.starts_with("WRITE(") || t.starts_with("FORMAT(")) return true;
  return t.starts_with("PRINT") && t.size() > 5 &&
         (t[5] == '*' || t[5] == '\'' || t[5] == '"' || std::isdigit(static_cast<unsigned char>(t[5])));
}

StmtPtr OutputStatements::Read(const Card& card, const LocatedText& text, int label, const Subprogram& sub) {
  if (text.text.starts_with("FORMAT")) {
    Format(card, text, label);
    return nullptr;
  }
  StmtPtr s = text.text.starts_with("WRITE") ? Write(text, sub) : Print(text, sub);
  if (s) s->label = label;
  return s;
}

// label FORMAT (...): the text from the card itself, where blanks are kept.
void OutputStatements::Format(const Card& card, const LocatedText& text, int label) {
  if (label == 0) {
    diags_.report(DiagCode::FortranSyntax, text.span(0, 6), "a FORMAT statement needs a statement number");
    return;
  }
  const LocatedText& raw = card.raw;
  // The raw text is: the label columns, then FORMAT (letters perhaps spaced), then (...).
  std::size_t i = 0;
  int letters = 0;
  while (i < raw.text.size() && letters < 6) {
    if (std::isalpha(static_cast<unsigned char>(raw.text[i]))) ++letters;
    ++i;
  }
  while (i < raw.text.size() && raw.text[i] != '(') ++i;
  LocatedText spec = raw.substr(i);
  while (!spec.text.empty() && (spec.text.back() == ' ' || spec.text.back() == '\t')) {
    spec = spec.substr(0, spec.text.size() - 1);
  }
  if (formats_.contains(label)) {
    diags_.report(DiagCode::FortranSyntax, text.span(0, 6), "statement number " + std::to_string(label) +
                                                                 " is given to two FORMAT statements");
    return;
  }
  formats_[label] = spec;
}

// WRITE (unit, format) list; WRITE (UNIT=u, FMT=f) list
StmtPtr OutputStatements::Write(const LocatedText& text, const Subprogram& sub) {
  const std::string& t = text.text;
  std::size_t close = Closing(t, 5);
  if (close == std::string::npos) {
    diags_.report(DiagCode::FortranSyntax, text.span(5, t.size()), "expected ')' after WRITE's unit and format");
    return nullptr;
  }
  std::vector<LocatedText> control = SplitTopLevel(text.substr(6, close), ",");
  LocatedText unit, format;
  bool have_unit = false, have_format = false;
  for (std::size_t k = 0; k < control.size(); ++k) {
    const LocatedText& c = control[k];
    std::size_t eq = c.text.find('=');
    std::string key = eq == std::string::npos ? "" : c.text.substr(0, eq);
    LocatedText value = eq == std::string::npos ? c : c.substr(eq + 1);
    if (key.empty() && k == 0) key = "UNIT";
    if (key.empty() && k == 1) key = "FMT";
    if (key == "UNIT" && !have_unit) {
      unit = value;
      have_unit = true;
    } else if (key == "FMT" && !have_format) {
      format = value;
      have_format = true;
    } else {
      std::string named = key.empty() ? c.text : key + "=";
      diags_.report(DiagCode::FortranUnsupported, c.span(0, c.text.size()),
                    named + " is not supported in WRITE (intgrl writes WRITE (unit, format) list to the terminal)");
      return nullptr;
    }
  }
  if (!have_unit || unit.text.empty()) {
    diags_.report(DiagCode::FortranSyntax, text.span(0, close + 1), "WRITE needs a unit: WRITE (*,*) or WRITE (6,*)");
    return nullptr;
  }
  if (unit.text != "*" && unit.text != "6") {
    diags_.report(DiagCode::FortranUnsupported, unit.span(0, unit.text.size()),
                  "WRITE to unit " + unit.text +
                      " is not supported: intgrl writes only to the terminal, unit * or 6 (FST's RES.DAT is --res)");
    return nullptr;
  }
  if (!have_format || format.text.empty()) {
    diags_.report(DiagCode::FortranUnsupported, text.span(0, close + 1),
                  "unformatted WRITE is not supported: give a format, WRITE (*,*) or WRITE (*,label)");
    return nullptr;
  }
  LocatedText list = text.substr(close + 1);
  if (!list.text.empty() && list.text[0] == ',') list = list.substr(1);  // WRITE (*,*), X: a common extension
  return Finish(text, format, list, sub);
}

// PRINT format [, list]
StmtPtr OutputStatements::Print(const LocatedText& text, const Subprogram& sub) {
  LocatedText rest = text.substr(5);
  std::vector<LocatedText> parts = SplitTopLevel(rest, ",");
  LocatedText format = parts[0];
  LocatedText list = format.text.size() < rest.text.size() ? rest.substr(format.text.size() + 1) : rest.substr(rest.text.size());
  return Finish(text, format, list, sub);
}

StmtPtr OutputStatements::Finish(const LocatedText& text, const LocatedText& format, const LocatedText& list,
                                 const Subprogram& sub) {
  std::vector<OutputItem> items;
  std::vector<ExprPtr> values;
  if (!ReadList(list, sub, items, values)) return nullptr;
  const std::size_t k = out_.size();
  OutputStatement statement;
  statement.span = text.span(0, text.text.size());
  const std::string& f = format.text;
  const SourceSpan at = format.span(0, f.size());
  if (f == "*") {
    LayOutList(items, statement.ops);
  } else if (IsQuotedString(f)) {
    if (!LayOutFormat(Inside(format), items, statement.ops, diags_)) return nullptr;
  } else if (IsDigits(f) && f.size() <= 5) {
    pending_.push_back(Pending{k, std::stoi(f), at, items});
  } else {
    diags_.report(DiagCode::FortranUnsupported, at,
                  "a format is *, a FORMAT statement's number or a quoted format here, not " + f);
    return nullptr;
  }
  out_.push_back(std::move(statement));
  std::vector<ExprPtr> args;
  const SourceSpan keyword = text.span(0, 5);
  args.push_back(MakeNumber(static_cast<double>(k), keyword));
  args.push_back(MakeNumber(static_cast<double>(values.size()), keyword));
  for (ExprPtr& v : values) args.push_back(std::move(v));
  return MakeAssignment(kWriteFlag, MakeCall(kWriteBlock, std::move(args), keyword), keyword, text.text);
}

bool OutputStatements::ReadList(const LocatedText& list, const Subprogram& sub, std::vector<OutputItem>& items,
                                std::vector<ExprPtr>& values) {
  if (list.text.empty()) return true;
  for (const LocatedText& item : SplitTopLevel(list, ",")) {
    const std::string& s = item.text;
    const SourceSpan at = item.span(0, s.size());
    if (s.empty()) {
      diags_.report(DiagCode::FortranSyntax, at, "an empty item in the output list");
      return false;
    }
    if (IsQuotedString(s)) {
      items.push_back(OutputItem{true, Unquote(s), 0, ValueType::Real, s, at});
      continue;
    }
    if (s.front() == '(' && s.find('=') != std::string::npos) {
      diags_.report(DiagCode::FortranUnsupported, at,
                    "implied DO lists are not supported in an output list; write a DO loop around the WRITE");
      return false;
    }
    if (auto a = sub.arrays.find(s); a != sub.arrays.end()) {
      // A whole array: its elements in storage order (the first subscript fastest).
      std::vector<std::pair<long, long>> bounds;
      long count = 1;
      for (const FortranBound& b : a->second.dims) {
        std::optional<long> lower = b.lower ? sub.ConstantBound(*b.lower) : 1L;
        std::optional<long> upper = sub.ConstantBound(*b.upper);
        if (!lower || !upper || *upper < *lower) {
          diags_.report(DiagCode::FortranUnsupported, at,
                        "the whole array " + s + " has no constant size here; write its elements in a DO loop");
          return false;
        }
        bounds.emplace_back(*lower, *upper);
        count *= *upper - *lower + 1;
        if (count > static_cast<long>(kMaxWriteValues)) break;
      }
      for (long k = 0; k < count && values.size() <= kMaxWriteValues; ++k) {
        std::vector<ExprPtr> index;
        std::string shown;
        long rest = k;
        for (const auto& [lower, upper] : bounds) {
          const long n = upper - lower + 1;
          index.push_back(MakeNumber(static_cast<double>(lower + rest % n), at));
          index.back()->is_integer = true;
          shown += (shown.empty() ? "" : ",") + std::to_string(lower + rest % n);
          rest /= n;
        }
        values.push_back(MakeCall(s, std::move(index), at));
        items.push_back(OutputItem{false, "", values.size() - 1, FromFortran(sub.TypeOf(s)), s + "(" + shown + ")", at});
      }
    } else {
      ExprPtr e = ParseItem(item, diags_);
      if (!e) return false;
      items.push_back(OutputItem{false, "", values.size(), TypeOf(*e, sub), s, at});
      values.push_back(std::move(e));
    }
    if (values.size() > kMaxWriteValues) {
      diags_.report(DiagCode::FortranUnsupported, at,
                    "an output list of more than " + std::to_string(kMaxWriteValues) + " values is not supported");
      return false;
    }
  }
  return true;
}

void OutputStatements::EndSubprogram() {
  for (const Pending& p : pending_) {
    auto f = formats_.find(p.label);
    if (f == formats_.end()) {
      diags_.report(DiagCode::FortranSyntax, p.label_span,
                    "no FORMAT statement has the number " + std::to_string(p.label) + " in this subprogram");
      continue;
    }
    LayOutFormat(f->second, p.items, out_[p.statement].ops, diags_);
  }
  pending_.clear();
  formats_.clear();
}

}  // namespace intgrl::lang::fst
