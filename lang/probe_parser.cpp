// Probes: an expression from the command line as a statement of the model.
#include "lang/probe_parser.h"

#include <fmt/format.h>

#include "lang/statement_parser.h"

namespace intgrl::lang {
namespace {

// The card `name=EXPR`: the expression's characters keep their place in the
// probe's source file; `name=` is located at its first column.
Card ProbeCard(const std::string& name, const SourceFile& file) {
  Card card;
  const std::string prefix = name + "=";
  const SourceLoc first{file.id(), 1, 1};
  card.raw.text = prefix;
  card.raw.locs.assign(prefix.size(), first);
  const std::string_view text = file.line(1);
  for (std::size_t i = 0; i < text.size(); ++i) {
    card.raw.text += text[i] == '\t' ? ' ' : text[i];
    card.raw.locs.push_back(SourceLoc{file.id(), 1, static_cast<std::uint32_t>(i + 1)});
  }
  card.raw.end_loc = SourceLoc{file.id(), 1, static_cast<std::uint32_t>(text.size() + 1)};
  card.first_word = name;
  card.after_first_word = name.size();
  return card;
}

// The segment evaluated at every derivative evaluation: DERIVATIVE if the
// deck has one, else DYNAMIC (CSMP III, or DSL/VS without DERIVATIVE).
Segment& DerivativeSegment(Listing& listing) {
  return listing.segment(listing.has_derivative ? SegmentKind::Derivative : SegmentKind::Dynamic);
}

}  // namespace

std::string ProbeName(std::size_t k) { return fmt::format("ZZT{:03}", k + 1); }

bool AddProbe(Listing& listing, const Probe& probe, const SourceManager& sources, DiagnosticSink& diags) {
  const SourceFile& file = *sources.file(probe.file_id);
  const SourceSpan whole{SourceLoc{file.id(), 1, 1}, static_cast<std::uint32_t>(std::max<std::size_t>(1, file.line(1).size()))};
  if (file.line(1).find_first_not_of(" \t") == std::string_view::npos) {
    diags.report(DiagCode::Syntax, whole, "the expression is empty");
    return false;
  }
  const std::size_t before = diags.error_count();
  ParsedStatement ps = ParseStatementCard(ProbeCard(probe.name, file), diags);
  if (ps.kind != ParsedStatement::Kind::Statement || ps.stmt->kind != StmtKind::Assign ||
      diags.error_count() != before) {
    if (diags.error_count() == before) diags.report(DiagCode::Syntax, whole, "this is not an expression");
    return false;
  }
  Segment& segment = DerivativeSegment(listing);
  segment.present = true;
  if (segment.sections.empty()) segment.sections.push_back(Section{true, whole, {}});
  segment.sections.back().statements.push_back(std::move(ps.stmt));
  return true;
}

}  // namespace intgrl::lang
