// Internal to lang/: the data and control cards (CONST, PARAM, INCON, TIMER,
// CONTRL, METHOD, PRINT, SAVE, OUTPUT, GRAPH, LABEL, TITLE).
#pragma once

#include "lang/ast.h"
#include "lang/card_reader.h"
#include "lang/diagnostic.h"

namespace intgrl::lang {

// `begin` is the offset in card.raw just after the card's keyword.
DataCard ParseDataCard(DataKind kind, const Card& card, std::size_t begin, DiagnosticSink& diags,
                       NStarReading reading = NStarReading::Increment);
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
// FINISH name=limit, ... (limit: a number or a name).
FinishCard ParseFinishCard(const Card& card, std::size_t begin, DiagnosticSink& diags);
// RELERR / ABSERR [name=]value, ...
ErrorBoundCard ParseErrorBoundCard(bool relative, const Card& card, std::size_t begin,
                                   DiagnosticSink& diags);

// PAGE XYPLOT, GROUP, HEIGHT=h, WIDTH=w (others: a warning). `output_count`
// is the number of output cards read so far in the deck.
PageCard ParsePageCard(const Card& card, std::size_t begin, std::size_t output_count,
                       DiagnosticSink& diags);
// PRTPLT X(Y1,Y2), Z(lo,hi,Y3), W
PrtpltCard ParsePrtpltCard(const Card& card, std::size_t begin, DiagnosticSink& diags);
// RENAME TIME=DISP, DELT=DELTX (the checker tests the names).
std::vector<RenameItem> ParseRenameCard(const Card& card, std::size_t begin, DiagnosticSink& diags);
// RANGE / PREPAR: NAME { ',' NAME }
NameListCard ParseNameListCard(const Card& card, std::size_t begin, DiagnosticSink& diags);

}  // namespace intgrl::lang
