// Output lists laid out as OutputOps (see format_layout.h).
#include "lang/fst/format_layout.h"

#include <cctype>
#include <optional>

namespace intgrl::lang::fst {
namespace {

// More descriptors than this after the repeat counts are expanded is taken
// to be a mistake (5000(5000(I5))).
constexpr std::size_t kMaxExpandedFormat = 100000;

// One element of a FORMAT: a data descriptor (I F E D G A), a string, nX,
// a slash, or a group in parentheses.
struct FormatNode {
  enum class Kind { Text, Skip, Slash, Data, Group };
  Kind kind = Kind::Text;
  std::string text;  // Text
  char letter = 0;   // Data
  int width = 0;     // Data: w (0: A without w); Skip: n
  int digits = -1;   // Data: d, or m of Iw.m
  int repeat = 1;
  std::vector<FormatNode> children;  // Group
  SourceSpan span;
};

const char* TypeName(ValueType t) {
  switch (t) {
    case ValueType::Integer: return "INTEGER";
    case ValueType::Real: return "REAL";
    case ValueType::Logical: return "LOGICAL";
    case ValueType::Character: return "CHARACTER";
  }
  return "REAL";
}

// format = '(' item { [','] item } ')'
class FormatParser {
 public:
  FormatParser(const LocatedText& f, DiagnosticSink& diags) : f_(f), diags_(diags) {}

  bool Parse(std::vector<FormatNode>& out) {
    SkipBlanks();
    if (!Accept('(')) return Fail(0, f_.text.size(), "a FORMAT is written in parentheses: (F8.3, I5)");
    if (!Items(out)) return false;
    SkipBlanks();
    if (i_ < f_.text.size()) return Fail(i_, f_.text.size(), "unexpected text after the FORMAT's closing ')'");
    return true;
  }

 private:
  bool Fail(std::size_t begin, std::size_t end, const std::string& message, DiagCode code = DiagCode::FortranSyntax) {
    if (begin >= f_.text.size()) begin = f_.text.empty() ? 0 : f_.text.size() - 1;
    if (end <= begin) end = begin + 1;
    diags_.report(code, f_.span(begin, std::min(end, f_.text.size())), message);
    return false;
  }
  bool Unsupported(std::size_t begin, std::size_t end, const std::string& what) {
    return Fail(begin, end, "the " + what + " edit descriptor is not supported in FORMAT (intgrl has text, nH, nX, /, "
                            "Iw, Fw.d, Ew.d, Dw.d, Gw.d and A[w])",
                DiagCode::FortranUnsupported);
  }

  char Peek() const { return i_ < f_.text.size() ? f_.text[i_] : '\0'; }
  char PeekUpper() const { return static_cast<char>(std::toupper(static_cast<unsigned char>(Peek()))); }
  void SkipBlanks() {
    while (i_ < f_.text.size() && (f_.text[i_] == ' ' || f_.text[i_] == '\t')) ++i_;
  }
  bool Accept(char c) {
    SkipBlanks();
    if (Peek() != c) return false;
    ++i_;
    return true;
  }
  // digits, blanks between them allowed (FORTRAN ignores blanks in a FORMAT)
  std::optional<int> Number() {
    SkipBlanks();
    if (!std::isdigit(static_cast<unsigned char>(Peek()))) return std::nullopt;
    long long n = 0;
    while (std::isdigit(static_cast<unsigned char>(Peek()))) {
      n = std::min<long long>(n * 10 + (Peek() - '0'), 1000000);
      ++i_;
      SkipBlanks();
    }
    return static_cast<int>(n);
  }

  // items up to and including the closing ')'
  bool Items(std::vector<FormatNode>& out) {
    for (;;) {
      SkipBlanks();
      if (Accept(')')) return true;
      if (i_ >= f_.text.size()) return Fail(f_.text.size(), f_.text.size(), "the FORMAT has no closing ')'");
      if (Accept(',')) continue;
      if (!Item(out)) return false;
    }
  }

  // item = [r] data | [r] '(' items | [r] '/' | nX | nH... | 'string'
  bool Item(std::vector<FormatNode>& out) {
    std::size_t begin = i_;
    std::optional<int> count = Number();
    FormatNode node;
    char c = PeekUpper();
    if (count && c == 'H') return Hollerith(*count, begin, out);
    if (count && c == 'X') {
      ++i_;
      node.kind = FormatNode::Kind::Skip;
      node.width = *count;
      node.span = f_.span(begin, i_);
      out.push_back(std::move(node));
      return true;
    }
    if (count && *count == 0) return Fail(begin, i_, "a repeat count is at least 1");
    node.repeat = count.value_or(1);
    if (c == '\'' || c == '"') {
      if (count) return Fail(begin, i_, "a string in a FORMAT takes no repeat count");
      return String(out);
    }
    if (c == 'X') return Fail(i_, i_ + 1, "X is written nX, the number of blanks first (1X)");
    if (c == '(') {
      ++i_;
      node.kind = FormatNode::Kind::Group;
      if (!Items(node.children)) return false;
      node.span = f_.span(begin, i_);
      out.push_back(std::move(node));
      return true;
    }
    if (c == '/') {
      ++i_;
      node.kind = FormatNode::Kind::Slash;
      node.span = f_.span(begin, i_);
      out.push_back(std::move(node));
      return true;
    }
    return Data(node, begin, out);
  }

  // nH followed by n characters, blanks included
  bool Hollerith(int n, std::size_t begin, std::vector<FormatNode>& out) {
    ++i_;
    if (i_ + static_cast<std::size_t>(n) > f_.text.size()) {
      return Fail(begin, f_.text.size(), "the Hollerith string runs past the end of the FORMAT");
    }
    FormatNode node;
    node.kind = FormatNode::Kind::Text;
    node.text = f_.text.substr(i_, static_cast<std::size_t>(n));
    i_ += static_cast<std::size_t>(n);
    node.span = f_.span(begin, i_);
    out.push_back(std::move(node));
    return true;
  }

  // 'text' or "text", the quote doubled inside
  bool String(std::vector<FormatNode>& out) {
    std::size_t begin = i_;
    char quote = f_.text[i_++];
    FormatNode node;
    node.kind = FormatNode::Kind::Text;
    for (;;) {
      if (i_ >= f_.text.size()) return Fail(begin, f_.text.size(), "the string in the FORMAT has no closing quote");
      char ch = f_.text[i_++];
      if (ch == quote) {
        if (Peek() != quote) break;
        ++i_;
      }
      node.text += ch;
    }
    node.span = f_.span(begin, i_);
    out.push_back(std::move(node));
    return true;
  }

  // data = I w [. m] | F w . d | E w . d | D w . d | G w . d | A [w]
  bool Data(FormatNode& node, std::size_t begin, std::vector<FormatNode>& out) {
    std::size_t at = i_;
    char c = PeekUpper();
    if (!std::isalpha(static_cast<unsigned char>(c))) {
      return Fail(at, at + 1, std::string("unexpected '") + Peek() + "' in the FORMAT");
    }
    ++i_;
    std::string word(1, c);
    // Descriptors of two letters name themselves in the message.
    char next = PeekUpper();
    if ((c == 'E' && (next == 'S' || next == 'N')) || (c == 'T' && (next == 'L' || next == 'R')) ||
        (c == 'S' && (next == 'P' || next == 'S')) || (c == 'B' && (next == 'N' || next == 'Z'))) {
      word += next;
      ++i_;
    }
    if (std::string("IFEDGA").find(c) == std::string::npos || word.size() > 1) {
      return Unsupported(at, i_, word);
    }
    node.kind = FormatNode::Kind::Data;
    node.letter = c;
    std::optional<int> w = Number();
    if (!w || *w == 0) {
      if (c != 'A' || w) return Fail(at, i_ + 1, std::string(1, c) + " needs a width: " + Example(c));
    }
    node.width = w.value_or(0);
    if (Accept('.')) {
      std::optional<int> d = Number();
      if (!d || c == 'A') return Fail(at, i_ + 1, std::string(1, c) + " is written " + Example(c));
      node.digits = *d;
    } else if (c != 'I' && c != 'A') {
      return Fail(at, i_, std::string(1, c) + " is written " + Example(c));
    }
    if ((c == 'E' || c == 'G' || c == 'D') && PeekUpper() == 'E') {
      std::size_t e = i_;
      ++i_;
      Number();
      return Fail(e, i_, "an exponent width (Ew.dEe) is not supported in FORMAT", DiagCode::FortranUnsupported);
    }
    node.span = f_.span(begin, i_);
    out.push_back(std::move(node));
    return true;
  }

  static std::string Example(char c) {
    switch (c) {
      case 'I': return "Iw or Iw.m (I5)";
      case 'A': return "A or Aw (A10)";
      default: return std::string(1, c) + "w.d (" + c + "12.4)";
    }
  }

  const LocatedText& f_;
  DiagnosticSink& diags_;
  std::size_t i_ = 0;
};

// The format with its repeat counts expanded; `reversion` is where format
// control goes back to when the format ends with items left.
struct Expanded {
  std::vector<const FormatNode*> nodes;
  std::size_t reversion = 0;
  bool too_long = false;
};

void Expand(const std::vector<FormatNode>& nodes, Expanded& out, bool top) {
  for (const FormatNode& n : nodes) {
    if (top && n.kind == FormatNode::Kind::Group) out.reversion = out.nodes.size();
    for (int r = 0; r < n.repeat && !out.too_long; ++r) {
      if (n.kind == FormatNode::Kind::Group) {
        Expand(n.children, out, false);
      } else {
        out.nodes.push_back(&n);
      }
      if (out.nodes.size() > kMaxExpandedFormat) out.too_long = true;
    }
  }
}

// The data descriptor `d` takes `item`: the op, or an error.
bool Take(const FormatNode& d, const OutputItem& item, std::vector<OutputOp>& ops, DiagnosticSink& diags) {
  std::string what = item.shown + (item.is_string ? " is a string" : std::string(" is ") + TypeName(item.type));
  const bool character = item.is_string || item.type == ValueType::Character;
  if (character || d.letter == 'A') {
    if (!character || d.letter != 'A') {
      diags.report(DiagCode::FortranSyntax, d.span,
                   what + "; " + (character ? "a CHARACTER value is written with A" : "A writes CHARACTER values only"))
          .notes.push_back(DiagNote{item.span, "the item"});
      return false;
    }
    if (item.is_string) {
      ops.push_back(OutputOp{OutputOp::Kind::Text, EditA(item.text, d.width)});
      return true;
    }
    OutputOp op;
    op.kind = OutputOp::Kind::Value;
    op.value = item.value;
    op.type = ValueType::Character;
    op.edit = Edit::A;
    op.width = d.width;
    ops.push_back(std::move(op));
    return true;
  }
  bool fits = d.letter == 'I' ? item.type == ValueType::Integer : item.type == ValueType::Real;
  if (!fits) {
    std::string need = item.type == ValueType::Logical ? "LOGICAL values need L, which intgrl does not support"
                       : d.letter == 'I'               ? "I writes INTEGER values"
                                                       : std::string(1, d.letter) + " writes REAL values";
    diags.report(item.type == ValueType::Logical ? DiagCode::FortranUnsupported : DiagCode::FortranSyntax, d.span,
                 what + "; " + need)
        .notes.push_back(DiagNote{item.span, "the item"});
    return false;
  }
  OutputOp op;
  op.kind = OutputOp::Kind::Value;
  op.value = item.value;
  op.type = item.type;
  op.width = d.width;
  op.digits = d.digits;
  switch (d.letter) {
    case 'I': op.edit = Edit::I; break;
    case 'F': op.edit = Edit::F; break;
    case 'E': op.edit = Edit::E; break;
    case 'D': op.edit = Edit::D; break;
    default: op.edit = Edit::G; break;
  }
  ops.push_back(std::move(op));
  return true;
}

OutputOp NewRecord() {
  OutputOp op;
  op.kind = OutputOp::Kind::NewRecord;
  return op;
}

bool HasData(const Expanded& e, std::size_t from) {
  for (std::size_t k = from; k < e.nodes.size(); ++k) {
    if (e.nodes[k]->kind == FormatNode::Kind::Data) return true;
  }
  return false;
}

}  // namespace

std::string EditA(const std::string& s, int width) {
  if (width == 0) return s;
  auto w = static_cast<std::size_t>(width);
  if (s.size() >= w) return s.substr(0, w);
  return std::string(w - s.size(), ' ') + s;
}

void LayOutList(const std::vector<OutputItem>& items, std::vector<OutputOp>& ops) {
  bool after_string = false;  // a CHARACTER value after a CHARACTER value gets no blank (gfortran)
  for (const OutputItem& item : items) {
    const bool character = item.is_string || item.type == ValueType::Character;
    if (!(character && after_string)) ops.push_back(OutputOp{OutputOp::Kind::Text, " "});
    if (item.is_string) {
      ops.push_back(OutputOp{OutputOp::Kind::Text, item.text});
    } else {
      OutputOp op;
      op.kind = OutputOp::Kind::Value;
      op.value = item.value;
      op.type = item.type;
      ops.push_back(std::move(op));
    }
    after_string = character;
  }
}

bool LayOutFormat(const LocatedText& format, const std::vector<OutputItem>& items, std::vector<OutputOp>& ops,
                  DiagnosticSink& diags) {
  std::vector<FormatNode> nodes;
  if (!FormatParser(format, diags).Parse(nodes)) return false;
  Expanded e;
  Expand(nodes, e, true);
  const SourceSpan whole = format.span(0, format.text.size());
  if (e.too_long) {
    diags.report(DiagCode::FortranUnsupported, whole,
                 "the FORMAT's repeat counts make more than " + std::to_string(kMaxExpandedFormat) + " descriptors");
    return false;
  }
  if (!items.empty() && !HasData(e, e.reversion)) {
    diags.report(DiagCode::FortranSyntax, whole,
                 "the output list has " + std::to_string(items.size()) +
                     " items, but the FORMAT has no data edit descriptor to write them with");
    return false;
  }
  std::size_t next = 0;  // the next item
  for (std::size_t pos = 0;; ++pos) {
    if (pos == e.nodes.size()) {
      if (next == items.size()) return true;
      ops.push_back(NewRecord());
      pos = e.reversion;
    }
    const FormatNode& n = *e.nodes[pos];
    switch (n.kind) {
      case FormatNode::Kind::Data:
        if (next == items.size()) return true;
        if (!Take(n, items[next++], ops, diags)) return false;
        break;
      case FormatNode::Kind::Text: ops.push_back(OutputOp{OutputOp::Kind::Text, n.text}); break;
      case FormatNode::Kind::Skip: {
        OutputOp op;
        op.kind = OutputOp::Kind::Skip;
        op.width = n.width;
        ops.push_back(std::move(op));
        break;
      }
      case FormatNode::Kind::Slash: ops.push_back(NewRecord()); break;
      case FormatNode::Kind::Group: break;  // expanded away
    }
  }
}

}  // namespace intgrl::lang::fst
