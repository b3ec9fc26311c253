#include "lang/expression_text.h"

#include "lang/card_reader.h"
#include "lang/parser_internal.h"

namespace intgrl::lang {

ExprPtr ParseExpressionText(const SourceFile& file, std::size_t begin, DiagnosticSink& diags) {
  std::string_view line = file.line(1);
  Card card;
  for (std::size_t i = 0; i < line.size(); ++i) {
    card.raw.text += line[i] == '\t' ? ' ' : line[i];
    card.raw.locs.push_back(SourceLoc{file.id(), 1, static_cast<std::uint32_t>(i + 1)});
  }
  card.raw.end_loc = SourceLoc{file.id(), 1, static_cast<std::uint32_t>(line.size() + 1)};
  std::size_t errors_before = diags.error_count();
  TokenCursor cur(card.Squeezed(std::min(begin, line.size())), diags);
  if (cur.at_end()) {
    cur.error(DiagCode::Syntax, "expected an expression, found end of text");
    return nullptr;
  }
  ExprPtr e = ParseExpression(cur);
  if (!cur.failed() && !cur.at_end()) {
    cur.error(DiagCode::Syntax, "expected the end of the expression, found '" + std::string(cur.peek().text) + "'");
  }
  if (cur.failed() || diags.error_count() > errors_before) return nullptr;
  return e;
}

}  // namespace intgrl::lang
