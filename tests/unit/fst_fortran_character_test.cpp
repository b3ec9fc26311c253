// CHARACTER values in FST's FORTRAN subprograms (lang/fst/fortran_characters.cpp,
// lang/fst/fortran_character_syntax.h) and STRING arguments of DEFINE_CALL.
//
// Each printing case is a subroutine SUB(X, Y) whose statements are `body`
// (then Y = X), followed by the subprograms `after`. The expected text is
// gfortran 12's output (GNU Fortran (Debian 12.2.0-14) 12.2.0, the gfortran
// on this machine) for the program
//
//       PROGRAM P
//       REAL X, Y
//       X = 7.
//       CALL SUB(X, Y)
//       END
//       SUBROUTINE SUB(X, Y)
//       <body>
//       Y = X
//       END
//       <after>
//
// compiled with `gfortran -ffixed-line-length-none prog.f` and run; the
// listing calls SUB twice (TIME 0 and 1), so intgrl prints it twice.
#include <string>

#include "runtime/eval/jit.h"
#include "tests/support/fst_printing.h"
#include "tests/support/fst_run.h"

namespace intgrl::testing {
namespace {

constexpr const char* kUnsupported = "E1103";  // FortranUnsupported
constexpr const char* kMalformed = "E1104";    // FortranSyntax
constexpr const char* kMismatch = "E1105";     // FstCall

struct Printout {
  const char* name;
  const char* body;
  const char* after;
  const char* text;  // gfortran's
};

const Printout kCases[] = {
    {"Declarations",
     "      CHARACTER*5 A, B*2, C(2)*3\n"
         "      CHARACTER(LEN=4) D\n"
         "      CHARACTER(3) E\n"
         "      CHARACTER F\n"
         "      A = 'ab'\n"
         "      B = 'wxyz'\n"
         "      C(1) = 'one'\n"
         "      C(2) = 'two2'\n"
         "      D = A\n"
         "      E = 'e'\n"
         "      F = 'fg'\n"
         "      WRITE(*,*) A, '|', B, '|', C(1), C(2), '|', D, '|', E, F, '|'\n",
     "",
     " ab   |wx|onetwo|ab  |e  f|\n"},
    {"ListLayout",
     "      CHARACTER*3 S\n"
         "      S = 'ab'\n"
         "      WRITE(*,*) S, S, 1, S, X, S\n"
         "      PRINT *, 'x', S, .TRUE., S\n",
     "",
     " ab ab            1 ab    7.00000000     ab \n"
         " xab  T ab \n"},
    {"Substrings",
     "      CHARACTER*8 S, T\n"
         "      INTEGER I\n"
         "      S = 'abcdefgh'\n"
         "      T = S(3:5)\n"
         "      WRITE(*,*) T, '|', S(:2), '|', S(7:), '|', S(4:4)\n"
         "      S(2:3) = 'XYZ'\n"
         "      WRITE(*,*) S\n"
         "      S(7:) = '1'\n"
         "      WRITE(*,*) S\n"
         "      DO 10 I = 1, 3\n"
         "         WRITE(*,*) S(I:I), S(I:I+2), S(I+1:I+1)\n"
         "   10 CONTINUE\n"
         "      DO 20 I = 1, 8\n"
         "   20 IF (S(I:I) .EQ. 'X') S(I:I) = '-'\n"
         "      WRITE(*,*) S\n",
     "",
     " cde     |ab|gh|d\n"
         " aXYdefgh\n"
         " aXYdef1 \n"
         " aaXYX\n"
         " XXYdY\n"
         " YYded\n"
         " a-Ydef1 \n"},
    {"OverlappingAssignment",
     "      CHARACTER*6 S\n"
         "      S = 'abcdef'\n"
         "      S(2:6) = S(1:5)\n"
         "      WRITE(*,*) S\n"
         "      S = S(3:)\n"
         "      WRITE(*,*) S\n"
         "      S = 'ab' // S\n"
         "      WRITE(*,*) S\n",
     "",
     " aabcde\n"
         " bcde  \n"
         " abbcde\n"},
    {"Concatenation",
     "      CHARACTER*3 A, B\n"
         "      CHARACTER*10 C\n"
         "      A = 'ab'\n"
         "      B = 'cde'\n"
         "      C = A // B // '!'\n"
         "      WRITE(*,*) C, '|', A(1:1)//B(3:3), '|', LEN(A//B//'xy')\n"
         "      C = (A // 'x') // (B(2:3) // A)\n"
         "      WRITE(*,*) C, '|'\n",
     "",
     " ab cde!   |ae|           8\n"
         " ab xdeab  |\n"},
    {"Comparisons",
     "      CHARACTER*4 S\n"
         "      CHARACTER*20 L, M\n"
         "      S = 'abc'\n"
         "      L = 'abcdefghijklmnopqrsX'\n"
         "      M = 'abcdefghijklmnopqrsY'\n"
         "      WRITE(*,*) S .EQ. 'abc', S == 'abc ', S .NE. 'abd', S /= 'abc'\n"
         "      WRITE(*,*) S .LT. 'abd', S .LE. 'abc', S .GT. 'ab', S .GE. 'b', S < 'abc' // CHAR(0)\n"
         "      WRITE(*,*) L .LT. M, L .GT. M, L(1:19) .EQ. M(1:19), L(1:19) .LT. M, 'B' .GT. 'AZZZ', ' ' .EQ. ''\n"
         "      IF (S .EQ. 'abc') THEN\n"
         "        WRITE(*,*) 'equal'\n"
         "      ELSE IF (S .GT. 'abc') THEN\n"
         "        WRITE(*,*) 'greater'\n"
         "      END IF\n",
     "",
     " T T T F\n"
         " T T T F F\n"
         " T F T T T T\n"
         " equal\n"},
    {"Intrinsics",
     "      CHARACTER*8 S\n"
         "      INTEGER I, K\n"
         "      S = 'banana'\n"
         "      I = INDEX(S, 'an')\n"
         "      K = LEN_TRIM(S)\n"
         "      WRITE(*,*) LEN(S), I, K, INDEX(S, 'nan'), INDEX(S, 'x'), INDEX('ab', 'abc'), INDEX(S, 'a ')\n"
         "      WRITE(*,*) ICHAR('A'), ICHAR(S(2:2)), CHAR(72) // ACHAR(105), LEN_TRIM('  '), LEN_TRIM(' a ')\n"
         "      WRITE(*,*) TRIM(S), '|', TRIM('  x  '), '|'\n"
         "      S = TRIM('q   ')\n"
         "      WRITE(*,*) S, '|', S .EQ. TRIM('q')\n",
     "",
     "           8           2           6           3           0           0           6\n"
         "          65          97 Hi           0           2\n"
         " banana|  x|\n"
         " q       | T\n"},
    {"DataAndParameter",
     "      CHARACTER*4 A(3), B, C*2\n"
         "      CHARACTER*(*) MSG\n"
         "      CHARACTER*3 P\n"
         "      PARAMETER (MSG = 'it''s', P = 'long')\n"
         "      DATA A /'one', 2*'tw'/, B /'b/c'/, C /'cdef'/\n"
         "      WRITE(*,*) A, '|', B, '|', C, '|', MSG, LEN(MSG), '|', P\n",
     "",
     " one tw  tw  |b/c |cd|it's           4 |lon\n"},
    {"FormattedCharacters",
     "      CHARACTER*5 S\n"
         "      S = 'abc'\n"
         "      WRITE(*,'(A,A,A)') '[', S, ']'\n"
         "      WRITE(*,'(1X,A8,A2,A1,\"|\")') S, S, S\n"
         "      WRITE(*,10) S, TRIM(S), S(2:3), 5\n"
         "   10 FORMAT(' s=',A,'|',A,'|',A3,I3)\n"
         "      WRITE(*,'(2A4)') S, 'xy', S\n",
     "",
     "[abc  ]\n"
         "    abc  aba|\n"
         " s=abc  |abc| bc  5\n"
         "abc   xy\n"
         "abc \n"},
    {"Dummies",
     "      CHARACTER*6 S\n"
         "      CHARACTER*4 A(2, 2)\n"
         "      S = 'hello'\n"
         "      CALL SHOW(S)\n"
         "      CALL SHOW('literal')\n"
         "      CALL FIRST(S)\n"
         "      WRITE(*,*) S\n"
         "      A(1, 1) = 'p11'\n"
         "      A(2, 1) = 'p21'\n"
         "      A(1, 2) = 'p12'\n"
         "      A(2, 2) = 'p22'\n"
         "      CALL HALVES(A)\n",
     "      SUBROUTINE SHOW(T)\n"
         "      CHARACTER*(*) T\n"
         "      WRITE(*,*) LEN(T), T, '|'\n"
         "      END\n"
         "      SUBROUTINE FIRST(T)\n"
         "      CHARACTER*2 T\n"
         "      T = 'HE'\n"
         "      WRITE(*,*) LEN(T), T\n"
         "      END\n"
         "      SUBROUTINE HALVES(V)\n"
         "      CHARACTER*2 V(8)\n"
         "      INTEGER I\n"
         "      WRITE(*,*) LEN(V), V\n"
         "      END\n",
     "           6 hello |\n"
         "           7 literal|\n"
         "           2 HE\n"
         " HEllo \n"
         "           2 p11 p21 p12 p22 \n"},
    {"Functions",
     "      CHARACTER*8 S\n"
         "      INTEGER KOUNT\n"
         "      S = 'banana'\n"
         "      WRITE(*,*) KOUNT(S, 'a'), KOUNT('abcabc' // S, 'b'), KOUNT(S(1:3), 'n')\n",
     "      INTEGER FUNCTION KOUNT(S, C)\n"
         "      CHARACTER*(*) S\n"
         "      CHARACTER*1 C\n"
         "      INTEGER I\n"
         "      KOUNT = 0\n"
         "      DO 10 I = 1, LEN(S)\n"
         "         IF (S(I:I) .EQ. C) KOUNT = KOUNT + 1\n"
         "   10 CONTINUE\n"
         "      END\n",
     "           3           3           1\n"},
    {"CharacterFunctions",
     "      CHARACTER*6 S, UPPER*4, TWICE*8, WRAP*10\n"
         "      S = 'abc'\n"
         "      WRITE(*,*) UPPER(S), '|', TWICE(S(1:2)), '|', WRAP(UPPER('xy'))\n"
         "      IF (UPPER(S) .EQ. 'ABC') WRITE(*,*) 'upper', LEN(TWICE('q'))\n"
         "      S = TWICE(S)\n"
         "      WRITE(*,*) S, '|'\n",
     "      CHARACTER*4 FUNCTION UPPER(T)\n"
         "      CHARACTER*(*) T\n"
         "      INTEGER I, K\n"
         "      UPPER = T\n"
         "      DO 10 I = 1, 4\n"
         "         K = ICHAR(UPPER(I:I))\n"
         "         IF (K .GE. 97 .AND. K .LE. 122) UPPER(I:I) = CHAR(K - 32)\n"
         "   10 CONTINUE\n"
         "      END\n"
         "      CHARACTER*(*) FUNCTION TWICE(T)\n"
         "      CHARACTER*(*) T\n"
         "      TWICE = T // T\n"
         "      END\n"
         "      FUNCTION WRAP(T)\n"
         "      CHARACTER*10 WRAP\n"
         "      CHARACTER*(*) T\n"
         "      WRAP = '<' // T // '>'\n"
         "      END\n",
     " ABC |abab    |<XY  >    \n"
         " upper           8\n"
         " abc   |\n"},
    {"DynamicSubstrings",
     "      CHARACTER*8 S, T\n"
         "      CHARACTER*4 A(2)\n"
         "      INTEGER I, J, N\n"
         "      S = 'abcdefgh'\n"
         "      N = 3\n"
         "      WRITE(*,*) S(1:N), '|', S(N:), '|', S(N+1:N+N), '|', S(5:N), '|'\n"
         "      WRITE(*,'(A,\"|\",A)') S(1:LEN_TRIM(S) - 2), S(N:N - 1)\n"
         "      T = S(2:N)\n"
         "      WRITE(*,*) T, '|', T(1:N-1) .EQ. 'bc', S(1:N) .EQ. 'abc', S(1:N) .LT. 'abcd'\n"
         "      I = 2\n"
         "      J = 6\n"
         "      S(I:J) = 'XY'\n"
         "      WRITE(*,*) S\n"
         "      S(I+1:J) = S(1:J)\n"
         "      WRITE(*,*) S\n"
         "      S(J:I) = 'zzz'\n"
         "      WRITE(*,*) S\n"
         "      A(1) = 'pqrs'\n"
         "      A(2) = 'tuvw'\n"
         "      DO 10 I = 1, 2\n"
         "   10 A(I)(I:I+I) = '**'\n"
         "      WRITE(*,*) A(1), A(2), A(2)(2:N)\n",
     "",
     " abc|cdefgh|def||\n"
         "abcdef|\n"
         " bc      | T T T\n"
         " aXY   gh\n"
         " aXaXY gh\n"
         " aXaXY gh\n"
         " **rst** **\n"},

};

void ExpectPrintsAsGfortran(Tier tier) {
  for (const Printout& c : kCases) {
    Printed p = RunPrinting(OneShot(c.body, c.after), tier);
    ASSERT_TRUE(p.loaded) << c.name << "\n" << p.diagnostics;
    ASSERT_EQ(p.status, RunStatus::Ok) << c.name << "\n" << p.diagnostics;
    EXPECT_EQ(p.text, std::string(c.text) + c.text) << c.name;
  }
}

TEST(FstCharacter, PrintsAsGfortran) { ExpectPrintsAsGfortran(Tier::Interp); }

TEST(FstCharacter, TheJitPrintsTheSame) {
  if (!runtime::JitAvailable()) GTEST_SKIP() << "no JIT in this build";
  ExpectPrintsAsGfortran(Tier::Jit);
}

// STRING arguments of DEFINE_CALL: the subroutine chooses its rate by the
// string. EUDRIV with DELT = 1: X(n+1) = X(n) - 0.5 X(n) and Y(n+1) =
// Y(n) - 0.25 Y(n), so X = 0.5**TIME and Y = 0.75**TIME; Z's call names no
// rate it knows and gets 0 (Z stays 1). NAME(1:4) is compared blank-padded.
constexpr const char* kRates = R"(TITLE string arguments
DEFINE_CALL RATE(STRING, INPUT, OUTPUT)
INCON XI = 1.; YI = 1.; ZI = 1.
TIMER STTIME = 0.; FINTIM = 3.; DELT = 1.; PRDEL = 1.; IPFORM = 5
TRANSLATION_GENERAL DRIVER='EUDRIV'
PRINT X, Y, Z
DYNAMIC
   X = INTGRL(XI, RX)
   Y = INTGRL(YI, RY)
   Z = INTGRL(ZI, RZ)
   CALL RATE('half', X, RX)
   CALL RATE('Quarter', Y, RY)
   CALL RATE('other one', Z, RZ)
END
STOP
      SUBROUTINE RATE(NAME, X, RX)
      CHARACTER*(*) NAME
      IF (NAME .EQ. 'half') THEN
         RX = -0.5 * X
      ELSE IF (NAME(1:4) == 'Quar' .AND. LEN(NAME) .EQ. 7) THEN
         RX = -0.25 * X
      ELSE
         RX = 0.
      END IF
      END
)";

TEST(FstCharacter, StringArgumentsOfDefineCall) {
  for (runtime::Tier tier : {runtime::Tier::Interp, runtime::Tier::Jit}) {
    if (tier == runtime::Tier::Jit && !runtime::JitAvailable()) continue;
    FstRun r = RunFst(kRates, "model.fst", tier);
    ASSERT_TRUE(r.loaded) << r.diagnostics;
    ASSERT_EQ(r.status, runtime::RunStatus::Ok) << r.diagnostics;
    for (double t : {0.0, 1.0, 2.0, 3.0}) {
      EXPECT_DOUBLE_EQ(At(r.runs[0], "X", t), std::pow(0.5, t));
      EXPECT_DOUBLE_EQ(At(r.runs[0], "Y", t), std::pow(0.75, t));
      EXPECT_DOUBLE_EQ(At(r.runs[0], "Z", t), 1.0);
    }
  }
}

// A STRING argument keeps its case and blanks, and a doubled quote is
// one quote (FORTRAN's rule for character constants): LEN('It''s  x') = 7.
TEST(FstCharacter, AStringArgumentIsTheStringAsWritten) {
  Printed p = RunPrinting(Edited(kRates, {{"DEFINE_CALL RATE(STRING, INPUT, OUTPUT)",
                                           "DEFINE_CALL RATE(STRING, INPUT, OUTPUT)\nDEFINE_CALL SHOWS(STRING, OUTPUT)"},
                                          {"   CALL RATE('half', X, RX)", "   CALL SHOWS('It''s  x', D)\n   CALL RATE('half', X, RX)"},
                                          {"      SUBROUTINE RATE(NAME, X, RX)",
                                           "      SUBROUTINE SHOWS(S, D)\n      CHARACTER*(*) S\n"
                                           "      WRITE(*,'(I2,1X,A,\"|\")') LEN(S), S\n      D = 1.\n      END\n"
                                           "      SUBROUTINE RATE(NAME, X, RX)"}}),
                          Tier::Interp);
  ASSERT_TRUE(p.loaded) << p.diagnostics;
  ASSERT_EQ(p.status, RunStatus::Ok) << p.diagnostics;
  EXPECT_EQ(p.text.substr(0, 12), " 7 It's  x|\n");
}

// A substring of unknown length outside its value stops the run where
// it stands (gfortran, without -fcheck=bounds, would read or write past
// the variable): S(2:K) with K = 9 of a CHARACTER*4.
TEST(FstCharacter, ADynamicSubstringOutsideItsValueStopsTheRun) {
  Printed p = RunPrinting(OneShot("      CHARACTER*4 S\n      INTEGER K\n      K = 9\n      S(2:K) = 'a'\n"), Tier::Interp);
  ASSERT_TRUE(p.loaded) << p.diagnostics;
  EXPECT_NE(p.status, RunStatus::Ok);
  EXPECT_NE(p.diagnostics.find("model.fst:14:8: error[E1060]: subscript 9 is outside its array, in S(2:K)='a'"),
            std::string::npos)
      << p.diagnostics;
  // Read past the end: in an output list and in a comparison.
  for (const char* use : {"      WRITE(*,*) S(1:K)\n", "      IF (S(2:K) .EQ. 'b') X = 1.\n"}) {
    Printed q = RunPrinting(OneShot(std::string("      CHARACTER*4 S\n      INTEGER K\n      K = 9\n      S = 'ab'\n") + use),
                            Tier::Interp);
    ASSERT_TRUE(q.loaded) << q.diagnostics;
    EXPECT_NE(q.status, RunStatus::Ok) << use;
    EXPECT_NE(q.diagnostics.find("model.fst:15:7: error[E1060]: subscript 9 is outside its array"), std::string::npos)
        << q.diagnostics;
  }
}

// ---- Misuse: located errors -------------------------------------------------

struct Refused {
  const char* body;     // SUB's statements, from line 11 of OneShot's listing
  const char* after;    // the subprograms after SUB
  const char* where;    // file:line:column of the error
  const char* code;
  const char* message;  // a part of it
};

const Refused kRefused[] = {
    // What intgrl does not support: E1103 naming it.
    {"      CHARACTER*4 S\n      INTEGER K\n      S = 'ab' // S(1:K)\n", "", "model.fst:13:20", kUnsupported,
     "this substring's length is not known when the subprogram is read"},
    {"      CHARACTER*4 S\n      S = TRIM(S) // 'a'\n", "", "model.fst:12:11", kUnsupported, "TRIM is supported in"},
    {"      CHARACTER*(N+1) S\n", "", "model.fst:11:18", kUnsupported, "a CHARACTER length is"},
    {"      CHARACTER*4 S\n      S = ADJUSTL(S)\n", "", "model.fst:12:11", kUnsupported, "ADJUSTL is not supported"},
    {"      CHARACTER*4 S\n      IF (LGE(S, 'a')) X = 1.\n", "", "model.fst:12:11", kUnsupported, "LGE is not supported"},
    {"      IMPLICIT CHARACTER*4 (C)\n", "", "model.fst:11:16", kUnsupported, "IMPLICIT CHARACTER"},
    // Sizes that would make a statement's code unbounded.
    {"      CHARACTER*5000 S\n", "", "model.fst:11:17", kUnsupported, "from 1 to 4096"},
    {"      CHARACTER*3000 S, T\n      S = S // T\n", "", "model.fst:12:13", kUnsupported, "longer than 4096 characters"},
    {"      CHARACTER*1000 S, T\n      I = INDEX(S, T(1:500))\n", "", "model.fst:12:11", kUnsupported,
     "compares more than 65536 pairs"},
    {"      CHARACTER*(*) S\n      S = 'a'\n", "", "model.fst:11:21", kUnsupported, "needs a constant length"},
    {"      CHARACTER*4 A(2)\n      A = 'x'\n", "", "model.fst:12:7", kUnsupported, "whole CHARACTER array"},
    {"      CHARACTER*4 F\n      CHARACTER*(*) G\n      WRITE(*,*) F(X), G(X)\n",
     "      CHARACTER*4 FUNCTION F(X)\n      F = 'a'\n      END\n      CHARACTER*(*) FUNCTION G(X)\n      G = 'b'\n      END\n",
     "model.fst:12:21", kUnsupported, "needs a constant length"},
    // Mistakes: E1104.
    {"      CHARACTER*4 S\n      X = S\n", "", "model.fst:12:11", kMalformed, "assigned to X, which is not CHARACTER"},
    {"      CHARACTER*4 S\n      S = 1.\n", "", "model.fst:12:11", kMalformed, "assigned a value that is not CHARACTER"},
    {"      CHARACTER*4 S\n      S = 'ab' // S(1:5)\n", "", "model.fst:12:20", kMalformed, "outside its value"},
    {"      CHARACTER*4 S\n      IF (S .EQ. 1.) X = 1.\n", "", "model.fst:12:18", kMalformed, "compared only with"},
    {"      CHARACTER*4 S\n      I = ICHAR(S)\n", "", "model.fst:12:17", kMalformed, "ICHAR takes one character"},
    {"      CHARACTER*4 S\n      Z = S + 1.\n", "", "model.fst:12:11", kMalformed, "where a number is expected"},
    {"      CHARACTER*4 S\n      WRITE(*,'(I5)') S\n", "", "model.fst:12:17", kMalformed, "written with A"},
    {"      CHARACTER*4 S\n      DATA S /1./\n", "", "model.fst:12:15", kMalformed, "takes a quoted string in DATA"},
    {"      PARAMETER (P = 'x')\n", "", "model.fst:11:18", kMalformed, "declared CHARACTER first"},
    // Arguments that do not fit their dummies: E1105.
    {"      CHARACTER*4 S\n      CALL T(S)\n", "      SUBROUTINE T(U)\n      CHARACTER*6 U\n      END\n",
     "model.fst:12:14", kMismatch, "longer than the actual argument's 4 characters"},
    {"      CALL T('abc')\n", "      SUBROUTINE T(U)\n      U = 1\n      END\n", "model.fst:11:14", kMismatch,
     "argument U is not CHARACTER"},
    {"      CALL T(X)\n", "      SUBROUTINE T(U)\n      CHARACTER*(*) U\n      END\n", "model.fst:11:14", kMismatch,
     "takes a CHARACTER argument U"},
    {"      Z = F(X)\n", "      CHARACTER*4 FUNCTION F(X)\n      F = 'a'\n      END\n", "model.fst:11:11", kMismatch,
     "F is a CHARACTER FUNCTION: reference it where a CHARACTER value stands"},
};

TEST(FstCharacter, MisuseIsALocatedError) {
  for (const Refused& r : kRefused) ExpectRefused(OneShot(r.body, r.after), r.code, r.where, r.message, r.body);
}

// A STRING argument of DEFINE_CALL is a quoted string in the CALL.
TEST(FstCharacter, AStringArgumentIsQuoted) {
  FstRun r = RunFst(Edited(kRates, {{"CALL RATE('half', X, RX)", "CALL RATE(X, X, RX)"}}));
  EXPECT_FALSE(r.loaded);
  EXPECT_TRUE(r.has(lang::DiagCode::FstCall)) << r.diagnostics;
  EXPECT_NE(r.diagnostics.find("model.fst:11:14"), std::string::npos) << r.diagnostics;
  EXPECT_NE(r.diagnostics.find("is a STRING (DEFINE_CALL): a quoted string"), std::string::npos) << r.diagnostics;
}

}  // namespace
}  // namespace intgrl::testing
