// WRITE, PRINT and FORMAT in FST's FORTRAN subprograms (lang/fst/fortran_io.h,
// runtime/run/fortran_write.h). Every expected string is gfortran 12's
// output (GNU Fortran (Debian 12.2.0-14) 12.2.0, the gfortran on this
// machine) for the same statements in a small FORTRAN 77 program, compiled
// with `gfortran prog.f` and run; the programs are quoted beside the tests.
#include <cmath>
#include <sstream>

#include "intgrl/model.h"
#include "intgrl/writers.h"
#include "runtime/run/fortran_write.h"
#include "tests/support/fst_printing.h"
#include "tests/support/run_helpers.h"

namespace intgrl::testing {
namespace {

constexpr const char* kUnsupported = "E1103";  // FortranUnsupported
constexpr const char* kMalformed = "E1104";    // FortranSyntax

// ---- The edit descriptors -------------------------------------------------

TEST(FortranWrite, IntegerEditing) {
  // WRITE(*,70) 12345, -5 with FORMAT(I3, I3): *** -5
  EXPECT_EQ(runtime::EditI(12345, 3, -1), "***");
  EXPECT_EQ(runtime::EditI(-5, 3, -1), " -5");
  // FORMAT(I5.3, I2.2, I4.3) of 5, 5, -5: "  00505-005"; I3.0 of 0: blanks.
  EXPECT_EQ(runtime::EditI(5, 5, 3), "  005");
  EXPECT_EQ(runtime::EditI(5, 2, 2), "05");
  EXPECT_EQ(runtime::EditI(-5, 4, 3), "-005");
  EXPECT_EQ(runtime::EditI(0, 3, 0), "   ");
}

TEST(FortranWrite, FixedEditing) {
  // FORMAT(F8.3) of 3.14159: "   3.142"; F4.3 of 0.5 drops the zero: ".500";
  // F4.3 of -0.5 and F6.1 of 123456.7 do not fit: asterisks.
  EXPECT_EQ(runtime::EditF(3.14159f, 8, 3), "   3.142");
  EXPECT_EQ(runtime::EditF(0.5, 4, 3), ".500");
  EXPECT_EQ(runtime::EditF(-0.5, 4, 3), "****");
  EXPECT_EQ(runtime::EditF(123456.7f, 6, 1), "******");
  // FORMAT(F5.0, F5.2, F4.0) of 0.0, 0.001, 99.5: "   0. 0.00100."
  EXPECT_EQ(runtime::EditF(0.0, 5, 0), "   0.");
  EXPECT_EQ(runtime::EditF(0.001f, 5, 2), " 0.00");
  EXPECT_EQ(runtime::EditF(99.5, 4, 0), "100.");
  // Ties go to even, as gfortran's: FORMAT(3F3.0, 2F5.2, F4.0) of 2.5, 0.5,
  // 1.5, 0.125, 0.375, -2.5 is " 2. 0. 2. 0.12 0.38 -2."
  EXPECT_EQ(runtime::EditF(2.5, 3, 0) + runtime::EditF(0.5, 3, 0) + runtime::EditF(1.5, 3, 0) +
                runtime::EditF(0.125, 5, 2) + runtime::EditF(0.375, 5, 2) + runtime::EditF(-2.5, 4, 0),
            " 2. 0. 2. 0.12 0.38 -2.");
  // F10.3 and F3.1 of +-Infinity: "  Infinity***"
  EXPECT_EQ(runtime::EditF(INFINITY, 10, 3) + runtime::EditF(-INFINITY, 3, 1), "  Infinity***");
}

TEST(FortranWrite, ExponentEditing) {
  // FORMAT(E12.4, 1X, D12.4) of 3.14159: "  0.3142E+01   0.3142D+01"
  EXPECT_EQ(runtime::EditE(3.14159f, 12, 4), "  0.3142E+01");
  EXPECT_EQ(runtime::EditE(3.14159f, 12, 4, 'D'), "  0.3142D+01");
  // FORMAT(4E11.3) of 1.0E-5, -1.0E5, 0.0, 1234567.0:
  // "  0.100E-04 -0.100E+06  0.000E+00  0.123E+07"
  EXPECT_EQ(runtime::EditE(1.0e-5f, 11, 3) + runtime::EditE(-1.0e5, 11, 3) + runtime::EditE(0.0, 11, 3) +
                runtime::EditE(1234567.0, 11, 3),
            "  0.100E-04 -0.100E+06  0.000E+00  0.123E+07");
  // FORMAT(E10.2, E10.1) of 0.125, 2.5E10: "  0.12E+00   0.2E+11" (ties to even)
  EXPECT_EQ(runtime::EditE(0.125, 10, 2) + runtime::EditE(2.5e10, 10, 1), "  0.12E+00   0.2E+11");
}

TEST(FortranWrite, GeneralEditing) {
  // FORMAT(4G12.4) of 1.0E-5, 1.0E5, 0.0, 1234567.0:
  // "  0.1000E-04  0.1000E+06   0.000      0.1235E+07"
  EXPECT_EQ(runtime::EditG(1.0e-5f, 12, 4) + runtime::EditG(1.0e5, 12, 4) + runtime::EditG(0.0, 12, 4) +
                runtime::EditG(1234567.0, 12, 4),
            "  0.1000E-04  0.1000E+06   0.000      0.1235E+07");
  // FORMAT(7G11.4) of 1, 10, 100, 1000, 9999.5, 0.09996, 0.1: 9999.5 rounds
  // to 10000 and goes to E.
  std::string all;
  for (float x : {1.0f, 10.0f, 100.0f, 1000.0f, 9999.5f, 0.09996f, 0.1f}) all += runtime::EditG(x, 11, 4);
  EXPECT_EQ(all, "  1.000      10.00      100.0      1000.     0.1000E+05 0.9996E-01 0.1000    ");
}

TEST(FortranWrite, ListDirectedNumbers) {
  // WRITE(*,*) 1.0E10, 1.0E-10, 0.0, 123456789.0, 1.0E-2, 0.1 (REAL):
  // "   1.00000000E+10   1.00000001E-10   0.00000000       123456792.       9.99999978E-03  0.100000001    "
  // (each item after its blank separator).
  std::string all;
  for (double x : {1.0e10, 1.0e-10, 0.0, 123456789.0, 1.0e-2, 0.1}) all += " " + runtime::ListReal(x);
  EXPECT_EQ(all,
            "   1.00000000E+10   1.00000001E-10   0.00000000       123456792.       9.99999978E-03  0.100000001    ");
  // WRITE(*,*) 1.0E38, 99999999., 1.E9, 1.E8, 1.E7
  all.clear();
  for (double x : {1.0e38, 99999999.0, 1.0e9, 1.0e8, 1.0e7}) all += " " + runtime::ListReal(x);
  EXPECT_EQ(all, "   9.99999968E+37   100000000.       1.00000000E+09   100000000.       10000000.0    ");
  // WRITE(*,*) -1.5E-20, 1.E20, -1.E-5
  EXPECT_EQ(" " + runtime::ListReal(-1.5e-20) + " " + runtime::ListReal(1e20) + " " + runtime::ListReal(-1e-5),
            "  -1.49999995E-20   1.00000002E+20  -9.99999975E-06");
  // WRITE(*,*) -1, 0, 2147483647: "          -1           0  2147483647"
  EXPECT_EQ(" " + runtime::ListInteger(-1) + " " + runtime::ListInteger(0) + " " + runtime::ListInteger(2147483647),
            "          -1           0  2147483647");
  // WRITE(*,*) X, -X with X = 1/0.: "         Infinity        -Infinity"
  EXPECT_EQ(" " + runtime::ListReal(INFINITY) + " " + runtime::ListReal(-INFINITY),
            "         Infinity        -Infinity");
}

// ---- Statements in a running model ----------------------------------------

// SHOW is called at TIME 0, 1 and 2 with X = 1, 0.5, 0.25 (EUDRIV: X halves
// each step). The expected text is gfortran's for this program:
//
//       PROGRAM P
//       REAL T, X, DONE
//       X = 1.
//       DO 5 I = 0, 2
//         T = I
//         CALL SHOW(T, X, DONE)
//         X = X - 0.5 * X
//     5 CONTINUE
//       END
//
// with the SUBROUTINE SHOW below.
constexpr const char* kShow = R"(TITLE write
DEFINE_CALL SHOW(INPUT, INPUT, OUTPUT)
INCON XI = 1.
PARAMETER K = 0.5
TIMER STTIME = 0.; FINTIM = 2.; DELT = 1.; PRDEL = 1.; IPFORM = 5
TRANSLATION_GENERAL DRIVER='EUDRIV'
PRINT X
DYNAMIC
   X = INTGRL(XI, RX)
   RX = -K * X
   CALL SHOW(TIME, X, DONE)
END
STOP
      SUBROUTINE SHOW(T, X, DONE)
      INTEGER N
      N = NINT(T)
      WRITE (*,*) 'T=', T, ' N=', N, X .GT. 0.5
      WRITE (*,10) N, X, X, X, X
   10 FORMAT (' N',I3,' X=',F8.4,1X,E12.4,1X,D11.3,G12.4)
      PRINT 20, N, N+1, N+2
   20 FORMAT (' A', 2(' p',I2))
      IF (N .EQ. 2) WRITE (6,'(5HLAST ,A)') 'done'
      DONE = 1.
      END
)";

constexpr const char* kShowText =
    " T=   0.00000000      N=           0 T\n"
    " N  0 X=  1.0000   0.1000E+01   0.100D+01   1.000    \n"
    " A p 0 p 1\n"
    " p 2 p\n"
    " T=   1.00000000      N=           1 F\n"
    " N  1 X=  0.5000   0.5000E+00   0.500D+00  0.5000    \n"
    " A p 1 p 2\n"
    " p 3 p\n"
    " T=   2.00000000      N=           2 F\n"
    " N  2 X=  0.2500   0.2500E+00   0.250D+00  0.2500    \n"
    " A p 2 p 3\n"
    " p 4 p\n"
    "LAST done\n";

TEST(FstWrite, ListDirectedAndFormattedAsGfortran) {
  Printed p = RunPrinting(kShow, Tier::Interp);
  ASSERT_TRUE(p.loaded) << p.diagnostics;
  ASSERT_EQ(p.status, RunStatus::Ok) << p.diagnostics;
  EXPECT_EQ(p.text, kShowText);
}

TEST(FstWrite, TheJitPrintsTheSame) {
  if (!JitAvailable()) GTEST_SKIP() << "no JIT in this build";
  Printed p = RunPrinting(kShow, Tier::Jit);
  ASSERT_TRUE(p.loaded) << p.diagnostics;
  ASSERT_EQ(p.status, RunStatus::Ok) << p.diagnostics;
  EXPECT_EQ(p.text, kShowText);
}

// With RES.DAT on the same stream (intgrl run without --res), the lines a
// step writes come just before that step's row: SHOW runs while the rates
// at TIME are computed, before the row of TIME is printed.
TEST(FstWrite, LinesComeBeforeTheRowOfTheirStep) {
  Printed p = RunPrinting(kShow, Tier::Interp);
  ASSERT_TRUE(p.loaded) << p.diagnostics;
  const std::size_t first = p.both.find(" T=   0.00000000");
  const std::size_t row0 = p.both.find("\n   0.00000    \t");
  const std::size_t second = p.both.find(" T=   1.00000000");
  const std::size_t row1 = p.both.find("\n   1.00000    \t");
  ASSERT_NE(first, std::string::npos) << p.both;
  ASSERT_NE(row1, std::string::npos) << p.both;
  EXPECT_LT(first, row1);
  EXPECT_LT(second, row1);
  if (row0 != std::string::npos) {
    EXPECT_LT(first, row0) << p.both;
  }
  EXPECT_GT(second, p.both.find("\n   0.00000    \t", first)) << p.both;
}

// Format reversion and records (FORMAT 30, 40, 150 of the gfortran test
// program; its output is quoted). SUB is called at TIME 0 and 1, so what
// it writes comes twice.
// Each case: the subroutine's statements and gfortran's output for them.
struct Printout {
  const char* body;
  const char* text;
};

const Printout kFormats[] = {
    // WRITE(6,30) 1.,2.,3.,4.,5. with 30 FORMAT(' V',2F6.2): reversion to the start
    {"      WRITE(6,30) 1.,2.,3.,4.,5.\n   30 FORMAT(' V',2F6.2)\n", " V  1.00  2.00\n V  3.00  4.00\n V  5.00\n"},
    // 40 FORMAT(' A',(I3,I3)): back to the group
    {"      WRITE(*,40) 1,2,3,4,5\n   40 FORMAT(' A',(I3,I3))\n", " A  1  2\n  3  4\n  5\n"},
    // 150 FORMAT(' r', 2(' p',I2), ' q', (' s',I2)): the last top-level group
    {"      WRITE(*,150) 1,2,3,4,5\n  150 FORMAT(' r', 2(' p',I2), ' q', (' s',I2))\n", " r p 1 p 2 q s 3\n s 4\n s 5\n"},
    // 50 FORMAT(5HHELLO,3X,'B'/' C'): Hollerith, nX, slash
    {"      WRITE(*,50)\n   50 FORMAT(5HHELLO,3X,'B'/' C')\n", "HELLO   B\n C\n"},
    // PRINT 60, 'ab', 'xyz' with 60 FORMAT(A, A5, A2); WRITE(*,'(A3)') 'abcdef'
    {"      PRINT 60, 'ab', 'xyz'\n   60 FORMAT(A, A5, A2)\n      WRITE(*,'(A3)') 'abcdef'\n", "ab  xyz\nabc\n"},
    // 10 FORMAT(I3,5X): the blanks of a trailing X are not written; 20 FORMAT(I3,2/,' x')
    {"      WRITE(*,10) 1\n   10 FORMAT(I3,5X)\n      WRITE(*,20) 1\n   20 FORMAT(I3,2/,' x')\n", "  1\n  1\n\n x\n"},
    // WRITE(UNIT=*,FMT=130) 1.5 with 130 FORMAT(F6.2,' end',I3,' never'): stops at I3
    {"      WRITE(UNIT=*,FMT=130) 1.5\n  130 FORMAT(F6.2,' end',I3,' never')\n", "  1.50 end\n"},
    // WRITE(*,*) 'A', 'B'; PRINT *; WRITE(*,*) .TRUE., 'A', .FALSE.
    {"      WRITE(*,*) 'A', 'B'\n      PRINT *\n      WRITE(*,*) .TRUE., 'A', .FALSE.\n", " AB\n\n T A F\n"},
};

TEST(FstWrite, FormatReversionAndRecords) {
  for (const Printout& c : kFormats) {
    Printed p = RunPrinting(OneShot(c.body), Tier::Interp);
    EXPECT_TRUE(p.loaded) << c.body << p.diagnostics;
    EXPECT_EQ(p.text, std::string(c.text) + c.text) << c.body;
  }
}

// A whole array of a constant size is its elements; the variables of the
// model print with the values they have (X = 7 here).
TEST(FstWrite, WholeArraysAndModelValues) {
  Printed p = RunPrinting(OneShot("      REAL A(3)\n      DATA A /1., 2., 3./\n      WRITE(*,'(3F5.1,F6.2)') A, X\n"),
                          Tier::Interp);
  ASSERT_TRUE(p.loaded) << p.diagnostics;
  EXPECT_EQ(p.text, "  1.0  2.0  3.0  7.00\n  1.0  2.0  3.0  7.00\n");
}

// A CSMP III listing's FORTRAN after STOP writes too: REPORT is CALLed in
// TERMINAL, once, at TIME 1, where X = 0.5^(4t) = 0.0625 (Euler, K = 2,
// DELT = 0.25, X(0) = 1: each step halves X).
constexpr const char* kCsmpTerminal = R"(TITLE WRITE FROM TERMINAL
PARAM K = 2.
INCON XI = 1.
X = INTGRL(XI, -K*X)
TIMER FINTIM = 1., DELT = 0.25, PRDEL = 0.25
METHOD RECT
PRINT X
TERMINAL
CALL REPORT(X)
END
STOP
      SUBROUTINE REPORT(X)
      WRITE (*,10) X
   10 FORMAT (' X =', F8.4)
      END
ENDJOB
)";

TEST(FstWrite, CsmpListingsWriteFromTheirSubroutines) {
  LoadResult loaded = LoadString("model.csmp", kCsmpTerminal);
  ASSERT_TRUE(loaded) << RenderAll(loaded.diagnostics);
  std::ostringstream text;
  std::unique_ptr<Observer> writer = MakeTextWriter(text);
  RunOutcome outcome = loaded.model->Run(RunOptions{}, *writer);
  ASSERT_EQ(outcome.status, RunStatus::Ok) << RenderAll(outcome.diagnostics);
  EXPECT_EQ(text.str(), " X =  0.0625\n");
}

// ---- Misuse: located errors -------------------------------------------------

struct Refused {
  const char* body;     // the subroutine's statements, from line 11 of OneShot's listing
  const char* where;    // file:line:column of the error
  const char* code;
  const char* message;  // a part of it
};

const Refused kRefused[] = {
    // Forms intgrl does not support: E1103 naming them.
    {"      WRITE(10,*) X\n", "model.fst:11:13", kUnsupported, "WRITE to unit 10"},
    {"      WRITE(*,*) (X, I=1,3)\n", "model.fst:11:18", kUnsupported, "implied DO"},
    {"      WRITE(*,*,ERR=10) X\n", "model.fst:11:17", kUnsupported, "ERR="},
    {"      WRITE(*,*,IOSTAT=I) X\n", "model.fst:11:17", kUnsupported, "IOSTAT="},
    {"      WRITE(*,10) X\n   10 FORMAT(1P,E12.4)\n", "model.fst:12:", kUnsupported, "the P edit descriptor"},
    {"      WRITE(*,10) X\n   10 FORMAT(T5,F8.2)\n", "model.fst:12:14", kUnsupported, "the T edit descriptor"},
    {"      WRITE(*,10) X\n   10 FORMAT(L2)\n", "model.fst:12:", kUnsupported, "the L edit"},
    {"      READ(*,*) X\n", "model.fst:11:7", kUnsupported, "READ statements"},
    // Mistakes: E1104. An I for a REAL value stops gfortran's run ("Expected
    // INTEGER for item 1 in formatted transfer, got REAL"); intgrl says so
    // before the run.
    {"      WRITE(*,10) X\n   10 FORMAT(I5)\n", "model.fst:12:14", kMalformed, "I writes INTEGER"},
    {"      WRITE(*,10) 'a'\n   10 FORMAT(F5.1)\n", "model.fst:12:14", kMalformed, "written with A"},
    {"      WRITE(*,20) X\n", "model.fst:11:15", kMalformed, "no FORMAT statement has the number 20"},
    {"      WRITE(*,10) X\n   10 FORMAT(' x')\n", "model.fst:12:", kMalformed, "no data edit descriptor"},
    {"      WRITE(*,10) X\n   10 FORMAT(F8)\n", "model.fst:12:14", kMalformed, "F is written Fw.d"},
    {"      WRITE(*,'(F8.2') X\n", "model.fst:11:", kMalformed, "no closing ')'"},
};

TEST(FstWrite, MisuseIsALocatedError) {
  for (const Refused& r : kRefused) ExpectRefused(OneShot(r.body), r.code, r.where, r.message, r.body);
}

}  // namespace
}  // namespace intgrl::testing
