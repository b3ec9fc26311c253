// Internal to lang/: the data and control cards (CONST, PARAM, INCON, TIMER,
// CONTRL, METHOD, PRINT, SAVE, OUTPUT, GRAPH, LABEL, TITLE).
#pragma once

#include "lang/ast.h"
#include "lang/card_reader.h"
#include "lang/diagnostic.h"

namespace intgrl::lang {

// `begin` is the offset in card.raw just after the card's keyword.
DataCard ParseDataCard(DataKind kind, const Card& card, std::size_t begin, DiagnosticSink& diags);
TimerCard ParseTimerCard(const Card& card, std::size_t begin, DiagnosticSink& diags);
MethodCard ParseMethodCard(const Card& card, std::size_t begin, DiagnosticSink& diags);
OutputCard ParseOutputCard(OutputKind kind, const Card& card, std::size_t begin,
                           DiagnosticSink& diags);
GraphCard ParseGraphCard(const Card& card, std::size_t begin, DiagnosticSink& diags);
LabelCard ParseLabelCard(const Card& card, std::size_t begin);
FunctionTable ParseFunctionCard(const Card& card, std::size_t begin, DiagnosticSink& diags);
// The header of a MACRO or PROCEDURE card: outs = NAME(ins).
struct BlockHeader {
  std::vector<Target> outputs;
  std::string name;
  SourceSpan name_span;
  std::vector<Target> inputs;
};
bool ParseBlockHeader(const Card& card, std::size_t begin, BlockHeader& header, DiagnosticSink& diags);

// FIXED I, J, M (also used for other name-list declarations).
std::vector<NameRef> ParseNameList(const Card& card, std::size_t begin, DiagnosticSink& diags);
std::string ParseTitleText(const Card& card, std::size_t begin);

}  // namespace intgrl::lang
