// Rewriting FST's model cards into CSMP cards (see fst_cards.h).
#include "lang/fst/fst_cards.h"

#include <cctype>
#include <cmath>
#include <cstdlib>

#include "lang/fst/fortran_text.h"

namespace intgrl::lang::fst {
namespace {

bool IsBlank(char c) { return c == ' ' || c == '\t' || c == '\r'; }

std::string Upper(std::string_view s) {
  std::string out(s);
  for (char& c : out) c = static_cast<char>(std::toupper(static_cast<unsigned char>(c)));
  return out;
}

void AppendText(LocatedText& out, const LocatedText& in) {
  out.text += in.text;
  out.locs.insert(out.locs.end(), in.locs.begin(), in.locs.end());
  out.end_loc = in.end_loc;
}

void AppendLiteral(LocatedText& out, std::string_view s, SourceLoc loc) {
  for (char c : s) {
    out.text += c;
    out.locs.push_back(loc);
  }
  out.end_loc = loc;
}

LocatedText Trim(const LocatedText& t) {
  std::size_t b = 0, e = t.text.size();
  while (b < e && IsBlank(t.text[b])) ++b;
  while (e > b && IsBlank(t.text[e - 1])) --e;
  return t.substr(b, e);
}

// `text` with each run of blanks one space: a condition as a message quotes
// it, without the card's alignment (FINISH DVS       > 2.).
std::string OneSpaced(const std::string& text) {
  std::string out;
  for (char ch : text) {
    if (IsBlank(ch) && (out.empty() || out.back() == ' ')) continue;
    out += IsBlank(ch) ? ' ' : ch;
  }
  if (!out.empty() && out.back() == ' ') out.pop_back();
  return out;
}

Card MakeCard(LocatedText raw) {
  Card card;
  card.raw = std::move(raw);
  std::size_t i = 0;
  while (i < card.raw.text.size() && IsBlank(card.raw.text[i])) ++i;
  std::size_t begin = i;
  while (i < card.raw.text.size() && std::isalnum(static_cast<unsigned char>(card.raw.text[i]))) ++i;
  card.first_word = Upper(std::string_view(card.raw.text).substr(begin, i - begin));
  card.after_first_word = i;
  return card;
}

// Where the keyword ends in the card's raw text (underscores included).
std::size_t AfterKeyword(const Card& card) {
  const std::string& t = card.raw.text;
  std::size_t i = 0;
  while (i < t.size() && IsBlank(t[i])) ++i;
  while (i < t.size() && (std::isalnum(static_cast<unsigned char>(t[i])) || t[i] == '_')) ++i;
  return i;
}

std::optional<double> ToNumber(const std::string& s) {
  if (s.empty()) return std::nullopt;
  char* end = nullptr;
  double v = std::strtod(s.c_str(), &end);
  if (*end != '\0' || !std::isfinite(v)) return std::nullopt;
  return v;
}

// NAME = value: the upper-cased name and the squeezed value text.
struct Assignment {
  LocatedText name;   // squeezed; may carry a subscript "X(1:N)"
  LocatedText value;  // squeezed
  SourceSpan span;
};

std::optional<Assignment> SplitAssignment(const LocatedText& item, DiagnosticSink& diags, const char* card) {
  LocatedText s = Squeeze(item);
  std::size_t eq = s.text.find('=');
  if (eq == std::string::npos || eq == 0) {
    diags.report(DiagCode::Syntax, s.span(0, s.text.size()),
                 std::string("expected NAME = value on the ") + card + " card");
    return std::nullopt;
  }
  return Assignment{s.substr(0, eq), s.substr(eq + 1), s.span(0, eq)};
}

// A quoted string's contents; blanks that open a continuation line inside
// it are not part of it (FST's `...` continues the string).
std::optional<std::string> StringValue(const LocatedText& value) {
  if (value.text.size() < 2 || value.text.front() != '\'' || value.text.back() != '\'') return std::nullopt;
  std::string out;
  std::uint32_t line = value.locs.front().line;
  bool line_start = false;
  for (std::size_t i = 1; i + 1 < value.text.size(); ++i) {
    if (value.locs[i].line != line) {
      line = value.locs[i].line;
      line_start = true;
    }
    if (line_start && IsBlank(value.text[i])) continue;
    line_start = false;
    out += value.text[i];
    // A quote inside the string is written twice, as in FORTRAN: 'O''BRIEN'.
    if (value.text[i] == '\'' && i + 2 < value.text.size() && value.text[i + 1] == '\'') ++i;
  }
  return out;
}

class Rewriter {
 public:
  Rewriter(FstSetup& setup, DiagnosticSink& diags) : setup_(setup), diags_(diags) {}

  RewrittenCards Run(const std::vector<Card>& cards) {
    for (const Card& c : cards) {
      if (FstKeyword(c) == "DEFINE_CALL") DefineInterface(c, "DEFINE_CALL", setup_.calls);
      if (FstKeyword(c) == "DEFINE_FUNCTION") DefineInterface(c, "DEFINE_FUNCTION", setup_.functions);
      if (FstKeyword(c) == "ARRAY_SIZE") ArraySize(c);
    }
    for (const Card& c : cards) {
      std::string key = FstKeyword(c);
      if (key == "STOP") {
        // STOP closes the last rerun block as END would (RC-P ends so).
        if (!out_.cards.empty() && FstKeyword(out_.cards.back()) != "END") {
          LocatedText end;
          AppendLiteral(end, "END", c.raw.loc(AfterKeyword(c) - 4));
          out_.cards.push_back(MakeCard(std::move(end)));
        }
        out_.stop_line = c.raw.loc(0).line;
        out_.cards.push_back(c);
        break;
      }
      OnCard(key, c);
    }
    return std::move(out_);
  }

 private:
  LocatedText Rest(const Card& c) { return c.raw.substr(AfterKeyword(c)); }

  SourceSpan KeywordSpan(const Card& c) {
    std::size_t end = AfterKeyword(c);
    std::size_t begin = 0;
    while (begin < end && IsBlank(c.raw.text[begin])) ++begin;
    return c.raw.span(begin, end);
  }

  void OnCard(const std::string& key, const Card& c) {
    if (key == "DEFINE_CALL" || key == "DEFINE_FUNCTION" || key == "ARRAY_SIZE") return;  // read first
    if (key == "TRANSLATION_GENERAL") return Translation(c);
    if (key == "TRANSLATION_FSE") {
      diags_.report(DiagCode::FortranUnsupported, KeywordSpan(c),
                    "TRANSLATION_FSE makes an FSE-framework program; intgrl runs TRANSLATION_GENERAL "
                    "models only");
      return;
    }
    if (key == "WEATHER") return Weather(c);
    if (key == "ARRAY") return Array(c);
    if (key == "TIMER") return Timer(c);
    if (key == "PARAM" || key == "PARAMETER" || key == "INCON" || key == "CONST" || key == "CONSTANT") {
      return Data(c);
    }
    if (key == "CALL") return Call(c);
    if (key == "FINISH") return Finish(c);
    out_.cards.push_back(c);
  }

  // DEFINE_CALL NAME(INPUT, OUTPUT, ...), DEFINE_FUNCTION NAME(INPUT, ...)
  void DefineInterface(const Card& c, const std::string& card, std::vector<CallDef>& defs) {
    LocatedText s = Squeeze(Rest(c));
    std::size_t open = s.text.find('(');
    if (open == std::string::npos || open == 0 || s.text.back() != ')') {
      diags_.report(DiagCode::Syntax, s.span(0, s.text.size()), card + " is written " + card + " NAME(INPUT, ...)");
      return;
    }
    CallDef def;
    def.name = s.text.substr(0, open);
    def.span = s.span(0, open);
    for (const LocatedText& k : SplitTopLevel(s.substr(open + 1, s.text.size() - 1), ",")) {
      static const std::pair<const char*, ArgKind> kKinds[] = {
          {"INPUT", ArgKind::Input}, {"OUTPUT", ArgKind::Output}, {"INPUT_ARRAY", ArgKind::InputArray},
          {"INTEGER_INPUT", ArgKind::IntegerInput}, {"STRING", ArgKind::String}};
      bool found = false;
      for (const auto& [word, kind] : kKinds) {
        if (k.text == word) {
          def.kinds.push_back(kind);
          found = true;
        }
      }
      if (!found) {
        diags_.report(DiagCode::BadDataValue, k.span(0, k.text.size()),
                      "'" + k.text + "' is not an argument kind; " + card + " knows INPUT, OUTPUT, "
                      "INPUT_ARRAY, INTEGER_INPUT and STRING");
      }
    }
    for (const CallDef& other : defs) {
      if (other.name == def.name) {
        diags_.report(DiagCode::FstCall, def.span, card + " " + def.name + " is given twice");
        return;
      }
    }
    defs.push_back(std::move(def));
  }

  // TRANSLATION_GENERAL DRIVER='EUDRIV' [; DELMAX=..; EPS=..; TRACE=..]
  void Translation(const Card& c) {
    for (const LocatedText& item : SplitTopLevel(Rest(c), ";,")) {
      if (Trim(item).text.empty()) continue;
      std::optional<Assignment> a = SplitAssignment(item, diags_, "TRANSLATION_GENERAL");
      if (!a) continue;
      if (a->name.text == "DRIVER") {
        std::optional<std::string> v = StringValue(a->value);
        std::string d = v ? Upper(*v) : "";
        if (d != "EUDRIV" && d != "RKDRIV") {
          diags_.report(DiagCode::UnknownMethod, a->value.span(0, a->value.text.size()),
                        "DRIVER is 'EUDRIV' (Euler) or 'RKDRIV' (Runge-Kutta), not " + a->value.text);
          continue;
        }
        setup_.driver = d;
        setup_.driver_at = a->value.span(0, a->value.text.size());
      } else if (a->name.text == "DELMAX" || a->name.text == "EPS") {
        std::optional<double> v = ToNumber(a->value.text);
        if (!v || *v <= 0) {
          diags_.report(DiagCode::BadDataValue, a->value.span(0, a->value.text.size()),
                        a->name.text + " must be a positive number");
          continue;
        }
        (a->name.text == "EPS" ? setup_.eps : setup_.delmax) = *v;
      } else if (a->name.text != "TRACE") {
        diags_.report(DiagCode::BadDataValue, a->span,
                      "TRANSLATION_GENERAL knows DRIVER, DELMAX, EPS and TRACE, not " + a->name.text);
      }
    }
  }

  void Weather(const Card& c) {
    WeatherSpec& w = setup_.weather;
    if (!w.present) w.span = KeywordSpan(c);
    w.present = true;
    for (const LocatedText& item : SplitTopLevel(Rest(c), ";,")) {
      if (Trim(item).text.empty()) continue;
      std::optional<Assignment> a = SplitAssignment(item, diags_, "WEATHER");
      if (!a) continue;
      SourceSpan at = a->value.span(0, a->value.text.size());
      const std::string& n = a->name.text;
      if (n == "WTRDIR" || n == "CNTR") {
        std::optional<std::string> v = StringValue(a->value);
        if (!v) {
          diags_.report(DiagCode::BadDataValue, at, n + " is a quoted string, as in " + n + "='NLD'");
          continue;
        }
        (n == "WTRDIR" ? w.wtrdir : w.cntr) = *v;
        (n == "WTRDIR" ? w.wtrdir_at : w.cntr_at) = at;
      } else if (n == "ISTN" || n == "IYEAR") {
        std::optional<double> v = ToNumber(a->value.text);
        if (!v || *v != std::floor(*v) || *v < 0) {
          diags_.report(DiagCode::BadDataValue, at, n + " is a whole number");
          continue;
        }
        (n == "ISTN" ? w.istn : w.iyear) = static_cast<int>(*v);
        (n == "ISTN" ? w.istn_at : w.iyear_at) = at;
      } else {
        diags_.report(DiagCode::BadDataValue, a->span, "WEATHER knows WTRDIR, CNTR, ISTN and IYEAR, not " + n);
      }
    }
  }

  // ARRAY_SIZE N=10, M=3
  void ArraySize(const Card& c) {
    for (const LocatedText& item : SplitTopLevel(Rest(c), ";,")) {
      if (Trim(item).text.empty()) continue;
      std::optional<Assignment> a = SplitAssignment(item, diags_, "ARRAY_SIZE");
      if (!a) continue;
      std::optional<double> v = ToNumber(a->value.text);
      if (!v || *v != std::floor(*v) || *v < 1) {
        diags_.report(DiagCode::BadDataValue, a->value.span(0, a->value.text.size()),
                      "an ARRAY_SIZE is a whole number of at least 1");
        continue;
      }
      DataItem d;
      d.name = a->name.text;
      d.span = a->span;
      d.values = {*v};
      out_.array_sizes.push_back(d);
    }
  }

  std::optional<long> SizeValue(const LocatedText& t) {
    if (std::optional<double> v = ToNumber(t.text)) {
      if (*v == std::floor(*v)) return static_cast<long>(*v);
    }
    for (const DataItem& d : out_.array_sizes) {
      if (d.name == t.text) return static_cast<long>(d.values[0]);
    }
    diags_.report(DiagCode::BadStorage, t.span(0, t.text.size()),
                  "'" + t.text + "' is neither a whole number nor a name given on ARRAY_SIZE");
    return std::nullopt;
  }

  // ARRAY X(1:N), Y(1:3)
  void Array(const Card& c) {
    for (const LocatedText& item : SplitTopLevel(Squeeze(Rest(c)), ",;")) {
      if (item.text.empty()) continue;
      std::size_t open = item.text.find('('), colon = item.text.find(':');
      if (open == std::string::npos || open == 0 || colon == std::string::npos || item.text.back() != ')') {
        diags_.report(DiagCode::BadStorage, item.span(0, item.text.size()),
                      "ARRAY is written ARRAY X(1:N), with N a number or an ARRAY_SIZE name");
        continue;
      }
      std::optional<long> lo = SizeValue(item.substr(open + 1, colon));
      std::optional<long> hi = SizeValue(item.substr(colon + 1, item.text.size() - 1));
      if (!lo || !hi) continue;
      if (*lo != 1) {
        diags_.report(DiagCode::BadStorage, item.span(open + 1, colon),
                      "intgrl's arrays start at element 1; ARRAY X(" + std::to_string(*lo) + ":...) is not supported");
        continue;
      }
      out_.arrays.push_back(ArrayDecl{item.text.substr(0, open), static_cast<int>(*hi), item.span(0, open)});
    }
  }

  // The card `keyword items...` rebuilt from the items, joined by ','.
  Card Rebuild(std::string_view keyword, SourceLoc at, const std::vector<LocatedText>& items) {
    LocatedText raw;
    AppendLiteral(raw, keyword, at);
    AppendLiteral(raw, " ", at);
    for (std::size_t i = 0; i < items.size(); ++i) {
      if (i > 0) AppendLiteral(raw, ",", items[i].locs.empty() ? at : items[i].locs.front());
      AppendText(raw, items[i]);
    }
    return MakeCard(std::move(raw));
  }

  // TIMER: STTIME and IPFORM are FST's; FINTIM, DELT, PRDEL go on.
  void Timer(const Card& c) {
    std::vector<LocatedText> keep;
    for (const LocatedText& item : SplitTopLevel(Rest(c), ";,")) {
      if (Trim(item).text.empty()) continue;
      LocatedText s = Squeeze(item);
      std::size_t eq = s.text.find('=');
      std::string name = eq == std::string::npos ? "" : s.text.substr(0, eq);
      if (name != "STTIME" && name != "IPFORM") {
        keep.push_back(Trim(item));
        continue;
      }
      std::optional<double> v = ToNumber(s.text.substr(eq + 1));
      SourceSpan at = s.span(eq + 1, s.text.size());
      if (!v) {
        diags_.report(DiagCode::BadDataValue, at, name + " must be a number");
        continue;
      }
      if (name == "STTIME") {
        setup_.sttime = *v;
        setup_.sttime_at = at;
      } else if (*v != 4 && *v != 5 && *v != 6) {
        diags_.report(DiagCode::BadDataValue, at,
                      "IPFORM is 4 (columns with spaces), 5 (tab-separated) or 6 (two columns)");
      } else {
        setup_.ipform = static_cast<int>(*v);
      }
    }
    if (!keep.empty()) out_.cards.push_back(Rebuild("TIMER", c.raw.loc(0), keep));
  }

  // PARAM A=1.; B(2)=3.; C(2:N)=0.: scalars stay on the card, elements go on a TABLE card.
  void Data(const Card& c) {
    std::string key = FstKeyword(c);
    if (key == "PARAMETER") key = "PARAM";
    if (key == "CONSTANT") key = "CONST";
    std::vector<LocatedText> scalars, elements;
    for (const LocatedText& item : SplitTopLevel(Rest(c), ";,")) {
      LocatedText t = Trim(item);
      if (t.text.empty()) continue;
      LocatedText s = Squeeze(t);
      std::size_t eq = s.text.find('='), open = s.text.find('(');
      if (eq == std::string::npos || open == std::string::npos || open > eq) {
        scalars.push_back(t);
        continue;
      }
      elements.push_back(Element(s, open, eq));
    }
    if (!scalars.empty() || elements.empty()) out_.cards.push_back(Rebuild(key, c.raw.loc(0), scalars));
    if (!elements.empty()) out_.cards.push_back(Rebuild("TABLE", c.raw.loc(0), elements));
  }

  // X(k)=v stays; X(k1:k2)=v becomes X(k1-k2)=n*v, FST's slice of one value.
  LocatedText Element(const LocatedText& s, std::size_t open, std::size_t eq) {
    std::size_t colon = s.text.find(':', open);
    if (colon == std::string::npos || colon > eq) return s;
    std::size_t close = s.text.rfind(')', eq);
    std::optional<long> lo = SizeValue(s.substr(open + 1, colon));
    std::optional<long> hi = SizeValue(s.substr(colon + 1, close));
    if (!lo || !hi || *hi < *lo) return s;
    LocatedText out = s.substr(0, open + 1);
    AppendLiteral(out, std::to_string(*lo) + "-" + std::to_string(*hi), s.loc(open + 1));
    AppendText(out, s.substr(close, eq + 1));
    AppendLiteral(out, std::to_string(*hi - *lo + 1) + "*", s.loc(eq + 1));
    AppendText(out, s.substr(eq + 1));
    return out;
  }

  // FINISH lhs relop rhs [, ...]: each condition a 0/1 variable ZZFINk that
  // FCNSW sets from lhs-rhs, and FINISH ZZFINk=0.5. A CSMP item NAME=limit
  // stays as it is.
  void Finish(const Card& c) {
    struct Relation {
      std::string_view op;
      const char* values;  // FCNSW's X2, X3, X4: below, at, above
    };
    static constexpr Relation kRelations[] = {
        {">=", "0.,1.,1."}, {"<=", "1.,1.,0."}, {".GE.", "0.,1.,1."}, {".LE.", "1.,1.,0."},
        {">", "0.,0.,1."},  {"<", "1.,0.,0."},  {".GT.", "0.,0.,1."}, {".LT.", "1.,0.,0."}};
    std::vector<LocatedText> items;
    for (const LocatedText& item : SplitTopLevel(Rest(c), ",;")) {
      LocatedText s = Squeeze(item);
      if (s.text.empty()) continue;
      const Relation* rel = nullptr;
      std::size_t at = std::string::npos;
      for (const Relation& r : kRelations) {
        std::size_t p = s.text.find(r.op);
        if (p != std::string::npos && p > 0) {
          rel = &r;
          at = p;
          break;
        }
      }
      if (rel == nullptr) {
        items.push_back(Trim(item));
        continue;
      }
      std::string name = "ZZFIN" + std::to_string(out_.finish_statements.size() + 1);
      SourceLoc loc = s.loc(at);
      LocatedText st;
      AppendLiteral(st, name + "=FCNSW((", loc);
      AppendText(st, s.substr(0, at));
      AppendLiteral(st, ")-(", loc);
      AppendText(st, s.substr(at + rel->op.size()));
      AppendLiteral(st, std::string("),") + rel->values + ")", loc);
      out_.finish_statements.push_back(MakeCard(std::move(st)));
      out_.finish_conditions.emplace_back(name, OneSpaced(item.text));
      LocatedText limit;
      AppendLiteral(limit, name + "=0.5", loc);
      items.push_back(limit);
    }
    if (!items.empty()) out_.cards.push_back(Rebuild("FINISH", c.raw.loc(0), items));
  }

  // CALL NAME(a1, ..., an) -> PROCEDURE outs=NAME(ins) and ENDPRO.
  void Call(const Card& c) {
    LocatedText s = Squeeze(Rest(c));
    std::size_t open = s.text.find('(');
    std::string name = s.text.substr(0, open);
    SourceSpan name_span = s.span(0, open == std::string::npos ? s.text.size() : open);
    const CallDef* def = setup_.find_call(name);
    if (def == nullptr) {
      diags_.report(DiagCode::FstCall, name_span,
                    "CALL " + name + ": no DEFINE_CALL " + name + " says which arguments are inputs "
                    "and which outputs");
      return;
    }
    std::vector<LocatedText> args;
    if (open != std::string::npos && s.text.back() == ')') args = SplitTopLevel(s.substr(open + 1, s.text.size() - 1), ",");
    if (args.size() != def->kinds.size()) {
      diags_.report(DiagCode::FstCall, name_span,
                    "CALL " + name + " has " + std::to_string(args.size()) + " arguments; its DEFINE_CALL " +
                        std::to_string(def->kinds.size()))
          .notes.push_back(DiagNote{def->span, "the DEFINE_CALL"});
      return;
    }
    CallSite site{name, c.raw.loc(AfterKeyword(c) - 4), KeywordSpan(c), {}};
    std::vector<LocatedText> outs, ins;
    for (std::size_t i = 0; i < args.size(); ++i) {
      const LocatedText& a = args[i];
      if (def->kinds[i] == ArgKind::String) {
        // A quoted string, passed to the subroutine's CHARACTER dummy; not a
        // variable of the model, so not in the PROCEDURE's header.
        std::optional<std::string> text = StringValue(a);
        if (!text) {
          diags_.report(DiagCode::FstCall, a.span(0, a.text.size()),
                        "argument " + std::to_string(i + 1) + " of CALL " + name +
                            " is a STRING (DEFINE_CALL): a quoted string, as in 'NLD'")
              .notes.push_back(DiagNote{def->span, "the DEFINE_CALL"});
          return;
        }
        std::string inside;  // 'it''s' is it's
        for (std::size_t k = 0; k < text->size(); ++k) {
          inside += (*text)[k];
          if ((*text)[k] == '\'' && k + 1 < text->size() && (*text)[k + 1] == '\'') ++k;
        }
        site.args.push_back(Target{"'" + inside, a.span(0, a.text.size())});
        continue;
      }
      bool is_name = !a.text.empty() && std::isalpha(static_cast<unsigned char>(a.text[0]));
      for (char ch : a.text) is_name = is_name && (std::isalnum(static_cast<unsigned char>(ch)) || ch == '_');
      if (!is_name) {
        diags_.report(DiagCode::FortranUnsupported, a.span(0, a.text.size()),
                      "argument " + std::to_string(i + 1) + " of CALL " + name +
                          " is not a variable name; intgrl passes only names to subroutines");
        return;
      }
      site.args.push_back(Target{a.text, a.span(0, a.text.size())});
      (def->kinds[i] == ArgKind::Output ? outs : ins).push_back(a);
    }
    if (outs.empty()) {
      diags_.report(DiagCode::FstCall, name_span,
                    "CALL " + name + " has no OUTPUT argument, so the sort cannot place it");
      return;
    }
    LocatedText header;
    AppendLiteral(header, "PROCEDURE ", site.at);
    for (std::size_t i = 0; i < outs.size(); ++i) {
      if (i > 0) AppendLiteral(header, ",", outs[i].loc(0));
      AppendText(header, outs[i]);
    }
    AppendLiteral(header, "=", site.at);
    AppendText(header, s.substr(0, open));
    AppendLiteral(header, "(", s.loc(open));
    for (std::size_t i = 0; i < ins.size(); ++i) {
      if (i > 0) AppendLiteral(header, ",", ins[i].loc(0));
      AppendText(header, ins[i]);
    }
    AppendLiteral(header, ")", s.loc(s.text.size() - 1));
    out_.cards.push_back(MakeCard(std::move(header)));
    LocatedText end;
    AppendLiteral(end, "ENDPRO", site.at);
    out_.cards.push_back(MakeCard(std::move(end)));
    out_.calls.push_back(std::move(site));
  }

  FstSetup& setup_;
  DiagnosticSink& diags_;
  RewrittenCards out_;
};

}  // namespace

std::string FstKeyword(const Card& card) {
  std::size_t end = AfterKeyword(card);
  std::size_t begin = 0;
  while (begin < end && IsBlank(card.raw.text[begin])) ++begin;
  return Upper(std::string_view(card.raw.text).substr(begin, end - begin));
}

RewrittenCards RewriteFstCards(const std::vector<Card>& cards, FstSetup& setup, DiagnosticSink& diags) {
  return Rewriter(setup, diags).Run(cards);
}

}  // namespace intgrl::lang::fst
