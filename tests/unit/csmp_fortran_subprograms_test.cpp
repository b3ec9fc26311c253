// CSMP III and DSL/VS listings with FORTRAN subprograms after STOP
// (lang/fst/csmp_subprograms.h, docs/fst.md): a CALL in a PROCEDURE or a
// NOSORT section, a FUNCTION referenced by a sorted statement.
//
// The model, by hand: X' = -K X with K = 2 from X = 1, METHOD RECT (Euler)
// with DELT = 0.25, so X(t) = (1 - 2 * 0.25)^(4t) = 0.5^(4t); RATE sets
// DX = -K X and Y = 2 X, SQ(X) = X^2. At TIME 1: X = 0.0625, Y = 0.125,
// Z = 0.00390625.
#include <cmath>

#include "tests/support/fst_run.h"

namespace intgrl::testing {
namespace {

constexpr const char* kCsmp = R"(TITLE A USER SUBROUTINE AND FUNCTION
PARAM K = 2.
INCON XI = 1.
PROCEDURE DX, Y = BLK(X, K)
   CALL RATE(X, K, DX, Y)
ENDPRO
X = INTGRL(XI, DX)
Z = SQ(X)
TIMER FINTIM = 1., DELT = 0.25, PRDEL = 0.25
METHOD RECT
PRINT X, Y, Z
END
STOP
C     FORTRAN IV, fixed form
      SUBROUTINE RATE(X, K, DX, Y)
      REAL K
      DX = -K * X
      Y = 2. * X
      RETURN
      END
      FUNCTION SQ(U)
      SQ = U * U
      END
ENDJOB
)";

void ExpectTheHandValues(const RunOutput& r) {
  ASSERT_TRUE(r.loaded) << r.diagnostics;
  ASSERT_EQ(r.status, runtime::RunStatus::Ok) << r.diagnostics;
  const runtime::Series& s = r.runs.at(0);
  ASSERT_EQ(s.times.size(), 5u);
  std::vector<double> x = s.values("X"), y = s.values("Y"), z = s.values("Z");
  for (std::size_t k = 0; k < 5; ++k) {
    double want = std::pow(0.5, static_cast<double>(k));
    EXPECT_DOUBLE_EQ(x[k], want) << k;
    EXPECT_DOUBLE_EQ(y[k], 2.0 * want) << k;
    EXPECT_DOUBLE_EQ(z[k], want * want) << k;
  }
}

TEST(CsmpSubprograms, CallInAProcedureAndAFunctionInASortedStatement) {
  ExpectTheHandValues(RunText(kCsmp));
}

TEST(CsmpSubprograms, CallInANosortSection) {
  ExpectTheHandValues(RunText(Edited(kCsmp, {{"PROCEDURE DX, Y = BLK(X, K)\n   CALL RATE(X, K, DX, Y)\nENDPRO\n"
                                      "X = INTGRL(XI, DX)\n",
                                      "X = INTGRL(XI, DX)\nNOSORT\n   CALL RATE(X, K, DX, Y)\nSORT\n"}})));
}

// DSL/VS: the same model in a DERIVATIVE section.
TEST(CsmpSubprograms, DslVsToo) {
  ExpectTheHandValues(RunText(Edited(kCsmp, {{"PARAM K = 2.\n", "PARAM K = 2.\nDERIVATIVE\n"}})));
}

void ExpectRefusedWith(const std::string& from, const std::string& to, const std::vector<std::string>& parts) {
  ExpectRefused(Edited(kCsmp, {{from, to}}), parts, "test.csmp");
}

TEST(CsmpSubprograms, ACallInASortedSectionIsRefused) {
  ExpectRefusedWith("PROCEDURE DX, Y = BLK(X, K)\n   CALL RATE(X, K, DX, Y)\nENDPRO\n", "CALL RATE(X, K, DX, Y)\n",
                    {"test.csmp:4:1", "E1105", "CALL RATE stands in a sorted section"});
}

TEST(CsmpSubprograms, ACallOfNoSubroutineIsRefused) {
  ExpectRefusedWith("CALL RATE(X, K, DX, Y)", "CALL RATS(X, K, DX, Y)",
                    {"test.csmp:5:4", "no SUBROUTINE RATS follows STOP"});
  // Without FORTRAN after STOP, the checker refuses the CALL (E1009).
  std::string model = kCsmp;
  ExpectRefused(model.substr(0, model.find("C     FORTRAN")), {"test.csmp:5:4", "E1009"}, "test.csmp");
}

TEST(CsmpSubprograms, WhatIsNotFortranAfterStopIsALocatedError) {
  ExpectRefusedWith("C     FORTRAN IV, fixed form\n", "NOT FORTRAN\n",
                    {"test.csmp:14:1", "E1104", "neither SUBROUTINE nor FUNCTION"});
}

}  // namespace
}  // namespace intgrl::testing
