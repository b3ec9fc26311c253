// Data and control cards: `LABEL name=value, ...` and the output cards.
//
// Values on data cards are signed numeric literals; CSMP allows no
// expressions there. A parenthesised list (`X=(1.,2.,3.)`) makes a family of
// runs (runtime/run/run_plan.cpp); `n*v` in it is read as NStarReading says.
#include "lang/control_cards.h"

#include <cctype>

#include "lang/array_cards.h"
#include "lang/limits.h"
#include "lang/parser_internal.h"

namespace intgrl::lang {
namespace {

// The n values an `n*v` entry stands for, after `item.values` so far.
bool AppendStarValues(TokenCursor& cur, DataItem& item, NStarReading reading) {
  const Token& count_token = cur.next();
  // Ten digits at most: a longer count is beyond the limit anyway, and its
  // value would not fit a long long.
  const long long count = std::stoll(std::string(count_token.text.substr(0, 10)));
  cur.next();  // '*'
  double v = 0.0;
  bool is_integer = false;
  if (!ParseSignedNumber(cur, v, is_integer)) return false;
  if (count < 1) {
    cur.error_at(DiagCode::BadDataValue, count_token, "the count before '*' must be at least 1");
    return false;
  }
  if (item.values.size() + static_cast<std::size_t>(count) > kMaxDataValues) {
    cur.error_at(DiagCode::BadDataValue, count_token,
                 "a list of values has at most " + std::to_string(kMaxDataValues) + " values");
    return false;
  }
  if (reading == NStarReading::Increment && item.values.empty()) {
    // Stenstrom's reading adds v to the value before; there is none.
    cur.error_at(DiagCode::BadDataValue, count_token,
                 "n*v means n more values, each v more than the one before (Stenstrom's CSMP III "
                 "reading), and no value comes before it; give one, or ask for the S/360 reading "
                 "(v repeated n times) with --nstar repeat");
    return false;
  }
  for (long long k = 0; k < count; ++k) {
    double next = reading == NStarReading::Repeat ? v : item.values.back() + v;
    item.values.push_back(next);
  }
  return true;
}

// value-list -> number | '(' entry { ',' entry } ')' ; entry -> number | n '*' number
void ParseDataValues(TokenCursor& cur, DataItem& item, NStarReading reading) {
  double value = 0.0;
  bool is_integer = false;
  if (!cur.at(TokenKind::LParen)) {
    if (ParseSignedNumber(cur, value, is_integer)) item.values.push_back(value);
    item.is_integer = is_integer;
    return;
  }
  const Token& open = cur.next();
  do {
    if (cur.at(TokenKind::Integer) && cur.peek(1).kind == TokenKind::Star) {
      if (!AppendStarValues(cur, item, reading)) return;
      continue;
    }
    if (!ParseSignedNumber(cur, value, is_integer)) return;
    item.values.push_back(value);
  } while (cur.accept(TokenKind::Comma));
  if (cur.expect(TokenKind::RParen, "')' after the list of values")) item.list_span = cur.span(open);
}

// items -> NAME '=' value-list { ',' NAME '=' value-list }
std::vector<DataItem> ParseItems(TokenCursor& cur, const char* card_name,
                                 NStarReading reading = NStarReading::Increment) {
  std::vector<DataItem> items;
  std::size_t values = 0;  // in the lists so far
  if (cur.at_end()) {
    cur.error(DiagCode::Syntax, std::string("expected NAME=value on the ") + card_name + " card");
    return items;
  }
  do {
    if (cur.at_end()) break;  // a trailing comma, as on many decks
    const Token& name = cur.peek();
    if (name.kind != TokenKind::Name) {
      cur.error(DiagCode::Syntax, std::string("expected a name on the ") + card_name + " card");
      return items;
    }
    cur.next();
    DataItem item{std::string(name.text), cur.span(name), {}, false, {}};
    if (!cur.expect(TokenKind::Equals, "'=' after the name")) return items;
    ParseDataValues(cur, item, reading);
    if (cur.failed()) return items;
    // Each list's counts are bounded; so are all the card's lists together.
    values += item.values.size();
    if (values > kMaxDataValues) {
      cur.diags().report(DiagCode::BadDataValue, item.span,
                         "one card gives at most " + std::to_string(kMaxDataValues) + " values");
      return items;
    }
    items.push_back(std::move(item));
  } while (cur.accept(TokenKind::Comma));
  if (!cur.at_end()) cur.error(DiagCode::Syntax, "expected ',' between the items");
  return items;
}

TokenCursor CursorAfter(const Card& card, std::size_t begin, DiagnosticSink& diags) {
  return TokenCursor(card.Squeezed(begin), diags);
}

SourceSpan CardSpan(const Card& card) {
  std::size_t i = 0;
  while (i < card.raw.text.size() && card.raw.text[i] == ' ') ++i;
  return card.raw.span(i, i + card.first_word.size());
}

// option-value -> ['+'|'-'] number | string | name
bool ParseOptionValue(TokenCursor& cur, std::string& out) {
  std::string sign;
  if (cur.at(TokenKind::Minus) || cur.at(TokenKind::Plus)) sign = std::string(cur.next().text);
  const Token& t = cur.peek();
  if (t.kind == TokenKind::String) {
    out = std::string(t.text.substr(1, t.text.size() - 2));
  } else if (t.kind == TokenKind::Integer || t.kind == TokenKind::Real || t.kind == TokenKind::Name) {
    out = sign + std::string(t.text);
  } else {
    cur.error(DiagCode::Syntax, "expected an option value");
    return false;
  }
  cur.next();
  return true;
}

// options -> '(' option { ',' option } ')' ; option -> KEY '=' value | value
// A bare number after KEY=value adds a value to that key (PO=2,4).
std::vector<GraphOption> ParseOptions(TokenCursor& cur) {
  std::vector<GraphOption> options;
  if (!cur.accept(TokenKind::LParen)) return options;
  do {
    SourceSpan span = cur.span(cur.peek());
    if (cur.peek().kind == TokenKind::Name && cur.peek(1).kind == TokenKind::Equals) {
      GraphOption option{std::string(cur.next().text), {}, span};
      cur.next();
      std::string value;
      if (!ParseOptionValue(cur, value)) return options;
      option.values.push_back(value);
      options.push_back(std::move(option));
      continue;
    }
    std::string value;
    bool numeric = cur.at(TokenKind::Integer) || cur.at(TokenKind::Real) ||
                   cur.at(TokenKind::Minus) || cur.at(TokenKind::Plus);
    if (!ParseOptionValue(cur, value)) return options;
    if (numeric && !options.empty() && !options.back().key.empty()) {
      options.back().values.push_back(value);
    } else {
      options.push_back(GraphOption{"", {value}, span});
    }
  } while (cur.accept(TokenKind::Comma));
  cur.expect(TokenKind::RParen, "')' after the options");
  return options;
}

// At '(' after a name: (k) or (k1-k2), an element reference.
bool LooksLikeElement(const TokenCursor& cur) {
  if (!cur.at(TokenKind::LParen) || cur.peek(1).kind != TokenKind::Integer) return false;
  if (cur.peek(2).kind == TokenKind::RParen) return true;
  return cur.peek(2).kind == TokenKind::Minus && cur.peek(3).kind == TokenKind::Integer &&
         cur.peek(4).kind == TokenKind::RParen;
}

// After NAME: the name itself, or the elements C(3) / C(1-5) it names.
bool ParseNameOrElements(TokenCursor& cur, const Token& name, std::vector<NameRef>& out) {
  if (!cur.at(TokenKind::LParen)) {
    out.push_back(NameRef{std::string(name.text), cur.span(name)});
    return true;
  }
  return ParseElementSuffix(cur, std::string(name.text), cur.span(name), out);
}

std::string Trim(const std::string& s) {
  std::size_t b = s.find_first_not_of(' ');
  if (b == std::string::npos) return "";
  std::size_t e = s.find_last_not_of(' ');
  return s.substr(b, e - b + 1);
}

}  // namespace

DataCard ParseDataCard(DataKind kind, const Card& card, std::size_t begin, DiagnosticSink& diags,
                       NStarReading reading) {
  DataCard out{kind, CardSpan(card), {}};
  TokenCursor cur = CursorAfter(card, begin, diags);
  out.items = ParseItems(cur, card.first_word.c_str(), reading);
  return out;
}

TimerCard ParseTimerCard(const Card& card, std::size_t begin, DiagnosticSink& diags) {
  TimerCard out{CardSpan(card), {}};
  TokenCursor cur = CursorAfter(card, begin, diags);
  out.items = ParseItems(cur, card.first_word.c_str());
  for (const DataItem& item : out.items) {
    if (item.values.size() > 1) {
      diags.report(DiagCode::BadDataValue, item.list_span,
                   item.name + " takes one value; only PARAM, CONST and INCON lists make families of runs");
    }
  }
  return out;
}

MethodCard ParseMethodCard(const Card& card, std::size_t begin, DiagnosticSink& diags) {
  MethodCard out{"", CardSpan(card)};
  TokenCursor cur = CursorAfter(card, begin, diags);
  const Token& name = cur.peek();
  if (name.kind != TokenKind::Name) {
    cur.error(DiagCode::Syntax, "expected a method name after METHOD");
    return out;
  }
  out.name = std::string(name.text);
  out.span = cur.span(name);
  cur.next();
  if (!cur.at_end()) cur.error(DiagCode::Syntax, "expected only a method name after METHOD");
  return out;
}

// output-card -> [ number ',' ] NAME { ',' NAME }
OutputCard ParseOutputCard(OutputKind kind, const Card& card, std::size_t begin,
                           DiagnosticSink& diags) {
  OutputCard out{kind, CardSpan(card), std::nullopt, {}, {}};
  TokenCursor cur = CursorAfter(card, begin, diags);
  if (cur.at(TokenKind::Integer) || cur.at(TokenKind::Real)) {
    const Token& t = cur.next();
    out.interval = NumberValue(t.text);
    out.interval_span = cur.span(t);
    if (!cur.accept(TokenKind::Comma) && !cur.at_end()) {
      cur.error(DiagCode::Syntax, "expected ',' after the interval");
      return out;
    }
  }
  while (!cur.at_end()) {
    const Token& name = cur.peek();
    if (name.kind != TokenKind::Name) {
      cur.error(DiagCode::Syntax, "expected a variable name");
      return out;
    }
    cur.next();
    if (!ParseNameOrElements(cur, name, out.names)) return out;
    if (!cur.accept(TokenKind::Comma) && !cur.at_end()) {
      cur.error(DiagCode::Syntax, "expected ',' between the names");
      return out;
    }
  }
  if (out.names.empty()) cur.error(DiagCode::Syntax, "expected the names of the variables to output");
  return out;
}

// graph-card -> '(' options ')' axis { [','] axis } ; axis -> NAME [ '(' options ')' ]
GraphCard ParseGraphCard(const Card& card, std::size_t begin, DiagnosticSink& diags) {
  GraphCard out;
  out.span = CardSpan(card);
  TokenCursor cur = CursorAfter(card, begin, diags);
  out.options = ParseOptions(cur);
  if (!out.options.empty() && out.options.front().key.empty()) {
    out.id = out.options.front().values.front();
    out.options.erase(out.options.begin());
  }
  while (!cur.at_end() && !cur.failed()) {
    const Token& name = cur.peek();
    if (name.kind != TokenKind::Name) {
      cur.error(DiagCode::Syntax, "expected a variable name on the GRAPH card");
      break;
    }
    cur.next();
    GraphAxis axis{NameRef{std::string(name.text), cur.span(name)}, ParseOptions(cur)};
    out.axes.push_back(std::move(axis));
    cur.accept(TokenKind::Comma);
  }
  if (out.axes.size() < 2 && !cur.failed()) {
    cur.error(DiagCode::Syntax, "a GRAPH card needs an X variable and at least one Y variable");
  }
  return out;
}

LabelCard ParseLabelCard(const Card& card, std::size_t begin) {
  LabelCard out;
  out.span = CardSpan(card);
  std::string text = card.raw.text.substr(std::min(begin, card.raw.text.size()));
  std::string trimmed = Trim(text);
  if (!trimmed.empty() && trimmed.front() == '(') {
    std::size_t close = trimmed.find(')');
    if (close != std::string::npos) {
      std::string ids = trimmed.substr(1, close - 1);
      std::string id;
      for (char c : ids + ",") {
        if (c == ',') {
          if (!Trim(id).empty()) out.ids.push_back(Trim(id));
          id.clear();
        } else {
          id += static_cast<char>(std::toupper(static_cast<unsigned char>(c)));
        }
      }
      trimmed = Trim(trimmed.substr(close + 1));
    }
  }
  out.text = trimmed;
  return out;
}

// The span of the signed number at the cursor: its sign and its digits.
SourceSpan SignedNumberSpan(const TokenCursor& cur) {
  const Token& first = cur.peek();
  bool sign = first.kind == TokenKind::Minus || first.kind == TokenKind::Plus;
  const Token& last = sign ? cur.peek(1) : first;
  return cur.span(first.offset, last.end());
}

// function-card -> NAME '=' pairs ; pairs -> x ',' y { ',' x ',' y }
//                                       | '(' x ',' y ')' { ',' '(' x ',' y ')' }
// Message 106: an odd number of entries, or x values not increasing.
FunctionTable ParseFunctionCard(const Card& card, std::size_t begin, DiagnosticSink& diags) {
  FunctionTable out;
  out.span = CardSpan(card);
  TokenCursor cur = CursorAfter(card, begin, diags);
  const Token& name = cur.peek();
  if (name.kind != TokenKind::Name) {
    cur.error(DiagCode::Syntax, "expected the table's name after FUNCTION");
    return out;
  }
  out.name = std::string(name.text);
  out.span = cur.span(name);
  cur.next();
  if (!cur.expect(TokenKind::Equals, "'=' after the table's name")) return out;
  std::vector<double> values;
  std::vector<SourceSpan> spans;  // of each value, for message 106
  SourceSpan first_value = cur.span(cur.peek());
  while (!cur.at_end()) {
    bool paren = cur.accept(TokenKind::LParen);
    double v = 0.0;
    bool is_integer = false;
    spans.push_back(SignedNumberSpan(cur));
    if (!ParseSignedNumber(cur, v, is_integer)) return out;
    values.push_back(v);
    if (paren) {
      if (!cur.expect(TokenKind::Comma, "',' inside the point")) return out;
      spans.push_back(SignedNumberSpan(cur));
      if (!ParseSignedNumber(cur, v, is_integer)) return out;
      values.push_back(v);
      if (!cur.expect(TokenKind::RParen, "')' after the point")) return out;
    }
    if (!cur.accept(TokenKind::Comma) && !cur.at_end()) {
      cur.error(DiagCode::Syntax, "expected ',' between the table's values");
      return out;
    }
  }
  if (values.size() < 4 || values.size() % 2 != 0) {
    diags.report(DiagCode::BadTableEntries, first_value,
                 "a FUNCTION table needs x,y pairs (at least two points); this one has " +
                     std::to_string(values.size()) + " entries");
    return out;
  }
  for (std::size_t i = 0; i < values.size(); i += 2) {
    if (!out.x.empty() && !(values[i] > out.x.back())) {
      // At the x value that breaks the order, not at the table's start.
      diags.report(DiagCode::BadTableEntries, spans[i],
                   "the x values of FUNCTION " + out.name + " must increase (point " +
                       std::to_string(i / 2 + 1) + ")");
      return out;
    }
    out.x.push_back(values[i]);
    out.y.push_back(values[i + 1]);
  }
  return out;
}

// header -> NAME { ',' NAME } '=' NAME '(' [ NAME { ',' NAME } ] ')'
bool ParseBlockHeader(const Card& card, std::size_t begin, BlockHeader& header, DiagnosticSink& diags) {
  TokenCursor cur = CursorAfter(card, begin, diags);
  do {
    const Token& out = cur.peek();
    if (out.kind != TokenKind::Name) {
      cur.error(DiagCode::Syntax, "expected the output names, as in  Y1,Y2=NAME(X1,X2)");
      return false;
    }
    cur.next();
    header.outputs.push_back(Target{std::string(out.text), cur.span(out)});
  } while (cur.accept(TokenKind::Comma));
  if (!cur.expect(TokenKind::Equals, "'=' after the output names")) return false;
  const Token& name = cur.peek();
  if (name.kind != TokenKind::Name) {
    cur.error(DiagCode::Syntax, "expected the name after '='");
    return false;
  }
  cur.next();
  header.name = std::string(name.text);
  header.name_span = cur.span(name);
  if (!cur.expect(TokenKind::LParen, "'(' before the inputs")) return false;
  if (!cur.accept(TokenKind::RParen)) {
    do {
      const Token& in = cur.peek();
      if (in.kind != TokenKind::Name) {
        cur.error(DiagCode::Syntax, "expected an input name");
        return false;
      }
      cur.next();
      header.inputs.push_back(Target{std::string(in.text), cur.span(in)});
    } while (cur.accept(TokenKind::Comma));
    if (!cur.expect(TokenKind::RParen, "')' after the inputs")) return false;
  }
  if (!cur.at_end()) {
    cur.error(DiagCode::Syntax, "unexpected text after the header");
    return false;
  }
  return true;
}

std::vector<NameRef> ParseNameList(const Card& card, std::size_t begin, DiagnosticSink& diags) {
  std::vector<NameRef> out;
  TokenCursor cur = CursorAfter(card, begin, diags);
  do {
    const Token& name = cur.peek();
    if (name.kind != TokenKind::Name) {
      cur.error(DiagCode::Syntax, "expected a name");
      return out;
    }
    cur.next();
    out.push_back(NameRef{std::string(name.text), cur.span(name)});
  } while (cur.accept(TokenKind::Comma));
  if (!cur.at_end()) cur.error(DiagCode::Syntax, "expected ',' between the names");
  return out;
}

std::string ParseTitleText(const Card& card, std::size_t begin) {
  return Trim(card.raw.text.substr(std::min(begin, card.raw.text.size())));
}

// finish-card -> NAME '=' ( number | NAME ) { ',' NAME '=' ( number | NAME ) }
FinishCard ParseFinishCard(const Card& card, std::size_t begin, DiagnosticSink& diags) {
  FinishCard out{CardSpan(card), {}};
  TokenCursor cur = CursorAfter(card, begin, diags);
  do {
    if (cur.at_end() && !out.items.empty()) break;  // a trailing comma
    const Token& name = cur.peek();
    if (name.kind != TokenKind::Name) {
      cur.error(DiagCode::Syntax, "expected NAME=limit on the FINISH card");
      return out;
    }
    cur.next();
    FinishItem item;
    item.variable = NameRef{std::string(name.text), cur.span(name)};
    if (!cur.expect(TokenKind::Equals, "'=' after the name")) return out;
    if (cur.at(TokenKind::Name)) {
      const Token& limit = cur.next();
      item.limit_name = NameRef{std::string(limit.text), cur.span(limit)};
    } else {
      bool is_integer = false;
      if (!ParseSignedNumber(cur, item.value, is_integer)) return out;
    }
    out.items.push_back(std::move(item));
  } while (cur.accept(TokenKind::Comma));
  if (!cur.at_end()) cur.error(DiagCode::Syntax, "expected ',' between the FINISH conditions");
  return out;
}

// error-card -> item { ',' item } ; item -> [ NAME '=' ] number
ErrorBoundCard ParseErrorBoundCard(bool relative, const Card& card, std::size_t begin,
                                   DiagnosticSink& diags) {
  ErrorBoundCard out{relative, CardSpan(card), {}};
  TokenCursor cur = CursorAfter(card, begin, diags);
  const char* word = relative ? "RELERR" : "ABSERR";
  do {
    if (cur.at_end() && !out.items.empty()) break;
    ErrorBoundItem item;
    if (cur.at(TokenKind::Name)) {
      const Token& name = cur.next();
      item.name = NameRef{std::string(name.text), cur.span(name)};
      if (!cur.expect(TokenKind::Equals, "'=' after the name")) return out;
    }
    bool is_integer = false;
    const Token& number = cur.peek();
    if (!ParseSignedNumber(cur, item.value, is_integer)) return out;
    if (item.value < 0.0) {
      diags.report(DiagCode::BadDataValue, cur.span(number),
                   std::string(word) + " values must not be negative");
    }
    out.items.push_back(std::move(item));
  } while (cur.accept(TokenKind::Comma));
  if (!cur.at_end()) cur.error(DiagCode::Syntax, std::string("expected ',' between the ") + word + " items");
  return out;
}

// page-card -> option { ',' option } ; option -> NAME [ '=' number ]
PageCard ParsePageCard(const Card& card, std::size_t begin, std::size_t output_count,
                       DiagnosticSink& diags) {
  PageCard out;
  out.span = CardSpan(card);
  out.output_count = output_count;
  TokenCursor cur = CursorAfter(card, begin, diags);
  while (!cur.at_end()) {
    const Token& name = cur.peek();
    if (name.kind != TokenKind::Name) {
      cur.error(DiagCode::Syntax, "expected a PAGE option");
      return out;
    }
    cur.next();
    std::string key(name.text);
    std::optional<double> value;
    if (cur.accept(TokenKind::Equals)) {
      double v = 0.0;
      bool is_integer = false;
      if (!ParseSignedNumber(cur, v, is_integer)) return out;
      value = v;
    }
    if (key == "XYPLOT") {
      out.xyplot = true;
    } else if (key == "GROUP") {
      out.group = true;
    } else if (key == "HEIGHT" && value) {
      out.height = value;
    } else if (key == "WIDTH" && value) {
      out.width = value;
    } else {
      out.others.push_back(key);
      diags.report(Severity::Warning, DiagCode::Unsupported, cur.span(name),
                   "the PAGE option " + key + " is accepted but has no effect");
    }
    if (!cur.accept(TokenKind::Comma) && !cur.at_end()) {
      cur.error(DiagCode::Syntax, "expected ',' between the PAGE options");
      return out;
    }
  }
  return out;
}

// prtplt-card -> item { ',' item } ; item -> NAME [ '(' [ lo ',' hi [ ',' ] ] { NAME [','] } ')' ]
PrtpltCard ParsePrtpltCard(const Card& card, std::size_t begin, DiagnosticSink& diags) {
  PrtpltCard out;
  out.span = CardSpan(card);
  TokenCursor cur = CursorAfter(card, begin, diags);
  std::size_t named = 0;  // the names of the items so far
  while (!cur.at_end()) {
    const Token& name = cur.peek();
    if (name.kind != TokenKind::Name) {
      cur.error(DiagCode::Syntax, "expected a variable name on the PRTPLT card");
      return out;
    }
    cur.next();
    // C(3) or C(1-3) plots elements (a range: one plot each); a parenthesis
    // that is not an element reference holds the limits and the names beside.
    std::vector<NameRef> plotted;
    if (LooksLikeElement(cur)) {
      if (!ParseElementSuffix(cur, std::string(name.text), cur.span(name), plotted)) return out;
    } else {
      plotted.push_back(NameRef{std::string(name.text), cur.span(name)});
    }
    PrtpltItem item;
    item.variable = plotted.back();
    plotted.pop_back();
    for (NameRef& n : plotted) out.items.push_back(PrtpltItem{n, std::nullopt, std::nullopt, {}});
    if (cur.accept(TokenKind::LParen)) {
      if (!cur.at(TokenKind::Name)) {
        double lo = 0.0, hi = 0.0;
        bool is_integer = false;
        if (!ParseSignedNumber(cur, lo, is_integer)) return out;
        if (!cur.expect(TokenKind::Comma, "',' between the PRTPLT limits")) return out;
        if (!ParseSignedNumber(cur, hi, is_integer)) return out;
        item.low = lo;
        item.high = hi;
        cur.accept(TokenKind::Comma);
      }
      while (cur.at(TokenKind::Name)) {
        const Token& b = cur.next();
        if (!ParseNameOrElements(cur, b, item.beside)) return out;
        if (!cur.accept(TokenKind::Comma)) break;
      }
      if (!cur.expect(TokenKind::RParen, "')' after the PRTPLT list")) return out;
    }
    // Each item's ranges are bounded; so are all of them together.
    named += plotted.size() + 1 + item.beside.size();
    if (named > kMaxArrayElements) {
      diags.report(DiagCode::ArrayTooLarge, item.variable.span,
                   "one card names at most " + std::to_string(kMaxArrayElements) + " array elements");
      return out;
    }
    out.items.push_back(std::move(item));
    if (!cur.accept(TokenKind::Comma) && !cur.at_end()) {
      cur.error(DiagCode::Syntax, "expected ',' between the PRTPLT items");
      return out;
    }
  }
  if (out.items.empty()) cur.error(DiagCode::Syntax, "expected the names of the variables to plot");
  return out;
}

NameListCard ParseNameListCard(const Card& card, std::size_t begin, DiagnosticSink& diags) {
  NameListCard out;
  out.span = CardSpan(card);
  TokenCursor cur = CursorAfter(card, begin, diags);
  while (!cur.at_end()) {
    const Token& name = cur.peek();
    if (name.kind != TokenKind::Name) {
      cur.error(DiagCode::Syntax, "expected a variable name");
      return out;
    }
    cur.next();
    if (!ParseNameOrElements(cur, name, out.names)) return out;
    if (!cur.accept(TokenKind::Comma) && !cur.at_end()) {
      cur.error(DiagCode::Syntax, "expected ',' between the names");
      return out;
    }
  }
  if (out.names.empty()) cur.error(DiagCode::Syntax, "expected the names of the variables");
  return out;
}

// rename-card -> NAME '=' NAME { ',' NAME '=' NAME }
std::vector<RenameItem> ParseRenameCard(const Card& card, std::size_t begin, DiagnosticSink& diags) {
  std::vector<RenameItem> out;
  TokenCursor cur = CursorAfter(card, begin, diags);
  while (!cur.at_end()) {
    RenameItem item;
    for (NameRef* n : {&item.from, &item.to}) {
      const Token& name = cur.peek();
      if (name.kind != TokenKind::Name) {
        cur.error(DiagCode::Syntax, n == &item.from ? "expected a system variable's name, e.g. RENAME TIME=DISP"
                                                    : "expected the new name after '='");
        return out;
      }
      *n = NameRef{std::string(name.text), cur.span(name)};
      cur.next();
      if (n == &item.from && !cur.expect(TokenKind::Equals, "'=' between the old and the new name")) return out;
    }
    out.push_back(item);
    if (!cur.accept(TokenKind::Comma) && !cur.at_end()) {
      cur.error(DiagCode::Syntax, "expected ',' between the renamings");
      return out;
    }
  }
  if (out.empty()) cur.error(DiagCode::Syntax, "RENAME names a system variable and its new name, e.g. RENAME TIME=DISP");
  return out;
}

}  // namespace intgrl::lang
