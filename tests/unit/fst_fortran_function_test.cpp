// FORTRAN FUNCTION subprograms in FST listings (lang/fst/inline_functions.cpp,
// docs/fst.md): referenced from the model's statements and from other
// subprograms, DEFINE_FUNCTION. The expected numbers are worked out by hand
// in the comments: EUDRIV is Euler, so a state after n steps is a product.
#include <cstring>

#include "runtime/eval/jit.h"
#include "tests/support/fst_run.h"

namespace intgrl::testing {
namespace {

using lang::DiagCode;

// Every kind of FUNCTION and reference:
//   X' = RATE(X, A) = -X/2 from X = 1: X(t) = 0.5^t (a REAL FUNCTION inside
//     INTGRL, so its copy is sorted before the integrator's input);
//   SQ = SQUARE(X + 1.) = (X + 1)^2, implicitly REAL, an expression argument;
//   HALF = KOUNT(7.9) + 0.5: an INTEGER FUNCTION, KOUNT = 7, so 7.5;
//   S = ASUM(W, N) = 1 + 2 + 4 = 7: an array passed whole;
//   T = TOTAL(3) = 1 + 4 + 9 = 14: SQUARE referenced on a DO loop's last
//     statement, which carries its statement number;
//   L = LIMIT(...) = 42: the file's LIMIT wins over the intrinsic;
//   PICK: Y = 1 while BIG(X) (a LOGICAL FUNCTION, X > 0.3: TIME 0 and 1),
//     else the ELSE IF calls COUNT(C), which counts C up by reference, and
//     Y = 2. COUNT runs only when its ELSE IF is reached: C prints 0, 0, 1, 2
//     (it would be 1, 2, 3, 4 were it evaluated before the IF).
constexpr const char* kFunctions = R"(DEFINE_FUNCTION RATE(INPUT, INPUT)
DEFINE_FUNCTION ASUM(INPUT_ARRAY, INTEGER_INPUT)
DEFINE_CALL PICK(INPUT, INPUT, OUTPUT)
ARRAY W(1:N)
ARRAY_SIZE N=3
TITLE functions
TIMER STTIME = 0.; FINTIM = 3.; DELT = 1.; PRDEL = 1.
TRANSLATION_GENERAL DRIVER='EUDRIV'
INCON XI = 1.
PARAM A = 2.; C = 0.
PARAM W(1) = 1.; W(2) = 2.; W(3) = 4.
PRINT X, SQ, HALF, S, T, L, C, Y
DYNAMIC
   X = INTGRL(XI, RATE(X, A))
   SQ = SQUARE(X + 1.)
   HALF = KOUNT(7.9) + 0.5
   S = ASUM(W, N)
   T = TOTAL(3)
   L = LIMIT(0., 1., 5.)
   CALL PICK(X, C, Y)
END
STOP
      REAL FUNCTION RATE(X, A)
      RATE = -X / A
      END
      FUNCTION SQUARE(Y)
      SQUARE = Y * Y
      END
      INTEGER FUNCTION KOUNT(Z)
      KOUNT = Z
      END
      REAL FUNCTION ASUM(A, N)
      INTEGER N, I
      REAL A(N)
      ASUM = 0.
      DO 10 I = 1, N
         ASUM = ASUM + A(I)
   10 CONTINUE
      END
      REAL FUNCTION TOTAL(N)
      INTEGER N, I
      TOTAL = 0.
      DO 20 I = 1, N
   20 TOTAL = TOTAL + SQUARE(FLOAT(I))
      END
      REAL FUNCTION LIMIT(A, B, X)
      LIMIT = 42.
      END
      LOGICAL FUNCTION BIG(V)
      BIG = V .GT. 0.3
      END
      REAL FUNCTION COUNT(C)
      C = C + 1.
      COUNT = C
      END
      SUBROUTINE PICK(X, C, Y)
      IF (BIG(X)) THEN
        Y = 1.
      ELSE IF (COUNT(C) .GT. 0.) THEN
        Y = 2.
      END IF
      END
)";

TEST(FstFunction, EveryKindOfReference) {
  FstRun r = RunFst(kFunctions);
  ASSERT_TRUE(r.loaded) << r.diagnostics;
  ASSERT_EQ(r.status, runtime::RunStatus::Ok) << r.diagnostics;
  const runtime::Series& s = r.runs.at(0);
  const double x[] = {1.0, 0.5, 0.25, 0.125};
  const double c[] = {0.0, 0.0, 1.0, 2.0};
  const double y[] = {1.0, 1.0, 2.0, 2.0};
  for (int t = 0; t <= 3; ++t) {
    SCOPED_TRACE(t);
    EXPECT_DOUBLE_EQ(At(s, "X", t), x[t]);
    EXPECT_DOUBLE_EQ(At(s, "SQ", t), (x[t] + 1.0) * (x[t] + 1.0));
    EXPECT_DOUBLE_EQ(At(s, "HALF", t), 7.5);
    EXPECT_DOUBLE_EQ(At(s, "S", t), 7.0);
    EXPECT_DOUBLE_EQ(At(s, "T", t), 14.0);
    EXPECT_DOUBLE_EQ(At(s, "L", t), 42.0);
    EXPECT_DOUBLE_EQ(At(s, "C", t), c[t]);
    EXPECT_DOUBLE_EQ(At(s, "Y", t), y[t]);
  }
}

bool SameBits(double a, double b) { return std::memcmp(&a, &b, sizeof a) == 0; }

TEST(FstFunction, BothTiersGiveTheSameBits) {
  if (!runtime::JitAvailable()) GTEST_SKIP() << "this build has no JIT";
  FstRun interp = RunFst(kFunctions, "model.fst", runtime::Tier::Interp);
  FstRun jit = RunFst(kFunctions, "model.fst", runtime::Tier::Jit);
  ASSERT_EQ(interp.status, runtime::RunStatus::Ok) << interp.diagnostics;
  ASSERT_EQ(jit.status, runtime::RunStatus::Ok) << jit.diagnostics;
  const runtime::Series& a = interp.runs.at(0);
  const runtime::Series& b = jit.runs.at(0);
  ASSERT_EQ(a.rows.size(), b.rows.size());
  for (std::size_t k = 0; k < a.rows.size(); ++k) {
    for (std::size_t j = 0; j < a.rows[k].size(); ++j) {
      EXPECT_TRUE(SameBits(a.rows[k][j], b.rows[k][j])) << a.names[j] << " row " << k;
    }
  }
}

// A FUNCTION referenced in a subprogram's ELSE IF, a function referencing
// another, and one in INITIAL: Z = TWICE(3.) = SQUARE(3) + SQUARE(2) = 13.
TEST(FstFunction, FunctionsReferenceFunctionsAndRunInInitial) {
  std::string text = Edited(kFunctions, {{"DYNAMIC\n", "INITIAL\n   Z = TWICE(3.)\nDYNAMIC\n"},
                                          {"PRINT X,", "PRINT Z, X,"}});
  text += "      REAL FUNCTION TWICE(U)\n      TWICE = SQUARE(U) + SQUARE(2.)\n      END\n";
  FstRun r = RunFst(text);
  ASSERT_TRUE(r.loaded) << r.diagnostics;
  ASSERT_EQ(r.status, runtime::RunStatus::Ok) << r.diagnostics;
  EXPECT_DOUBLE_EQ(At(r.runs.at(0), "Z", 0), 13.0);
  EXPECT_DOUBLE_EQ(At(r.runs.at(0), "Z", 3), 13.0);
}

// Misuse: located errors.
void ExpectRefusedWith(const std::string& from, const std::string& to, const std::vector<std::string>& parts) {
  ExpectRefused(Edited(kFunctions, {{from, to}}), parts);
}

TEST(FstFunction, WrongArgumentCountIsLocated) {
  ExpectRefusedWith("SQUARE(X + 1.)", "SQUARE(X, 1.)",
                    {"model.fst:15:9", "E1004", "SQUARE is given 2 arguments; FUNCTION SQUARE has 1"});
}

TEST(FstFunction, DefineFunctionIsChecked) {
  ExpectRefusedWith("DEFINE_FUNCTION RATE(INPUT, INPUT)", "DEFINE_FUNCTION RATE(INPUT)",
                    {"model.fst:1:17", "E1105", "DEFINE_FUNCTION RATE gives 1 arguments; FUNCTION RATE has 2"});
  ExpectRefusedWith("DEFINE_FUNCTION RATE(INPUT, INPUT)", "DEFINE_FUNCTION RATS(INPUT, INPUT)",
                    {"model.fst:1:17", "no FUNCTION RATS follows STOP"});
  ExpectRefusedWith("DEFINE_FUNCTION ASUM(INPUT_ARRAY, INTEGER_INPUT)", "DEFINE_FUNCTION ASUM(INPUT, INTEGER_INPUT)",
                    {"model.fst:17:13", "argument 1 of ASUM is a whole array (DEFINE_FUNCTION says INPUT)"});
  ExpectRefusedWith("S = ASUM(W, N)", "S = ASUM(A, N)",
                    {"model.fst:17:13", "argument 1 of ASUM is not an ARRAY of the model"});
}

TEST(FstFunction, SubroutineAndFunctionAreNotInterchangeable) {
  ExpectRefusedWith("L = LIMIT(0., 1., 5.)", "L = PICK(X, C, Y)",
                    {"model.fst:19:8", "PICK is a SUBROUTINE; use CALL PICK"});
  ExpectRefusedWith("        Y = 1.\n", "        CALL SQUARE(Y)\n", {"SQUARE is a FUNCTION; CALL needs a SUBROUTINE"});
}

}  // namespace
}  // namespace intgrl::testing
