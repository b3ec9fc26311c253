// Arrays of FORTRAN subprograms in FST listings (lang/fst/fortran_arrays.cpp,
// docs/fst.md): up to 7 dimensions, lower:upper bounds, column-major
// storage, adjustable and assumed-size dummies, whole arrays passed. The
// expected values are worked out by hand in the comments.
#include "runtime/eval/jit.h"
#include "tests/support/fst_run.h"

namespace intgrl::testing {
namespace {

using lang::DiagCode;

// MAT sees the model's V(1..6) = 1..6 as V(2, 3): V(i, j) is element
// i + 2 (j - 1), so E23 = V(2, 3) = element 6 = 6.
// B(3, 3) from DATA in column order: B(i, j) = i + 3 (j - 1); its trace
// TR = 1 + 5 + 9 = 15. COL sees B through A(M, *) with M = 3: the second
// column sums to CS = 4 + 5 + 6 = 15.
// C(0:2, -1:1, 2) is filled with 100 I + 10 J + K: S3 = C(2, -1, 2) +
// C(0, 1, 1) = 192 + 11 = 203; the sum of all 18 elements is 100 * 3 * 6
// + 10 * 0 * 6 + (1 + 2) * 9 = 1827 (an element two subscripts shared
// would lose a term). FLAT sees C as D(18), column-major: D(10) is
// C(0, -1, 2) = -8 and D(18) is C(2, 1, 2) = 212. A REAL subscript is made
// INTEGER before it is combined: C(0, 0, 1.9) is C(0, 0, 1) = 1 (the
// linear element computed in REAL, 1 + 3 + 9 * 0.9 = 12.1, would be
// C(2, 0, 2)). The C values were checked again with a Python transcription
// of the loops.
constexpr const char* kArrays = R"(DEFINE_CALL MAT(INPUT_ARRAY, OUTPUT, OUTPUT, OUTPUT, OUTPUT, OUTPUT, OUTPUT, OUTPUT, OUTPUT)
ARRAY V(1:N)
ARRAY_SIZE N=6
TITLE arrays
TIMER STTIME = 0.; FINTIM = 1.; DELT = 1.; PRDEL = 1.
TRANSLATION_GENERAL DRIVER='EUDRIV'
PARAM V(1) = 1.; V(2) = 2.; V(3) = 3.; V(4) = 4.; V(5) = 5.; V(6) = 6.
PRINT E23, TR, S3, SUMALL, CS, Z10, Z18, RS
DYNAMIC
   CALL MAT(V, E23, TR, S3, SUMALL, CS, Z10, Z18, RS)
END
STOP
      SUBROUTINE MAT(V, E23, TR, S3, SUMALL, CS, Z10, Z18, RS)
      REAL V(2, 3)
      REAL B(3, 3), C(0:2, -1:1, 2)
      INTEGER I, J, K, M
      DATA B /1., 2., 3., 4., 5., 6., 7., 8., 9./
      E23 = V(2, 3)
      TR = 0.
      DO 5 I = 1, 3
    5 TR = TR + B(I, I)
      M = 3
      CALL COL(B, M, CS)
      DO 30 K = 1, 2
      DO 20 J = -1, 1
      DO 10 I = 0, 2
         C(I, J, K) = 100. * I + 10. * J + K
   10 CONTINUE
   20 CONTINUE
   30 CONTINUE
      S3 = C(2, -1, 2) + C(0, 1, 1)
      SUMALL = 0.
      DO 40 K = 1, 2
      DO 40 J = -1, 1
      DO 40 I = 0, 2
   40 SUMALL = SUMALL + C(I, J, K)
      CALL FLAT(C, Z10, Z18)
      XK = 1.9
      RS = C(0, 0, XK)
      END
      SUBROUTINE COL(A, M, CS)
      INTEGER M, I
      REAL A(M, *)
      CS = 0.
      DO 10 I = 1, M
   10 CS = CS + A(I, 2)
      END
      SUBROUTINE FLAT(D, Z10, Z18)
      REAL D(18)
      Z10 = D(10)
      Z18 = D(18)
      END
)";

TEST(FstArrays, MultiDimensionalColumnMajorWithBounds) {
  FstRun r = RunFst(kArrays);
  ASSERT_TRUE(r.loaded) << r.diagnostics;
  ASSERT_EQ(r.status, runtime::RunStatus::Ok) << r.diagnostics;
  const runtime::Series& s = r.runs.at(0);
  EXPECT_DOUBLE_EQ(Last(s, "E23"), 6.0);
  EXPECT_DOUBLE_EQ(Last(s, "TR"), 15.0);
  EXPECT_DOUBLE_EQ(Last(s, "CS"), 15.0);
  EXPECT_DOUBLE_EQ(Last(s, "S3"), 203.0);
  EXPECT_DOUBLE_EQ(Last(s, "SUMALL"), 1827.0);
  EXPECT_DOUBLE_EQ(Last(s, "Z10"), -8.0);
  EXPECT_DOUBLE_EQ(Last(s, "Z18"), 212.0);
  EXPECT_DOUBLE_EQ(Last(s, "RS"), 1.0);
}

TEST(FstArrays, BothTiersGiveTheSameValues) {
  if (!runtime::JitAvailable()) GTEST_SKIP() << "this build has no JIT";
  FstRun interp = RunFst(kArrays, "model.fst", runtime::Tier::Interp);
  FstRun jit = RunFst(kArrays, "model.fst", runtime::Tier::Jit);
  ASSERT_EQ(jit.status, runtime::RunStatus::Ok) << jit.diagnostics;
  EXPECT_EQ(interp.runs.at(0).rows, jit.runs.at(0).rows);
}

void ExpectRefusedWith(const std::string& from, const std::string& to, const std::vector<std::string>& parts) {
  ExpectRefused(Edited(kArrays, {{from, to}}), parts);
}

TEST(FstArrays, WrongNumberOfSubscriptsIsLocated) {
  ExpectRefusedWith("E23 = V(2, 3)", "E23 = V(2, 3, 1)",
                    {"model.fst:18:13", "E1104", "V has 2 dimensions; 3 subscripts are given"});
}

// Eight dimensions are refused; seven are fine: Q(1,1,1,1,1,1,2) is
// element 2 of 2.
TEST(FstArrays, AtMostSevenDimensions) {
  ExpectRefusedWith("REAL B(3, 3),", "REAL Q(1,1,1,1,1,1,1,1), B(3, 3),",
                    {"model.fst:15:12", "Q has 8 dimensions; FORTRAN 77 allows at most 7"});
  FstRun ok = RunFst(Edited(kArrays, {{"REAL B(3, 3),", "REAL Q(1,1,1,1,1,1,2), B(3, 3),"},
                                      {"      XK = 1.9\n", "      Q(1,1,1,1,1,1,2) = 5.\n      XK = 1.9 + Q(1,1,1,1,1,1,2) - 5.\n"}}));
  ASSERT_TRUE(ok.loaded) << ok.diagnostics;
  EXPECT_DOUBLE_EQ(Last(ok.runs.at(0), "RS"), 1.0);
}

// A dummy argument is no bound of a local array; a PARAMETER is.
TEST(FstArrays, LocalArraysNeedConstantBounds) {
  ExpectRefusedWith("C(0:2, -1:1, 2)", "C(0:2, -1:1, M)", {"model.fst:15:21", "a local array needs constant bounds"});
  FstRun p = RunFst(Edited(kArrays, {{"C(0:2, -1:1, 2)", "C(0:2, -1:1, NK)"},
                                     {"      INTEGER I, J, K, M\n", "      INTEGER I, J, K, M, NK\n      PARAMETER (NK = 2)\n"}}));
  ASSERT_TRUE(p.loaded) << p.diagnostics;
  EXPECT_DOUBLE_EQ(Last(p.runs.at(0), "SUMALL"), 1827.0);
}

// The model's arrays stay one-dimensional: two subscripts there are an error.
TEST(FstArrays, TheModelsArraysHaveOneSubscript) {
  RunOutput r = RunText("STORAGE A(4)\nNOSORT\nA(1, 2) = 1.\nY = A(1)\nTIMER FINTIM=1\nPRINT Y\nEND\nSTOP\n");
  EXPECT_FALSE(r.loaded);
  EXPECT_TRUE(Has(r.diagnostics, "A is a one-dimensional array")) << r.diagnostics;
}

}  // namespace
}  // namespace intgrl::testing
