// CHARACTER syntax rewritten into calls the statement parser reads
// (fortran_character_syntax.h).
#include "lang/fst/fortran_character_syntax.h"

#include <algorithm>
#include <cctype>

#include "lang/limits.h"

namespace intgrl::lang::fst {
namespace {

bool IsNameChar(char c) { return std::isalnum(static_cast<unsigned char>(c)) || c == '_'; }

void Append(LocatedText& out, std::string_view s, SourceLoc loc) {
  out.text += s;
  out.locs.insert(out.locs.end(), s.size(), loc);
}

void AppendText(LocatedText& out, const LocatedText& t, std::size_t begin = 0, std::size_t end = std::string::npos) {
  end = std::min(end, t.text.size());
  for (std::size_t i = begin; i < end; ++i) {
    out.text += t.text[i];
    out.locs.push_back(t.locs[i]);
  }
}

// Where the string that opens at `open` closes (its last quote), or npos.
std::size_t StringEnd(const std::string& s, std::size_t open) {
  const char quote = s[open];
  for (std::size_t i = open + 1; i < s.size(); ++i) {
    if (s[i] != quote) continue;
    if (i + 1 < s.size() && s[i + 1] == quote) {
      ++i;
      continue;
    }
    return i;
  }
  return std::string::npos;
}

// Every quoted string as ZZSTR(n, c1, ..., cn).
LocatedText RewriteStrings(const LocatedText& t) {
  LocatedText out;
  for (std::size_t i = 0; i < t.text.size(); ++i) {
    const char c = t.text[i];
    std::size_t end = c == '\'' || c == '"' ? StringEnd(t.text, i) : std::string::npos;
    if (end == std::string::npos) {
      out.text += c;
      out.locs.push_back(t.locs[i]);
      continue;
    }
    std::vector<double> codes = StringCodes(std::string_view(t.text).substr(i, end - i + 1));
    std::string call = std::string(kStringCall) + "(" + std::to_string(codes.size());
    for (double code : codes) call += "," + std::to_string(static_cast<int>(code));
    Append(out, call + ")", t.locs[i]);
    i = end;
  }
  out.end_loc = t.end_loc;
  return out;
}

// FORTRAN 90's ==, /=, <, <=, >, >= as .EQ., .NE., .LT., .LE., .GT., .GE.
// (no strings are left).
LocatedText RewriteRelations(const LocatedText& t) {
  LocatedText out;
  for (std::size_t i = 0; i < t.text.size(); ++i) {
    const char c = t.text[i];
    const char next = i + 1 < t.text.size() ? t.text[i + 1] : '\0';
    const char* word = nullptr;
    if (c == '=' && next == '=') word = ".EQ.";
    else if (c == '/' && next == '=') word = ".NE.";
    else if (c == '<' && next == '=') word = ".LE.";
    else if (c == '>' && next == '=') word = ".GE.";
    if (word != nullptr) {
      Append(out, word, t.locs[i]);
      ++i;
      continue;
    }
    if (c == '<' || c == '>') {
      Append(out, c == '<' ? ".LT." : ".GT.", t.locs[i]);
      continue;
    }
    out.text += c;
    out.locs.push_back(t.locs[i]);
  }
  out.end_loc = t.end_loc;
  return out;
}

// Where the parenthesis at `open` closes, or npos (no strings are left).
std::size_t Closing(const std::string& s, std::size_t open) {
  int depth = 0;
  for (std::size_t i = open; i < s.size(); ++i) {
    if (s[i] == '(') ++depth;
    if (s[i] == ')' && --depth == 0) return i;
  }
  return std::string::npos;
}

// Where the parenthesis that closes at `close` opens, or npos.
std::size_t Opening(const std::string& s, std::size_t close) {
  int depth = 0;
  for (std::size_t i = close + 1; i-- > 0;) {
    if (s[i] == ')') ++depth;
    if (s[i] == '(' && --depth == 0) return i;
  }
  return std::string::npos;
}

std::size_t TopLevel(const std::string& s, std::string_view what) {
  int depth = 0;
  for (std::size_t i = 0; i + what.size() <= s.size(); ++i) {
    if (s[i] == '(') ++depth;
    if (s[i] == ')') --depth;
    if (depth == 0 && s.compare(i, what.size(), what) == 0) return i;
  }
  return std::string::npos;
}

// Where the primary (a name, a number, NAME(...), (...)) that ends just
// before `end` begins.
std::size_t PrimaryStart(const std::string& s, std::size_t end) {
  std::size_t i = end;
  if (i > 0 && s[i - 1] == ')') {
    std::size_t open = Opening(s, i - 1);
    if (open == std::string::npos) return end;
    i = open;
  }
  while (i > 0 && IsNameChar(s[i - 1])) --i;
  return i;
}

// Where the primary that starts at `begin` ends.
std::size_t PrimaryEnd(const std::string& s, std::size_t begin) {
  std::size_t i = begin;
  while (i < s.size() && IsNameChar(s[i])) ++i;
  if (i < s.size() && s[i] == '(') {
    std::size_t close = Closing(s, i);
    return close == std::string::npos ? s.size() : close + 1;
  }
  return i;
}

// A // B // C at the top level of `t` as ZZCAT(A,B,C).
LocatedText RewriteConcatenations(const LocatedText& t) {
  std::size_t at = TopLevel(t.text, "//");
  if (at == std::string::npos) return t;
  std::size_t begin = PrimaryStart(t.text, at);
  LocatedText out;
  AppendText(out, t, 0, begin);
  Append(out, std::string(kConcatCall) + "(", t.loc(at));
  AppendText(out, t, begin, at);
  std::size_t end = at;
  while (end + 1 < t.text.size() && t.text.compare(end, 2, "//") == 0) {
    Append(out, ",", t.loc(end));
    std::size_t next = PrimaryEnd(t.text, end + 2);
    AppendText(out, t, end + 2, next);
    end = next;
  }
  Append(out, ")", t.loc(at));
  LocatedText rest = t.substr(end);
  LocatedText tail = RewriteConcatenations(rest);
  AppendText(out, tail);
  out.end_loc = t.end_loc;
  return out;
}

// One level of `t` (no strings left): each parenthesized group rewritten
// within, a group with a `:` at its top a substring of the primary before
// it; then the concatenations of this level.
LocatedText RewriteLevel(const LocatedText& t) {
  LocatedText out;
  for (std::size_t i = 0; i < t.text.size(); ++i) {
    if (t.text[i] != '(') {
      out.text += t.text[i];
      out.locs.push_back(t.locs[i]);
      continue;
    }
    std::size_t close = Closing(t.text, i);
    if (close == std::string::npos) {
      AppendText(out, t, i);
      break;
    }
    LocatedText inner = RewriteLevel(t.substr(i + 1, close));
    std::size_t colon = TopLevel(inner.text, ":");
    std::size_t base = PrimaryStart(out.text, out.text.size());
    if (colon == std::string::npos || base == out.text.size()) {
      Append(out, "(", t.loc(i));
      AppendText(out, inner);
      Append(out, ")", t.loc(close));
    } else {
      LocatedText primary = out.substr(base);
      out = out.substr(0, base);
      Append(out, std::string(kSubstringCall) + "(", t.loc(i));
      AppendText(out, primary);
      Append(out, ",", t.loc(i));
      if (colon == 0) Append(out, "1", t.loc(i));
      AppendText(out, inner, 0, colon);
      Append(out, ",", inner.loc(colon));
      if (colon + 1 == inner.text.size()) Append(out, kSubstringEnd, inner.loc(colon));
      AppendText(out, inner, colon + 1);
      Append(out, ")", t.loc(close));
    }
    i = close;
  }
  out.end_loc = t.end_loc;
  return RewriteConcatenations(out);
}

}  // namespace

std::vector<double> StringCodes(std::string_view quoted) {
  std::vector<double> out;
  for (std::size_t i = 1; i + 1 < quoted.size(); ++i) {
    out.push_back(static_cast<double>(static_cast<unsigned char>(quoted[i])));
    if (quoted[i] == quoted.front() && quoted[i + 1] == quoted.front()) ++i;
  }
  return out;
}

LocatedText RewriteCharacterSyntax(const LocatedText& t) {
  if (t.text.find_first_of("'\":<>") == std::string::npos && t.text.find("//") == std::string::npos &&
      t.text.find("==") == std::string::npos && t.text.find("/=") == std::string::npos) {
    return t;
  }
  // Parentheses nested deeper than an expression may be are left to the
  // parser to report (the rewrite recurses once per level).
  int depth = 0, deepest = 0;
  for (char c : t.text) {
    if (c == '(') deepest = std::max(deepest, ++depth);
    if (c == ')') --depth;
  }
  if (deepest > kMaxExpressionDepth) return t;
  return RewriteLevel(RewriteRelations(RewriteStrings(t)));
}

bool IsCharacterExpr(const Expr& e, const Subprogram& sub) {
  if (e.kind == ExprKind::Name) return sub.TypeOf(e.name) == FortranType::Character;
  if (e.kind != ExprKind::Call) return false;
  for (const char* name : {kStringCall, kSubstringCall, kConcatCall, "CHAR", "ACHAR", "TRIM"}) {
    if (e.name == name) return true;
  }
  // An element of a CHARACTER array, or a reference to a FUNCTION the
  // subprogram declares CHARACTER (substrings are ZZSUB by now).
  return sub.TypeOf(e.name) == FortranType::Character && sub.declared.contains(e.name);
}

}  // namespace intgrl::lang::fst
