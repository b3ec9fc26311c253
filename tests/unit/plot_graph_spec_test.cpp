// GRAPH and LABEL cards -> GraphSpec: every option's meaning, the thesis's
// cards with their continuation lines, and the located warning for an
// unknown option.
#include <gtest/gtest.h>

#include "runtime/plot/graph_spec.h"
#include "tests/support/run_helpers.h"

namespace intgrl::testing {
namespace {

using runtime::GraphSpec;

// The model around the cards: every name the thesis's GRAPH cards use.
constexpr const char* kModel = R"(TITLE GRAPH CARDS
THCOM = 0.2
THDOT = INTGRL(0.0, 10.0*(THCOM-TH))
TH = INTGRL(0.0, THDOT)
THS = TH
F = TH
THERR = THCOM-TH
TX = THERR
METHOD RKSFX
TIMER FINTIM=1.0, DELT=0.01
SAVE 0.01, TH, THCOM, THS, F, THERR, TX
)";

struct Loaded {
  std::unique_ptr<Interpreter> in;
  lang::DiagnosticSink diags;
  std::vector<GraphSpec> graphs;
};

std::unique_ptr<Loaded> LoadCards(const std::string& cards, std::size_t run = 0) {
  auto l = std::make_unique<Loaded>();
  l->in = std::make_unique<Interpreter>();
  bool ok = l->in->LoadString("graphs.csmp", std::string(kModel) + cards);
  EXPECT_TRUE(ok) << l->in->RenderDiagnostics();
  if (ok) l->graphs = runtime::ReadGraphSpecs(l->in->listing(), run, l->diags);
  return l;
}

// Appendix B's live card, continuation lines and all (examples/thesis/appendix_b_*.csmp).
TEST(GraphSpec, TheThesisLiveCard) {
  auto l = LoadCards(R"(GRAPH (A,DE=TEK618) TIME(LE=8,UNIT='SEC') TH(LO=0.0,SC=.04,NI=8, ...
      UN='RAD') THCOM(AX=OMIT,LO=0.0,SC=0.04,NI=8,LI=4,UN='RAD') ...
      TX(LI=3)
LABEL (A) MU=0.3, K1=1000, DELTA=0.05, MUM=0.3, DELTAM=0.05, G1=1000
END
STOP
)");
  ASSERT_EQ(l->graphs.size(), 1u);
  EXPECT_TRUE(l->diags.all().empty());
  const GraphSpec& g = l->graphs[0];
  EXPECT_EQ(g.id, "A");
  EXPECT_EQ(g.x_name, "TIME");
  EXPECT_EQ(g.x_options.length_in, 8.0);
  EXPECT_EQ(g.x_options.unit, "SEC");
  ASSERT_EQ(g.y_axes.size(), 2u);  // TH (shared by THCOM) and TX
  EXPECT_EQ(g.y_axes[0].name, "TH");
  EXPECT_EQ(g.y_axes[0].options.low, 0.0);
  EXPECT_EQ(g.y_axes[0].options.scale, 0.04);
  EXPECT_EQ(g.y_axes[0].options.divisions, 8);
  EXPECT_EQ(g.y_axes[0].options.unit, "RAD");
  EXPECT_EQ(g.y_axes[1].name, "TX");
  EXPECT_FALSE(g.y_axes[1].options.low.has_value());
  ASSERT_EQ(g.curves.size(), 3u);
  EXPECT_EQ(g.curves[0].name, "TH");
  EXPECT_EQ(g.curves[0].line_style, 1);
  EXPECT_EQ(g.curves[0].axis, 0);
  EXPECT_EQ(g.curves[1].name, "THCOM");
  EXPECT_EQ(g.curves[1].line_style, 4);
  EXPECT_EQ(g.curves[1].axis, 0);
  EXPECT_EQ(g.curves[2].name, "TX");
  EXPECT_EQ(g.curves[2].line_style, 3);
  EXPECT_EQ(g.curves[2].axis, 1);
  ASSERT_EQ(g.caption.size(), 1u);
  EXPECT_EQ(g.caption[0], "MU=0.3, K1=1000, DELTA=0.05, MUM=0.3, DELTAM=0.05, G1=1000");
}

// The listing's switched-off cards, switched on: signed values, three axes,
// PO with two values, a bare DRAW, AX=LIN, and LABEL cards naming two graphs.
TEST(GraphSpec, TheThesisOtherCards) {
  auto l = LoadCards(R"(GRAPH (A,DE=TEK618) TIME(LE=8,UNIT='SEC') TH(LO=-.3,SC=.1,NI=6, ...
 UN='RAD') THCOM(AX=OMIT,LO=-.3,SC=0.1,NI=6,LI=4,UN='RAD') ...
 THERR(LO=-.3,SC=.1,NI=6,LI=2), TX(LI=3)
GRAPH (B,DE=TEK618) TH(LE=8,PO=2,4,AX=LIN,DRAW,UN=RAD) F(UN='LB')
LABEL (A,B) MU=0.25, K1=2.00, K2=0.05, DELTA=0.050
GRAPH (C,DE=TEK618) TIME(LE=8,UN='SEC') TH(LO=-.3,SC=.1,NI=6, ...
 LI=1,UN='RAD') THS(LO=-.3,SC=.1,NI=6,LI=2,UN='RAD') ...
 F(LO=-.3,SC=.1,NI=6,LI=4,UN='LB')
LABEL (C) TIME HISTORY
END
STOP
)");
  EXPECT_TRUE(l->diags.all().empty()) << l->diags.all().front().message;
  ASSERT_EQ(l->graphs.size(), 3u);
  const GraphSpec& a = l->graphs[0];
  ASSERT_EQ(a.y_axes.size(), 3u);  // TH+THCOM, THERR, TX
  EXPECT_EQ(a.y_axes[0].options.low, -0.3);
  EXPECT_EQ(a.y_axes[0].options.scale, 0.1);
  EXPECT_EQ(a.y_axes[0].options.divisions, 6);
  EXPECT_EQ(a.y_axes[1].name, "THERR");
  EXPECT_EQ(a.curves[2].line_style, 2);
  EXPECT_EQ(a.caption, std::vector<std::string>{"MU=0.25, K1=2.00, K2=0.05, DELTA=0.050"});
  const GraphSpec& b = l->graphs[1];
  EXPECT_EQ(b.x_name, "TH");
  EXPECT_EQ(b.x_options.unit, "RAD");
  EXPECT_EQ(b.x_options.length_in, 8.0);
  ASSERT_EQ(b.curves.size(), 1u);
  EXPECT_EQ(b.curves[0].name, "F");
  EXPECT_EQ(b.y_axes[0].options.unit, "LB");
  EXPECT_EQ(b.caption.size(), 1u);
  const GraphSpec& c = l->graphs[2];
  EXPECT_EQ(c.y_axes.size(), 3u);  // no AX=OMIT: each variable its own axis
  EXPECT_EQ(c.curves[2].line_style, 4);
  EXPECT_EQ(c.caption, std::vector<std::string>{"TIME HISTORY"});
}

TEST(GraphSpec, UnknownOptionsWarnAtTheirLocation) {
  auto l = LoadCards(R"(GRAPH (A,DE=TEK618,ZZ=1) TIME(LE=8) TH(LO=abc,QQ=2,NI=2.5) ...
      TX(AX=LOG)
END
STOP
)");
  ASSERT_EQ(l->graphs.size(), 1u);
  const auto& d = l->diags.all();
  ASSERT_EQ(d.size(), 5u);
  for (const lang::Diagnostic& w : d) {
    EXPECT_EQ(w.code, lang::DiagCode::GraphOption);
    EXPECT_EQ(w.severity, lang::Severity::Warning);
  }
  // Line 12 is the GRAPH card (after the 11 lines of kModel), line 13 its continuation.
  EXPECT_EQ(d[0].span.loc.line, 12u);
  EXPECT_EQ(d[0].span.loc.col, 20u);  // ZZ
  EXPECT_EQ(d[1].span.loc.col, 40u);  // LO=abc
  EXPECT_EQ(d[2].span.loc.col, 47u);  // QQ
  EXPECT_EQ(d[3].span.loc.col, 52u);  // NI=2.5 is not a whole number
  EXPECT_EQ(d[4].span.loc.line, 13u);
  EXPECT_EQ(d[4].span.loc.col, 10u);  // AX=LOG
  // The options that were understood still apply.
  EXPECT_EQ(l->graphs[0].x_options.length_in, 8.0);
  EXPECT_FALSE(l->graphs[0].y_axes[0].options.low.has_value());
}

TEST(GraphSpec, LabelWithoutIdsHeadsEveryGraphAndLaterCardsReplace) {
  // Blanks are insignificant on a GRAPH card, as everywhere in FORTRAN:
  // variables without options are separated by commas.
  auto l = LoadCards(R"(GRAPH (A) TIME, TH
GRAPH (B) TIME, TX
LABEL FIRST RUN
END
GRAPH (A) TIME, THCOM
LABEL (B) ONLY B
END
STOP
)", 1);
  ASSERT_EQ(l->graphs.size(), 2u);
  EXPECT_EQ(l->graphs[0].curves[0].name, "THCOM");  // run 2's card A replaced run 1's
  EXPECT_EQ(l->graphs[0].caption, std::vector<std::string>{"FIRST RUN"});
  EXPECT_EQ(l->graphs[1].caption, (std::vector<std::string>{"FIRST RUN", "ONLY B"}));
}

TEST(GraphSpec, VariablesGraphAndNeededVariables) {
  GraphSpec g = runtime::VariablesGraph("PLOT", {"TH", "TX"}, {"caption"});
  EXPECT_EQ(g.x_name, "TIME");
  ASSERT_EQ(g.curves.size(), 2u);
  EXPECT_EQ(g.curves[0].axis, runtime::kAutoAxis);
  auto l = LoadCards("GRAPH (A) TH, F\nEND\nSTOP\n");
  l->graphs.push_back(g);
  EXPECT_EQ(runtime::GraphVariables(l->graphs), (std::vector<std::string>{"TH", "TIME", "F", "TX"}));
}

}  // namespace
}  // namespace intgrl::testing
