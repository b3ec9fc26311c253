// The FST dialect (lang/fst/, docs/fst.md) on small FST listings written
// for these tests. Expected numbers are worked out by hand in the comments:
// EUDRIV is Euler, so a state after n steps is a closed-form product.
#include <cmath>
#include <filesystem>
#include <fstream>

#include "tests/support/fst_run.h"

namespace intgrl::testing {
namespace {

using lang::DiagCode;

// Euler decay from STTIME = 1: X(1) = 1, X(t) = (1 - K*DELT)^(t-1) = 0.5^(t-1).
constexpr const char* kDecay = R"(TITLE decay
INITIAL
INCON XI = 1.; ZERO = 0.
PARAMETER K = 0.5
TIMER STTIME = 1.; FINTIM = 5.; DELT = 1.; PRDEL = 1.; IPFORM = 5
TRANSLATION_GENERAL DRIVER='EUDRIV'
PRINT X, RateOfX, SumX
DYNAMIC
   X = INTGRL(XI, RateOfX)
   RateOfX = -K * X
   SUMX = INTGRL(ZERO, X)
END
STOP
)";

TEST(Fst, EudrivIsEulerFromSttime) {
  FstRun r = RunFst(kDecay);
  ASSERT_TRUE(r.loaded) << r.diagnostics;
  ASSERT_EQ(r.status, runtime::RunStatus::Ok) << r.diagnostics;
  ASSERT_EQ(r.runs.size(), 1u);
  const runtime::Series& s = r.runs[0];
  EXPECT_DOUBLE_EQ(s.times.front(), 1.0);
  EXPECT_DOUBLE_EQ(s.times.back(), 5.0);
  for (int t = 1; t <= 5; ++t) EXPECT_DOUBLE_EQ(At(s, "X", t), std::pow(0.5, t - 1)) << t;
  // The rate printed at TIME t is the one computed from X(t): -0.5 X(t).
  EXPECT_DOUBLE_EQ(At(s, "RATEOFX", 3), -0.125);
  // SUMX lags: SUMX(t) = X(1) + ... + X(t-1) = 2 (1 - 0.5^(t-1)).
  EXPECT_DOUBLE_EQ(At(s, "SUMX", 1), 0.0);
  EXPECT_DOUBLE_EQ(At(s, "SUMX", 4), 1.75);
}

// FINISH X < 0.2: FST tests its conditions at the step points, so the run
// ends at TIME 4, the first point with X below 0.2 (X(3) = 0.25, X(4) =
// 0.125), and the message names the condition as written, not the 0/1
// variable ZZFINk the front end makes for it.
TEST(Fst, FinishConditionIsNamedAsWritten) {
  std::string text = kDecay;
  text.replace(text.find("END\n"), 4, "FINISH X < 0.2\nEND\n");
  FstRun r = RunFst(text);
  ASSERT_TRUE(r.loaded) << r.diagnostics;
  ASSERT_EQ(r.status, runtime::RunStatus::Ok) << r.diagnostics;
  EXPECT_DOUBLE_EQ(r.runs[0].times.back(), 4.0);
  EXPECT_NE(r.diagnostics.find("SIMULATION HALTED FOR FINISH CONDITION X < 0.2 at TIME = 4 in run 1"),
            std::string::npos)
      << r.diagnostics;
  EXPECT_EQ(r.diagnostics.find("ZZFIN"), std::string::npos) << r.diagnostics;
  // The card's alignment is not quoted: FINISH X     <   0.2 reads X < 0.2.
  std::string aligned = kDecay;
  aligned.replace(aligned.find("END\n"), 4, "FINISH X     <   0.2\nEND\n");
  FstRun spaced = RunFst(aligned);
  EXPECT_NE(spaced.diagnostics.find("FINISH CONDITION X < 0.2 at TIME = 4 in run 1"), std::string::npos)
      << spaced.diagnostics;
}

// --float32: every REAL operation and store rounded to an IEEE single. The
// expected values come from the same recurrence in C++ float arithmetic:
// RATE = -0.1*X (0.1 itself a float), X(t+1) = X(t) + 1*RATE.
TEST(Fst, Float32RoundsEveryOperation) {
  std::string text = kDecay;
  text.replace(text.find("K = 0.5"), 7, "K = 0.1");
  Options options;
  options.float32 = true;
  Interpreter in(options);
  ASSERT_TRUE(in.LoadString("decay.fst", text)) << in.RenderDiagnostics();
  runtime::SeriesRecorder r;
  ASSERT_EQ(in.Run(r), runtime::RunStatus::Ok) << in.RenderDiagnostics();
  float x = 1.0f;
  const float k = 0.1f;
  for (int t = 1; t <= 5; ++t) {
    EXPECT_EQ(At(r.runs()[0], "X", t), static_cast<double>(x)) << t;
    float rate = -k * x;
    x = x + rate;
  }
  // In double the same run differs from the float recurrence by ~1e-8.
  FstRun d = RunFst(text);
  EXPECT_NE(At(d.runs.at(0), "X", 5), At(r.runs()[0], "X", 5));
}

TEST(Fst, DetectedByExtensionOrCards) {
  // Without .fst the TRANSLATION_GENERAL card makes it FST (else STTIME
  // would be an unknown timer name and the run would start at 0).
  FstRun r = RunFst(kDecay, "decay.csmp");
  ASSERT_TRUE(r.loaded) << r.diagnostics;
  EXPECT_DOUBLE_EQ(r.runs.at(0).times.front(), 1.0);
}

// A subroutine with every statement kind the FORTRAN subset has, checked
// by hand: S = sum of the DATA weights W(I)*I for I=1..3 = 1*1 + 2*2 + 3*3
// (RETURN before the line that would spoil it), N counted by a DO ... ENDDO.
constexpr const char* kFortran = R"(DEFINE_CALL WORK(INPUT, INPUT_ARRAY, INTEGER_INPUT, OUTPUT, OUTPUT)
ARRAY A(1:N)
ARRAY_SIZE N=3
TITLE fortran subset
TIMER STTIME = 0.; FINTIM = 1.; DELT = 1.; PRDEL = 1.
TRANSLATION_GENERAL DRIVER='EUDRIV'
PARAM A(1) = 10.; A(2:N) = 1.
PARAM X = 2.
PRINT S, M
DYNAMIC
   CALL WORK(X, A, N, S, M)
END
STOP
C     a comment line, then the subroutine in fixed form
      SUBROUTINE WORK(X, A, N, S, M)
      IMPLICIT REAL (A-H, O-Z)
      INTEGER N, I, J
      REAL A(N), W(3)
      SAVE
      DATA W /1., 2., 3./
      S = 0.
      DO 10 I = 1, 3
         S = S + W(I) * I
   10 CONTINUE
      M = 0.
      DO J = 1, N
        IF (A(J) .GT. 5.) THEN
          M = M + 100.
        ELSE IF (A(J) .GT. 0.5) THEN
          M = M + 1.
        ELSE
          M = M - 1000.
        END IF
      ENDDO
      IF (X .LT. 0.) GO TO 20
      RETURN
   20 S = -1.
      END
)";

TEST(Fst, FortranSubsetStatements) {
  FstRun r = RunFst(kFortran);
  ASSERT_TRUE(r.loaded) << r.diagnostics;
  ASSERT_EQ(r.status, runtime::RunStatus::Ok) << r.diagnostics;
  EXPECT_DOUBLE_EQ(At(r.runs[0], "S", 0), 14.0);   // 1 + 4 + 9
  EXPECT_DOUBLE_EQ(At(r.runs[0], "M", 0), 102.0);  // A = 10, 1, 1
}

// FORTRAN passes by reference: a subroutine that changes an INPUT changes
// the model's variable (LINGRA's PENMAN caps VP), and outputs it adds to
// keep their values between calls (RC-P's TOTRC). ACC runs once per step:
// TOTAL(t) = sum of X(0..t) with X = TIME + 1, so TOTAL(3) = 1+2+3+4 = 10;
// CAP sets Y = MIN(Y, 2.5), so Y (= TIME) prints 0, 1, 2, 2.5.
constexpr const char* kByReference = R"(DEFINE_CALL ACC(INPUT, INPUT, OUTPUT)
DEFINE_CALL CAP(INPUT, OUTPUT)
TIMER STTIME = 0.; FINTIM = 3.; DELT = 1.; PRDEL = 1.
TRANSLATION_GENERAL DRIVER='EUDRIV'
PRINT TOTAL, Y, DONE
DYNAMIC
   X = TIME + 1.
   CALL ACC(X, TIME, TOTAL)
   Y = TIME
   CALL CAP(Y, DONE)
END
STOP
      SUBROUTINE ACC(X, TIME, TOTAL)
      IF (TIME .EQ. 0.) TOTAL = 0.
      TOTAL = TOTAL + X
      RETURN
      END
      SUBROUTINE CAP(Y, DONE)
      Y = MIN(Y, 2.5)
      DONE = 1.
      END
)";

TEST(Fst, ArgumentsPassByReferenceAndKeepValues) {
  FstRun r = RunFst(kByReference);
  ASSERT_TRUE(r.loaded) << r.diagnostics;
  ASSERT_EQ(r.status, runtime::RunStatus::Ok) << r.diagnostics;
  const runtime::Series& s = r.runs[0];
  EXPECT_DOUBLE_EQ(At(s, "TOTAL", 0), 1.0);
  EXPECT_DOUBLE_EQ(At(s, "TOTAL", 3), 10.0);
  EXPECT_DOUBLE_EQ(At(s, "Y", 2), 2.0);
  EXPECT_DOUBLE_EQ(At(s, "Y", 3), 2.5);
}

TEST(Fst, UnsupportedFortranIsALocatedError) {
  std::string text = kByReference;
  text.replace(text.find("      DONE = 1."), 15, "      READ (*,*) Y");
  FstRun r = RunFst(text);
  EXPECT_FALSE(r.loaded);
  EXPECT_TRUE(r.has(DiagCode::FortranUnsupported)) << r.diagnostics;
  EXPECT_NE(r.diagnostics.find("READ statements are not supported"), std::string::npos) << r.diagnostics;
  EXPECT_NE(r.diagnostics.find("model.fst:20:7"), std::string::npos) << r.diagnostics;
}

TEST(Fst, CallWithoutDefineCallOrSubroutine) {
  std::string text = kByReference;
  text.replace(text.find("CALL CAP(Y, DONE)"), 17, "CALL CUP(Y, DONE)");
  FstRun r = RunFst(text);
  EXPECT_FALSE(r.loaded);
  EXPECT_NE(r.diagnostics.find("no DEFINE_CALL CUP"), std::string::npos) << r.diagnostics;
  std::string t2 = kByReference;
  t2.replace(t2.find("SUBROUTINE CAP"), 14, "SUBROUTINE CAQ");
  FstRun r2 = RunFst(t2);
  EXPECT_FALSE(r2.loaded);
  EXPECT_NE(r2.diagnostics.find("no SUBROUTINE CAP follows STOP"), std::string::npos) << r2.diagnostics;
}

// More statements, one small subroutine each; values by hand.
std::string OneCall(const std::string& body, const std::string& header = "      SUBROUTINE SUB(X, Y)") {
  return "DEFINE_CALL SUB(INPUT, OUTPUT)\nTIMER STTIME = 0.; FINTIM = 1.; DELT = 1.; PRDEL = 1.\n"
         "TRANSLATION_GENERAL DRIVER='EUDRIV'\nPRINT Y\nPARAM X = 7.\nDYNAMIC\n   CALL SUB(X, Y)\nEND\nSTOP\n" +
         header + "\n" + body + "      END\n";
}

double YOf(const std::string& text) {
  FstRun r = RunFst(text);
  EXPECT_TRUE(r.loaded) << r.diagnostics;
  if (!r.loaded || r.runs.empty()) return NAN;
  return At(r.runs[0], "Y", 0);
}

TEST(FstFortran, IntegerVariablesDivideAsIntegers) {
  // I = 7/2 = 3 (INTEGER by the I-N rule), Y = I * 2. = 6.
  EXPECT_DOUBLE_EQ(YOf(OneCall("      I = X / 2.\n      Y = I * 2.\n")), 6.0);
  // IMPLICIT REAL (A-Z) makes I REAL: 3.5 * 2 = 7.
  EXPECT_DOUBLE_EQ(YOf(OneCall("      IMPLICIT REAL (A-Z)\n      I = X / 2.\n      Y = I * 2.\n")), 7.0);
}

TEST(FstFortran, ParameterAndContinuationLines) {
  // Y = 2*X + 1 with the continuation in column 6.
  EXPECT_DOUBLE_EQ(YOf(OneCall("      PARAMETER (TWO = 2.)\n      Y = TWO * X\n     $    + 1.\n")), 15.0);
}

TEST(FstFortran, ArithmeticIfAndGoTo) {
  // X = 7 > 0: to 30, Y = 3.
  EXPECT_DOUBLE_EQ(YOf(OneCall("      IF (X) 10, 20, 30\n   10 Y = 1.\n      GO TO 40\n   20 Y = 2.\n"
                               "      GO TO 40\n   30 Y = 3.\n   40 CONTINUE\n")), 3.0);
}

TEST(FstFortran, ComputedGoTo) {
  const std::string targets = "   10 Y = 1.\n      RETURN\n   20 Y = 2.\n      RETURN\n   30 Y = 3.\n";
  // K = 2: the second label, Y = 2; with the optional comma before K too.
  EXPECT_DOUBLE_EQ(YOf(OneCall("      K = 2\n      GO TO (10, 20, 30) K\n" + targets)), 2.0);
  EXPECT_DOUBLE_EQ(YOf(OneCall("      K = 3\n      GO TO (10, 20, 30), K\n" + targets)), 3.0);
  // K = 4 is past the list (and 0 before it): on to the next statement, Y = 1.
  EXPECT_DOUBLE_EQ(YOf(OneCall("      K = 4\n      GOTO (10, 20, 30) K\n" + targets)), 1.0);
  EXPECT_DOUBLE_EQ(YOf(OneCall("      K = 0\n      GOTO (10, 20, 30) K\n" + targets)), 1.0);
  // The index is an expression: INT(X) - 5 = 2.
  EXPECT_DOUBLE_EQ(YOf(OneCall("      GO TO (10, 20, 30) INT(X) - 5\n" + targets)), 2.0);
}

TEST(FstFortran, DoWithACommaAfterTheLabel) {
  // DO 10, I = 1, 3 (FORTRAN 77's optional comma): Y = 1 + 2 + 3 = 6.
  EXPECT_DOUBLE_EQ(YOf(OneCall("      Y = 0.\n      DO 10, I = 1, 3\n      Y = Y + I\n   10 CONTINUE\n")), 6.0);
}

TEST(FstFortran, NestedCallsAndTheirLabels) {
  // SUB calls TWICE twice; both copies have a statement 10.
  std::string text = OneCall("      CALL TWICE(X, A)\n      CALL TWICE(A, Y)\n");
  text += "      SUBROUTINE TWICE(U, V)\n      V = 0.\n      DO 10 K = 1, 2\n         V = V + U\n   10 CONTINUE\n      END\n";
  EXPECT_DOUBLE_EQ(YOf(text), 28.0);  // 4 X
}

TEST(FstFortran, ImplicitNoneNeedsDeclarations) {
  FstRun r = RunFst(OneCall("      IMPLICIT NONE\n      REAL X, Y\n      Z = X\n      Y = Z\n"));
  EXPECT_FALSE(r.loaded);
  EXPECT_NE(r.diagnostics.find("Z is used in SUB but not declared"), std::string::npos) << r.diagnostics;
}

// PI in a subprogram is a local like any other: SUCROS1's ASTRO sets PI =
// 3.141592654 and uses that value, not intgrl's predefined PI of the model
// (3.14159265358979, which differs in the 10th digit).
TEST(FstFortran, PiInASubprogramIsItsOwnLocal) {
  EXPECT_DOUBLE_EQ(YOf(OneCall("      PI = 3.141592654\n      Y = PI * X\n")), 3.141592654 * 7.0);
}

// STOP: tests/unit/fst_fortran_stop_test.cpp.

// A PARAM passed as INPUT and updated by the subroutine (LINGRA's cut
// counter INCUT) is FST's way of keeping state: no W1082 for it. X = 7
// counted up once: Y = 8.
TEST(FstFortran, ASubroutineUpdatingAParamIsNotWarned) {
  FstRun r = RunFst(OneCall("      X = X + 1.\n      Y = X\n"));
  ASSERT_TRUE(r.loaded) << r.diagnostics;
  EXPECT_FALSE(r.has(DiagCode::DataNameAssigned)) << r.diagnostics;
  ASSERT_FALSE(r.runs.empty());
  EXPECT_DOUBLE_EQ(At(r.runs[0], "Y", 0), 8.0);
}

// A statement function is named as such (it read as an assignment to an
// undeclared array before: "SUB.F is not an array"); after an executable
// statement the same text stays an array assignment, as in FORTRAN.
TEST(FstFortran, AStatementFunctionIsNamed) {
  FstRun r = RunFst(OneCall("      F(U) = 2.*U\n      Y = F(X)\n"));
  EXPECT_FALSE(r.loaded);
  EXPECT_TRUE(r.has(DiagCode::FortranUnsupported)) << r.diagnostics;
  EXPECT_NE(r.diagnostics.find("model.fst:11:7: error[E1103]: F(...) = ... before the first executable "
                               "statement is a statement function"),
            std::string::npos)
      << r.diagnostics;
  // Declared as an array, the same line is an element's assignment: Y = 7.
  EXPECT_DOUBLE_EQ(YOf(OneCall("      REAL F(3)\n      F(1) = X\n      Y = F(1)\n")), 7.0);
}

// A subprogram's local read but never set is named as its author wrote it,
// NAME in SUB, not by the name the front end stores it under (SUB.NAME).
TEST(FstFortran, ALocalNeverSetIsNamedInItsSubprogram) {
  FstRun r = RunFst(
      OneCall("      CHARACTER*4 NAME\n      ZETA = 2.\n      Y = X + ZETB\n      IF (NAME .EQ. 'ABCD') Y = ZETA\n"));
  ASSERT_TRUE(r.loaded) << r.diagnostics;
  // The suggestion is the subprogram's own ZETA, as written.
  EXPECT_NE(r.diagnostics.find("ZETB in SUB is used but never set; it is zero (CSMP message 130); did you mean ZETA?"),
            std::string::npos)
      << r.diagnostics;
  // NAME is a CHARACTER variable, not an array of numbers.
  EXPECT_NE(r.diagnostics.find("the CHARACTER variable NAME in SUB is used but never set; its characters are code 0, "
                               "not blanks (CSMP message 130)"),
            std::string::npos)
      << r.diagnostics;
  // A REAL array's message is as before.
  FstRun real = RunFst(OneCall("      REAL A(3)\n      Y = A(2)\n"));
  EXPECT_NE(real.diagnostics.find("no element of the array A in SUB is ever set; they are zero"), std::string::npos)
      << real.diagnostics;
  EXPECT_EQ(r.diagnostics.find("SUB."), std::string::npos) << r.diagnostics;
}

TEST(FstFortran, DataVariablesMayNotBeAssigned) {
  FstRun r = RunFst(OneCall("      DATA C /1./\n      C = C + 1.\n      Y = C\n"));
  EXPECT_FALSE(r.loaded);
  EXPECT_TRUE(r.has(DiagCode::FortranUnsupported)) << r.diagnostics;
}

// WEATHER from a file beside the listing: RDD in J (the file's kJ x 1000),
// DOY = TIME, LAT from the coordinate line.
class FstWeatherRun : public ::testing::Test {
 protected:
  void SetUp() override {
    dir_ = std::filesystem::temp_directory_path() / ("intgrl_fst_weather_" + std::to_string(::getpid()));
    std::filesystem::create_directories(dir_);
  }
  void TearDown() override { std::filesystem::remove_all(dir_); }
  void Write(const std::string& name, const std::string& text) { std::ofstream(dir_ / name) << text; }
  // kWeatherFile with day 3's missing TMMN given (3.0): no value missing.
  void WriteWeatherWithoutGaps(const std::string& name);
  FstRun Load(const std::string& name) {
    Interpreter in;
    FstRun out;
    out.loaded = in.LoadFile((dir_ / name).string());
    if (out.loaded) {
      runtime::SeriesRecorder r;
      out.status = in.Run(r);
      out.runs = std::move(r.runs());
    }
    out.diagnostics = in.RenderDiagnostics();
    out.all = in.diagnostics().all();
    return out;
  }
  std::filesystem::path dir_;
};

constexpr const char* kWeatherListing = R"(TITLE weather
TIMER STTIME = 2.; FINTIM = 3.; DELT = 1.; PRDEL = 1.
TRANSLATION_GENERAL DRIVER='EUDRIV'
PRINT DTR, TAV, DOY, LAT, YEAR
DYNAMIC
WEATHER WTRDIR='C:\NOWHERE\...
   WEATHER\'; CNTR='TST'; ISTN=1; IYEAR=1990
   DTR = RDD / 1.E6
   TAV = 0.5 * (TMMN + TMMX)
END
)";

constexpr const char* kWeatherFile =
    "* test station\n"
    "  5.67  51.97  7.  0.18  0.55\n"
    "  1 1990  1  1000.  1.0  3.0  0.5  1.0  0.0\n"
    "  1 1990  2  2000.  2.0  4.0  0.5  1.0  0.0\n"
    "  1 1990  3  3500.  -99.  6.0  0.5  1.0  -99\n";

void FstWeatherRun::WriteWeatherWithoutGaps(const std::string& name) {
  std::string file = kWeatherFile;
  file.replace(file.find("-99."), 4, "3.0 ");
  Write(name, file);
}

TEST_F(FstWeatherRun, SuppliesTheDayOfTime) {
  Write("model.fst", kWeatherListing);
  WriteWeatherWithoutGaps("tst1.990");  // found without regard to case
  FstRun r = Load("model.fst");
  ASSERT_TRUE(r.loaded) << r.diagnostics;
  ASSERT_EQ(r.status, runtime::RunStatus::Ok) << r.diagnostics;
  EXPECT_NE(r.diagnostics.find("does not hold TST1.990 on this machine"), std::string::npos) << r.diagnostics;
  // A warning with a warning's code (it was E1100, the unreadable file's error).
  EXPECT_NE(r.diagnostics.find("warning[W1107]"), std::string::npos) << r.diagnostics;
  const runtime::Series& s = r.runs[0];
  EXPECT_DOUBLE_EQ(At(s, "DTR", 2), 2.0);  // 2000 kJ = 2e6 J
  EXPECT_DOUBLE_EQ(At(s, "DTR", 3), 3.5);
  EXPECT_DOUBLE_EQ(At(s, "TAV", 3), 4.5);
  EXPECT_DOUBLE_EQ(At(s, "DOY", 3), 3.0);
  EXPECT_DOUBLE_EQ(At(s, "LAT", 2), 51.97);
  EXPECT_DOUBLE_EQ(At(s, "YEAR", 2), 1990.0);
}

// A quote inside a string value is written twice, and read as one (the
// value's continuation, ..., joins its two lines).
TEST_F(FstWeatherRun, ADoubledQuoteInAStringIsOneQuote) {
  std::string listing = kWeatherListing;
  listing.replace(listing.find("C:\\NOWHERE"), 10, "C:\\O''BRIEN");
  Write("model.fst", listing);
  WriteWeatherWithoutGaps("TST1.990");
  FstRun r = Load("model.fst");
  ASSERT_TRUE(r.loaded) << r.diagnostics;
  EXPECT_NE(r.diagnostics.find("WTRDIR 'C:\\O'BRIEN\\WEATHER\\' does not hold TST1.990"), std::string::npos)
      << r.diagnostics;
}

TEST_F(FstWeatherRun, MissingValueReadByTheListingIsAnError) {
  Write("model.fst", kWeatherListing);
  Write("TST1.990", kWeatherFile);
  FstRun r = Load("model.fst");
  EXPECT_FALSE(r.loaded);
  EXPECT_TRUE(r.has(DiagCode::WeatherMissing)) << r.diagnostics;
  EXPECT_NE(r.diagnostics.find("TMMN is missing (-99) on day 3"), std::string::npos) << r.diagnostics;
  // RAIN is -99 on day 3 too, but the listing never reads RAIN.
  EXPECT_EQ(r.diagnostics.find("RAIN"), std::string::npos) << r.diagnostics;
}

TEST_F(FstWeatherRun, DayOutsideTheFileIsAnError) {
  std::string listing = kWeatherListing;
  listing.replace(listing.find("FINTIM = 3."), 11, "FINTIM = 4.");
  Write("model.fst", listing);
  WriteWeatherWithoutGaps("TST1.990");
  FstRun r = Load("model.fst");
  EXPECT_FALSE(r.loaded);
  EXPECT_NE(r.diagnostics.find("has no day 4"), std::string::npos) << r.diagnostics;
}

TEST_F(FstWeatherRun, NoWeatherFileIsAnError) {
  Write("model.fst", kWeatherListing);
  FstRun r = Load("model.fst");
  EXPECT_FALSE(r.loaded);
  EXPECT_NE(r.diagnostics.find("the weather file TST1.990 is neither in WTRDIR"), std::string::npos)
      << r.diagnostics;
}

}  // namespace
}  // namespace intgrl::testing
