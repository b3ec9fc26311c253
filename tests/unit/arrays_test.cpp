// Arrays (csmp-language.md 2.6, 4.4, 4.5, 6.1): STORAGE, subscripts in
// expressions and on the left of assignments (constant and computed, in
// NOSORT code, PROCEDUREs and DO loops), the array INTGRL form with every
// method, TABLE cards and their range forms across runs, element names on
// output cards, and the bounds checks at check time and at run time.
// Expected numbers are analytic (exp(-k t)) or worked by hand.
#include <cmath>
#include <cstdint>
#include <limits>
#include <string>

#include "tests/support/heat_listing.h"
#include "tests/support/run_helpers.h"

namespace intgrl::testing {
namespace {

// Three decoupled decays Y(i)' = -K(i) Y(i), Y(i)(0) = 1, by the array
// form: Y(i)(t) = exp(-K(i) t).
std::string Decays(const std::string& method) {
  return R"(TITLE THREE DECAYS
STORAGE K(3)
TABLE K(1)=1.0, K(2)=2.0, K(3)=0.5
TABLE IC(1-3)=3*1.0
FIXED I
NOSORT
      DO 10 I=1,3
      X(I) = -K(I)*Y(I)
   10 CONTINUE
SORT
Y=INTGRL(IC,X,3)
METHOD )" + method + R"(
RELERR 1.0E-9
ABSERR 1.0E-12
TIMER FINTIM=1.0, DELT=0.001, PRDEL=0.5
PRINT Y(1-3)
END
STOP
)";
}

class ArrayIntgrl : public ::testing::TestWithParam<const char*> {};

TEST_P(ArrayIntgrl, DecaysMatchExpForEveryMethod) {
  RunOutput out = RunText(Decays(GetParam()));
  ASSERT_TRUE(out.loaded) << out.diagnostics;
  ASSERT_EQ(out.status, runtime::RunStatus::Ok) << out.diagnostics;
  const runtime::Series& s = out.runs.front();
  // The fixed-step methods with DELT = 0.001: RECT is first order, ADAMS,
  // TRAPZ and SIMP second; the variable-step ones follow RELERR/ABSERR.
  std::string m = GetParam();
  double tol = m == "RECT" ? 2e-3 : (m == "ADAMS" || m == "TRAPZ" || m == "SIMP") ? 1e-5 : 1e-7;
  if (m == "STIFF" || m == "CVODE" || m == "CVODEADAMS") tol = 1e-6;
  const double k[3] = {1.0, 2.0, 0.5};
  for (int i = 0; i < 3; ++i) {
    std::string y = "Y(" + std::to_string(i + 1) + ")";
    EXPECT_NEAR(Last(s, y), std::exp(-k[i]), tol) << y;
    EXPECT_NEAR(ValueAt(s, y, 0.5), std::exp(-k[i] * 0.5), tol) << y;
  }
}

INSTANTIATE_TEST_SUITE_P(Methods, ArrayIntgrl,
                         ::testing::Values("RECT", "TRAPZ", "ADAMS", "SIMP", "RKSFX", "RKSDP", "RK5",
                                           "RKS", "MILNE", "STIFF", "CVODE", "CVODEADAMS"));

TEST(ArrayIntgrl, StatesAreContiguousSlotsInElementOrder) {
  Interpreter in;
  ASSERT_TRUE(in.LoadString("d.csmp", Decays("RKS"))) << in.RenderDiagnostics();
  const runtime::Program& p = in.program();
  ASSERT_EQ(p.state_count, 3u);
  EXPECT_EQ(p.find("Y(1)"), 0u);
  EXPECT_EQ(p.find("Y(2)"), 1u);
  EXPECT_EQ(p.find("Y(3)"), 2u);
  // IC and X are arrays too, each in consecutive slots.
  EXPECT_EQ(p.find("X(2)"), p.find("X(1)") + 1);
  EXPECT_EQ(p.find("IC(3)"), p.find("IC(1)") + 2);
}

// The IC array set in INITIAL by a DO loop, the rates by a PROCEDURE with a
// DO loop; a scalar INTGRL beside the array one. Y(i)(t) = i*exp(-t),
// Z(t) = 2 - exp(-t)... written as Z' = Y(1), Z(0) = 0: Z = 1 - exp(-t).
// A PROCEDURE whose header names whole arrays (Y, made by the array INTGRL;
// YD, its derivatives) reads and sets all their elements: no message 130
// for Y. The body has a DO loop, an arithmetic-IF loop and GO TO. By hand,
// RECT with DELT = 0.5 halves every Y(i) per step: Y = (1,2,3)*0.5**n, so
// S = 6, 3, 1.5; NEG = +1 while S > 5 (arithmetic IF on S-5), else -1; the
// loop `20 N=N+1 / IF (N-3) 20,30,30` leaves N = 3.
TEST(ArrayIntgrl, ProcedureHeaderNamesWholeArrays) {
  Interpreter in;
  ASSERT_TRUE(in.LoadString("test.csmp", R"(STORAGE IC(3)
TABLE IC(1-3)=1.0,2.0,3.0
FIXED I,N
      Y=INTGRL(IC,YD,3)
PROCEDURE YD,S,NEG=DERS(Y)
      S=0.0
      DO 10 I=1,3
         YD(I)=-Y(I)
         S=S+Y(I)
   10 CONTINUE
      N=0
   20 N=N+1
      IF (N-3) 20,30,30
   30 IF (S-5.0) 40,40,50
   40 NEG=-1.0
      GO TO 60
   50 NEG=1.0
   60 CONTINUE
ENDPRO
TIMER FINTIM=1.0, PRDEL=0.5, DELT=0.5
METHOD RECT
PRINT Y(1-3),S,NEG,N
END
STOP
)")) << in.RenderDiagnostics();
  for (const lang::Diagnostic& d : in.diagnostics().all()) {
    EXPECT_NE(d.code, lang::DiagCode::UndefinedName) << in.RenderDiagnostics();
  }
  runtime::SeriesRecorder recorder;
  ASSERT_EQ(in.Run(recorder), runtime::RunStatus::Ok) << in.RenderDiagnostics();
  const runtime::Series& s = recorder.runs().front();
  const double expected_s[] = {6.0, 3.0, 1.5}, expected_neg[] = {1.0, -1.0, -1.0};
  ASSERT_EQ(s.rows.size(), 3u);
  for (std::size_t r = 0; r < 3; ++r) {
    EXPECT_DOUBLE_EQ(s.rows[r][s.column("Y(3)")], 3.0 * std::pow(0.5, static_cast<double>(r)));
    EXPECT_DOUBLE_EQ(s.rows[r][s.column("S")], expected_s[r]);
    EXPECT_DOUBLE_EQ(s.rows[r][s.column("NEG")], expected_neg[r]);
    EXPECT_DOUBLE_EQ(s.rows[r][s.column("N")], 3.0);
  }
}

TEST(ArrayIntgrl, ProcedureWithDoLoopAndInitialDoLoopForTheIcs) {
  RunOutput out = RunText(R"(STORAGE YIC(4)
FIXED I, J
INITIAL
NOSORT
      DO 5 J=1,4
      YIC(J) = J
    5 CONTINUE
DYNAMIC
PROCEDURE R=RATES(Y)
      DO 20 I=1,4
      R(I) = -Y(I)
   20 CONTINUE
ENDPRO
Y=INTGRL(YIC,R,4)
Z=INTGRL(0.0, Y(1))
METHOD RK5
TIMER FINTIM=2.0, DELT=0.01, PRDEL=1.0
PRINT Y(1-4), Z
END
STOP
)");
  ASSERT_TRUE(out.loaded) << out.diagnostics;
  ASSERT_EQ(out.status, runtime::RunStatus::Ok) << out.diagnostics;
  const runtime::Series& s = out.runs.front();
  for (int i = 1; i <= 4; ++i) {
    EXPECT_NEAR(Last(s, "Y(" + std::to_string(i) + ")"), i * std::exp(-2.0), 1e-9);
  }
  EXPECT_NEAR(Last(s, "Z"), 1.0 - std::exp(-2.0), 1e-9);
}

// A scalar IC: every element starts there. Y(i)' = 1, Y(i)(0) = 5.
TEST(ArrayIntgrl, ScalarInitialCondition) {
  RunOutput out = RunText(R"(STORAGE ONE(2)
TABLE ONE(1-2)=2*1.0
Y=INTGRL(5.0,ONE,2)
METHOD RECT
TIMER FINTIM=1.0, DELT=0.25, PRDEL=1.0
PRINT Y(1), Y(2)
END
STOP
)");
  ASSERT_TRUE(out.loaded) << out.diagnostics;
  ASSERT_EQ(out.status, runtime::RunStatus::Ok) << out.diagnostics;
  EXPECT_DOUBLE_EQ(Last(out.runs.front(), "Y(1)"), 6.0);
  EXPECT_DOUBLE_EQ(Last(out.runs.front(), "Y(2)"), 6.0);
}

// Constant and computed subscripts, on both sides, in sorted and NOSORT
// code, with FIXED (integer) arrays; all worked by hand. The TIME 0 row is
// the first evaluation: the sorted section, then the NOSORT block once.
TEST(Subscripts, ConstantAndComputedOnBothSides) {
  RunOutput out = RunText(R"(STORAGE A(5), N(3)
FIXED N, I, J
TABLE A(1)=1.5, A(2-4)=2.,3.,4., A(5)=10.
B = A(2) + A(5)
NOSORT
      J = 3
      N(1) = 7.9
      N(J) = A(5) / 4.
      DO 30 I=1,4
      A(I+1) = A(I+1) + A(I)
   30 CONTINUE
      S = N(1) + N(3)
TIMER FINTIM=1.0, DELT=1.0, PRDEL=1.0
METHOD RECT
PRINT B, A(1-5), N(1-3), S
END
STOP
)");
  ASSERT_TRUE(out.loaded) << out.diagnostics;
  ASSERT_EQ(out.status, runtime::RunStatus::Ok) << out.diagnostics;
  const runtime::Series& s = out.runs.front();
  auto first = [&](const char* name) { return s.rows.front()[s.column(name)]; };
  // Running sums of 1.5, 2, 3, 4, 10: 1.5, 3.5, 6.5, 10.5, 20.5.
  EXPECT_DOUBLE_EQ(first("A(1)"), 1.5);
  EXPECT_DOUBLE_EQ(first("A(3)"), 6.5);
  EXPECT_DOUBLE_EQ(first("A(5)"), 20.5);
  EXPECT_DOUBLE_EQ(first("N(1)"), 7.0);  // 7.9 stored into an integer
  EXPECT_DOUBLE_EQ(first("N(3)"), 2.0);  // 10./4. = 2.5 stored into an integer
  EXPECT_DOUBLE_EQ(first("N(2)"), 0.0);
  EXPECT_DOUBLE_EQ(first("S"), 9.0);
  EXPECT_DOUBLE_EQ(first("B"), 12.0);    // 2 + 10: the sorted section runs first
}

TEST(Subscripts, ConstantOutOfRangeIsReportedWhereItStands) {
  Interpreter in;
  EXPECT_FALSE(in.LoadString("m.csmp", "STORAGE A(3)\nB = A(4) + 1.\nTIMER FINTIM=1.\nEND\n"));
  std::string d = in.RenderDiagnostics();
  EXPECT_TRUE(Has(d, "m.csmp:2:7: error[E1060]: subscript 4 is outside A(1-3)")) << d;
  EXPECT_TRUE(Has(d, "m.csmp:1:9: note: where its size is given")) << d;
}

TEST(Subscripts, ConstantOutOfRangeOnTheLeft) {
  Interpreter in;
  EXPECT_FALSE(in.LoadString("m.csmp", "STORAGE A(3)\nNOSORT\nA(0) = 1.\nTIMER FINTIM=1.\nEND\n"));
  EXPECT_TRUE(Has(in.RenderDiagnostics(), "m.csmp:3:3: error[E1060]: subscript 0 is outside A(1-3)"))
      << in.RenderDiagnostics();
}

// A computed subscript outside the array stops the run with the statement,
// TIME and run number.
TEST(Subscripts, ComputedOutOfRangeStopsTheRunWithStatementTimeAndRun) {
  RunOutput out = RunText(R"(STORAGE A(3)
FIXED I
NOSORT
I = 1 + TIME
B = A(I)
TIMER FINTIM=5.0, DELT=0.5, PRDEL=0.5
METHOD RECT
PRINT B
END
TIMER FINTIM=1.0
END
STOP
)");
  ASSERT_TRUE(out.loaded) << out.diagnostics;
  EXPECT_EQ(out.status, runtime::RunStatus::RuntimeError);
  // I = 4 first at TIME = 3.
  EXPECT_TRUE(Has(out.diagnostics, "test.csmp:5:1: error[E1060]: subscript 4 is outside its array, "
                                   "in B=A(I), at TIME = 3 in run 1; the run stops"))
      << out.diagnostics;
}

TEST(Subscripts, ComputedOutOfRangeOnTheLeftStopsTheRun) {
  RunOutput out = RunText(R"(STORAGE A(3)
FIXED I
NOSORT
      DO 10 I=1,4
      A(I) = I
   10 CONTINUE
TIMER FINTIM=1.0, DELT=0.5, PRDEL=0.5
PRINT A(1-3)
END
STOP
)");
  ASSERT_TRUE(out.loaded) << out.diagnostics;
  EXPECT_EQ(out.status, runtime::RunStatus::RuntimeError);
  EXPECT_TRUE(Has(out.diagnostics, "error[E1060]: subscript 4 is outside its array, in A(I)=I, at "
                                   "TIME = 0 in run 1"))
      << out.diagnostics;
}

TEST(Subscripts, ArrayWithoutSubscriptAndUndeclaredArrayAreErrors) {
  Interpreter a;
  EXPECT_FALSE(a.LoadString("m.csmp", "STORAGE A(3)\nB = A + 1.\nTIMER FINTIM=1.\nEND\n"));
  EXPECT_TRUE(Has(a.RenderDiagnostics(), "m.csmp:2:5: error[E1062]: A is an array; name one element, A(I)"))
      << a.RenderDiagnostics();
  Interpreter b;
  EXPECT_FALSE(b.LoadString("m.csmp", "NOSORT\nQ(2) = 1.\nTIMER FINTIM=1.\nEND\n"));
  EXPECT_TRUE(Has(b.RenderDiagnostics(), "m.csmp:2:1: error[E1062]: Q is not an array"))
      << b.RenderDiagnostics();
}

// TABLE: the element form, the ranges with n*v and with a list; a second
// run (after END) with a new TABLE changes only what it names.
TEST(Table, RangeFormsAndANewTableForTheNextRun) {
  RunOutput out = RunText(R"(STORAGE C(5)
TABLE C(1-5)=5*2.0
TABLE C(2-4)=1.,2.,3.
S = C(1) + 10.*C(2) + 100.*C(3) + 1000.*C(4) + 10000.*C(5)
TIMER FINTIM=1.0, DELT=1.0, PRDEL=1.0
PRINT S, C(1-5)
END
TABLE C(5)=7.0, C(1)=-1.
END
STOP
)");
  ASSERT_TRUE(out.loaded) << out.diagnostics;
  ASSERT_EQ(out.status, runtime::RunStatus::Ok) << out.diagnostics;
  ASSERT_EQ(out.runs.size(), 2u);
  EXPECT_DOUBLE_EQ(Last(out.runs[0], "S"), 2.0 + 10.0 + 200.0 + 3000.0 + 20000.0);
  EXPECT_DOUBLE_EQ(Last(out.runs[1], "S"), -1.0 + 10.0 + 200.0 + 3000.0 + 70000.0);
}

// A TABLE-driven family of decays: each run gives new rates; the states
// start again at their ICs.
TEST(Table, DrivesAFamilyOfRuns) {
  RunOutput out = RunText(R"(STORAGE K(2)
TABLE K(1-2)=1.0,2.0, IC(1-2)=2*1.0
PROCEDURE X=RATES(Y,K)
      X(1) = -K(1)*Y(1)
      X(2) = -K(2)*Y(2)
ENDPRO
Y=INTGRL(IC,X,2)
METHOD RK5
TIMER FINTIM=1.0, DELT=0.01, PRDEL=0.5
PRINT Y(1-2)
END
TABLE K(1)=3.0
END
TABLE K(2)=0.25
END
STOP
)");
  ASSERT_TRUE(out.loaded) << out.diagnostics;
  ASSERT_EQ(out.status, runtime::RunStatus::Ok) << out.diagnostics;
  ASSERT_EQ(out.runs.size(), 3u);
  const double k1[3] = {1.0, 3.0, 3.0}, k2[3] = {2.0, 2.0, 0.25};
  for (int r = 0; r < 3; ++r) {
    EXPECT_NEAR(Last(out.runs[r], "Y(1)"), std::exp(-k1[r]), 1e-9) << "run " << r + 1;
    EXPECT_NEAR(Last(out.runs[r], "Y(2)"), std::exp(-k2[r]), 1e-9) << "run " << r + 1;
  }
}

TEST(Table, ErrorsAreMessage107WithTheirLocation) {
  Interpreter a;
  EXPECT_FALSE(a.LoadString("m.csmp", "STORAGE C(5)\nTABLE C(2-4)=1.,2.\nB=C(1)\nTIMER FINTIM=1.\nEND\n"));
  EXPECT_TRUE(Has(a.RenderDiagnostics(), "m.csmp:2:7: error[E0107]: 3 elements but 2 values"))
      << a.RenderDiagnostics();
  Interpreter b;
  EXPECT_FALSE(b.LoadString("m.csmp", "STORAGE C(5)\nTABLE C(6)=1.\nB=C(1)\nTIMER FINTIM=1.\nEND\n"));
  EXPECT_TRUE(Has(b.RenderDiagnostics(), "m.csmp:2:7: error[E1060]: subscript 6 is outside C(1-5)"))
      << b.RenderDiagnostics();
  Interpreter c;
  EXPECT_FALSE(c.LoadString("m.csmp", "TABLE D(1)=1.\nB=1.\nTIMER FINTIM=1.\nEND\n"));
  EXPECT_TRUE(Has(c.RenderDiagnostics(), "m.csmp:1:7: error[E1062]: D is not an array"))
      << c.RenderDiagnostics();
}

TEST(Storage, BadDeclarationsAreReported) {
  Interpreter a;
  EXPECT_FALSE(a.LoadString("m.csmp", "STORAGE A(0)\nB=1.\nTIMER FINTIM=1.\nEND\n"));
  EXPECT_TRUE(Has(a.RenderDiagnostics(), "m.csmp:1:9: error[E1061]")) << a.RenderDiagnostics();
  Interpreter b;
  EXPECT_FALSE(b.LoadString("m.csmp", "STORAGE A(2)\nTABLE IC(1-2)=2*0.\nA=INTGRL(IC,X,3)\nTIMER FINTIM=1.\nEND\n"));
  EXPECT_TRUE(Has(b.RenderDiagnostics(), "m.csmp:3:1: error[E1061]: A has 2 elements, not 3"))
      << b.RenderDiagnostics();
}

// Message 138 is about the names a listing writes: ABC(10) is an element
// of ABC, whose name has 3 characters, not a 7-character name. An array
// whose own name is too long is reported once, at its declaration.
TEST(Storage, ElementNamesAreNotCheckedAsSymbolicNames) {
  Interpreter a;
  EXPECT_TRUE(a.LoadString("m.csmp", "STORAGE ABC(10)\nABC(10) = 1.0\nY = ABC(10)\n"
                                     "TIMER FINTIM=1.0, DELT=0.5\nPRINT Y\nEND\n"))
      << a.RenderDiagnostics();
  Interpreter b;
  EXPECT_FALSE(b.LoadString("m.csmp", "STORAGE ABCDEFG(12)\nABCDEFG(10) = 1.0\nY = ABCDEFG(10)\n"
                                      "TIMER FINTIM=1.0, DELT=0.5\nPRINT Y\nEND\n"));
  int reports = 0;
  for (const lang::Diagnostic& d : b.diagnostics().all()) {
    if (d.code != lang::DiagCode::NameTooLong) continue;
    ++reports;
    EXPECT_EQ(d.span.loc.line, 1u);
    EXPECT_EQ(d.span.loc.col, 9u);
  }
  EXPECT_EQ(reports, 1) << b.RenderDiagnostics();
}

// Element names C(3) on PRINT, OUTPUT, PRTPLT, RANGE and SAVE cards, and in
// the recorded columns.
TEST(Output, ElementsAndRangesOnEveryOutputCard) {
  Interpreter in;
  ASSERT_TRUE(in.LoadString("m.csmp", R"(STORAGE C(4)
TABLE C(1-4)=1.,2.,3.,4.
PRINT C(1-3), C(4)
OUTPUT C(2)
PRTPLT C(3)(C(1))
RANGE C(4), C(1-2)
TIMER FINTIM=1.0, DELT=0.5, PRDEL=0.5, OUTDEL=0.5
B=1.
END
STOP
)")) << in.RenderDiagnostics();
  const lang::RunDeck& deck = in.listing().runs.front();
  ASSERT_EQ(deck.outputs.size(), 2u);
  ASSERT_EQ(deck.outputs[0].names.size(), 4u);
  EXPECT_EQ(deck.outputs[0].names[1].name, "C(2)");
  EXPECT_EQ(deck.outputs[1].names[0].name, "C(2)");
  ASSERT_EQ(deck.prtplts.front().items.size(), 1u);
  EXPECT_EQ(deck.prtplts.front().items[0].variable.name, "C(3)");
  EXPECT_EQ(deck.prtplts.front().items[0].beside[0].name, "C(1)");
  ASSERT_EQ(deck.ranges.front().names.size(), 3u);
  EXPECT_EQ(deck.ranges.front().names[2].name, "C(2)");
}

TEST(Output, ElementOutsideTheArrayOnAPrintCard) {
  Interpreter in;
  EXPECT_FALSE(in.LoadString("m.csmp", "STORAGE C(4)\nB=C(1)\nTIMER FINTIM=1.\nPRINT B, C(3-5)\nEND\n"));
  EXPECT_TRUE(Has(in.RenderDiagnostics(), "m.csmp:4:10: error[E1060]: subscript 5 is outside C(1-4)"))
      << in.RenderDiagnostics();
}

// ---- large arrays: the sort and the diagnostics over 100,000 elements ----

// A PROCEDURE sets every element of a 100,000-element array; a statement
// written before it reads the last and the first: the sort puts it after
// the PROCEDURE. By hand: A(I) = 0.5*I, so Y = 50000 + 0.5.
TEST(LargeArrays, AReadOfOneElementIsSortedAfterTheProcedureThatSetsThemAll) {
  RunOutput out = RunText(R"(STORAGE A(100000)
FIXED I
Y = A(100000) + A(1)
PROCEDURE A=FILL(X)
      DO 10 I=1,100000
      A(I) = X*I
   10 CONTINUE
ENDPRO
X = 0.5
TIMER FINTIM=1., DELT=1., PRDEL=1.
PRINT Y, A(77777)
END
)");
  ASSERT_TRUE(out.loaded) << out.diagnostics;
  ASSERT_EQ(out.status, runtime::RunStatus::Ok) << out.diagnostics;
  EXPECT_EQ(Last(out.runs.front(), "Y"), 50000.5);
  EXPECT_EQ(Last(out.runs.front(), "A(77777)"), 38888.5);
}

// The algebraic loop through one element of 100,000 names that element,
// and a constant subscript past the end is located at the subscript.
TEST(LargeArrays, DiagnosticsNameTheElementAmongAHundredThousand) {
  const std::string procedure = R"(STORAGE A(100000)
FIXED I
PROCEDURE A=FILL(Y)
      DO 10 I=1,100000
      A(I) = Y*I
   10 CONTINUE
ENDPRO
)";
  Interpreter loop;
  EXPECT_FALSE(loop.LoadString("m.csmp", procedure + "Y = A(77777) + 1.\nTIMER FINTIM=1.\nEND\n"));
  std::string d = loop.RenderDiagnostics();
  EXPECT_TRUE(Has(d, "m.csmp:3:1: error[E0136]: algebraic loop: A(77777) -> Y -> A(77777)")) << d;
  EXPECT_TRUE(Has(d, "m.csmp:8:1: note: in the loop: Y=A(77777)+1.")) << d;
  Interpreter past;
  EXPECT_FALSE(past.LoadString("m.csmp", procedure + "Y = 1.\nZ = A(100001)\nTIMER FINTIM=1.\nEND\n"));
  d = past.RenderDiagnostics();
  EXPECT_TRUE(Has(d, "m.csmp:9:7: error[E1060]: subscript 100001 is outside A(1-100000)")) << d;
}

// Neither the symbols nor the slots keep an element's name: they make it
// from the array and the index (CheckedModel::symbol_name,
// Program::slot_name). Every name of the heat listing's three arrays of
// 100,000, through every carry (9 -> 10, 99999 -> 100000), is the name
// std::to_string makes, in its symbol and its slot.
TEST(LargeArrays, EveryElementsNameIsItsIndexInDecimal) {
  Interpreter heat;
  ASSERT_TRUE(heat.LoadString("heat.csmp", HeatListing(100000))) << heat.RenderDiagnostics();
  const lang::CheckedModel& m = heat.model();
  ASSERT_EQ(m.arrays.size(), 3u);
  for (const lang::ArrayInfo& a : m.arrays) {
    ASSERT_EQ(a.length, 100000);
    for (int k = 1; k <= a.length; ++k) {
      const std::string name = a.name + "(" + std::to_string(k) + ")";
      ASSERT_EQ(m.symbol_name(a.first + k - 1), name);
      ASSERT_EQ(heat.program().slot_name(heat.program().find(name)), name);
    }
  }
}

// The checker's symbol index and the program's slot table keep no entry for
// most elements (lang/element_name.h): the name of each element still finds
// its own symbol and its own slot, which carries the name, and a name that
// is no element finds nothing. The heat listing's three arrays of 100,000
// are consecutive slots. In the small listing Y(1-3) are the states (the
// first slots) and Y(4), Y(5) come after the other variables, so they are
// not k - 1 slots after Y(1) and are found by entries of their own.
TEST(LargeArrays, EveryElementIsFoundByItsNameWithoutAnEntryPerElement) {
  Interpreter heat;
  ASSERT_TRUE(heat.LoadString("heat.csmp", HeatListing(100000))) << heat.RenderDiagnostics();
  const runtime::Program& p = heat.program();
  const lang::CheckedModel& m = heat.model();
  for (const char* array : {"U", "UDOT", "UIC"}) {
    for (long k : {1L, 2L, 77777L, 99999L, 100000L}) {
      const std::string name = std::string(array) + "(" + std::to_string(k) + ")";
      const std::uint32_t slot = p.find(name);
      ASSERT_LT(slot, p.slots.size()) << name;
      EXPECT_EQ(p.slot_name(slot), name);
      const int id = m.find(name);
      ASSERT_GE(id, 0) << name;
      EXPECT_EQ(m.symbol_name(id), name);
    }
  }
  // U(k) is state k - 1 (the array INTGRL's integrators in order).
  EXPECT_EQ(p.find("U(77777)"), 77776u);
  for (const char* none : {"U(0)", "U(100001)", "U(01)", "U(1", "U()", "(1)", "V(1)", "U(-1)"}) {
    EXPECT_EQ(p.find(none), std::numeric_limits<std::uint32_t>::max()) << none;
    EXPECT_EQ(m.find(none), -1) << none;
  }
  EXPECT_LT(p.slot_of.size(), 100u);  // not 300,000 names
  // Nor do the slots and symbols keep their names (Program::slot_name and
  // CheckedModel::symbol_name make them): the three arrays are three runs of
  // consecutive slots, a slot is 8 bytes (40 with a std::string) and a
  // symbol 40 (72).
  EXPECT_LT(p.names.size(), 100u);
  EXPECT_EQ(p.element_runs.size(), 3u);
  EXPECT_LE(sizeof(runtime::SlotInfo), 8u);
  EXPECT_LT(m.names.size(), 100u);
  EXPECT_LE(sizeof(lang::Symbol), 40u);
  EXPECT_LT(m.symbol_index.size(), 100u);

  const std::string listing = R"(STORAGE Y(5)
TABLE IC(1-3)=3*1.0
Y(4) = 2.0
Y(5) = Y(1) + Y(4)
X(1) = 1.0
X(2) = 2.0
X(3) = 3.0
Y=INTGRL(IC,X,3)
TIMER FINTIM=1.0, DELT=0.5, PRDEL=0.5
PRINT Y(1-5)
END
)";
  Interpreter small;
  ASSERT_TRUE(small.LoadString("m.csmp", listing)) << small.RenderDiagnostics();
  const runtime::Program& q = small.program();
  for (std::uint32_t k = 1; k <= 5; ++k) {
    const std::string name = "Y(" + std::to_string(k) + ")";
    const std::uint32_t slot = q.find(name);
    ASSERT_LT(slot, q.slots.size()) << name;
    EXPECT_EQ(q.slot_name(slot), name);
    if (k <= 3) {
      EXPECT_EQ(slot, k - 1);
    }
  }
  EXPECT_NE(q.find("Y(4)"), q.find("Y(1)") + 3);
  // The run prints them by those names: Y(k) = 1 + k t, Y(5) = Y(1) + 2.
  RunOutput out = RunText(listing);
  ASSERT_EQ(out.status, runtime::RunStatus::Ok) << out.diagnostics;
  for (int k = 1; k <= 3; ++k) EXPECT_EQ(Last(out.runs.front(), "Y(" + std::to_string(k) + ")"), 1.0 + k);
  EXPECT_EQ(Last(out.runs.front(), "Y(4)"), 2.0);
  EXPECT_EQ(Last(out.runs.front(), "Y(5)"), 4.0);
}

}  // namespace
}  // namespace intgrl::testing
