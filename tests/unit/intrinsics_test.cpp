// The intrinsic functions (FORTRAN library functions and the memoryless CSMP
// switching, logic and source functions) against their definitions in
// csmp-language.md sections 7.2-7.5 and FORTRAN IV / 77 semantics.
//
// Every expected value is worked out by hand (or is a textbook constant such
// as pi/6 or e), never taken from intgrl. Two paths are checked: the
// registry's function pointers called directly, and listings, where the
// compiler's typing (FORTRAN integer arithmetic, integer-valued results) and
// both the constant-folded and the run-time evaluation take part.
#include <cmath>
#include <initializer_list>
#include <string>
#include <vector>

#include "stdlib/functions.h"
#include "tests/support/run_helpers.h"

namespace intgrl::testing {
namespace {

constexpr double kPi = 3.14159265358979323846;
constexpr double kE = 2.71828182845904523536;
constexpr double kTight = 1e-14;

// Calls the registered implementation of `name` with `args`.
double Call(const char* name, std::initializer_list<double> args) {
  const stdlib::Intrinsic* f = stdlib::FindIntrinsic(name);
  EXPECT_NE(f, nullptr) << name << " is not registered";
  if (f == nullptr) return NAN;
  std::vector<double> a(args);
  int n = static_cast<int>(a.size()) - (f->reads_time ? 1 : 0);
  EXPECT_GE(n, f->min_args) << name;
  if (f->max_args >= 0) {
    EXPECT_LE(n, f->max_args) << name;
  }
  return f->fn(a.data(), static_cast<int>(a.size()));
}

// Evaluates each expression as `Yk = expr` in a one-step listing and returns
// the values at TIME 0. `cards` are extra cards (PARAM, FIXED, ...).
std::vector<double> Evaluate(const std::vector<std::string>& exprs, const std::string& cards = "") {
  std::string text = "TITLE INTRINSICS\n" + cards;
  std::string print = "PRINT ";
  for (std::size_t k = 0; k < exprs.size(); ++k) {
    std::string name = "Y" + std::to_string(k + 1);
    text += name + " = " + exprs[k] + "\n";
    print += (k == 0 ? "" : ",") + name;
  }
  text += "METHOD RKSFX\nTIMER FINTIM=1.0, DELT=1.0, PRDEL=1.0\n" + print + "\nEND\nSTOP\n";
  RunOutput out = RunText(text);
  EXPECT_TRUE(out.loaded) << out.diagnostics << "\n" << text;
  EXPECT_EQ(out.status, runtime::RunStatus::Ok) << out.diagnostics;
  std::vector<double> values;
  if (out.runs.empty() || out.runs.front().rows.empty()) return std::vector<double>(exprs.size(), NAN);
  const runtime::Series& s = out.runs.front();
  for (std::size_t k = 0; k < exprs.size(); ++k) {
    int c = s.column("Y" + std::to_string(k + 1));
    values.push_back(c < 0 ? NAN : s.rows.front()[c]);
  }
  return values;
}

struct Case {
  std::string expr;
  double expected;
};

// Evaluates the cases in one listing and compares each exactly (or within
// `tolerance`).
void ExpectListingValues(const std::vector<Case>& cases, const std::string& cards = "",
                         double tolerance = 0.0) {
  std::vector<std::string> exprs;
  for (const Case& c : cases) exprs.push_back(c.expr);
  std::vector<double> got = Evaluate(exprs, cards);
  ASSERT_EQ(got.size(), cases.size());
  for (std::size_t k = 0; k < cases.size(); ++k) {
    if (tolerance == 0.0) {
      EXPECT_EQ(got[k], cases[k].expected) << cases[k].expr;
    } else {
      EXPECT_NEAR(got[k], cases[k].expected, tolerance) << cases[k].expr;
    }
  }
}

// ---------------------------------------------------------------------------
// FORTRAN library functions, called directly.

TEST(IntrinsicsFortran, AbsSqrtExpLog) {
  EXPECT_EQ(Call("ABS", {-2.5}), 2.5);
  EXPECT_EQ(Call("ABS", {2.5}), 2.5);
  EXPECT_EQ(Call("ABS", {0.0}), 0.0);
  EXPECT_EQ(Call("IABS", {-3.0}), 3.0);
  EXPECT_EQ(Call("SQRT", {2.25}), 1.5);
  EXPECT_EQ(Call("SQRT", {0.0}), 0.0);
  EXPECT_NEAR(Call("SQRT", {2.0}), 1.4142135623730951, kTight);
  EXPECT_EQ(Call("EXP", {0.0}), 1.0);
  EXPECT_NEAR(Call("EXP", {1.0}), kE, kTight);
  EXPECT_NEAR(Call("EXP", {-1.0}), 1.0 / kE, kTight);
  EXPECT_EQ(Call("ALOG", {1.0}), 0.0);
  EXPECT_NEAR(Call("ALOG", {kE}), 1.0, kTight);
  EXPECT_NEAR(Call("ALOG", {10.0}), 2.302585092994046, kTight);
  EXPECT_NEAR(Call("LOG", {kE * kE}), 2.0, kTight);
  EXPECT_NEAR(Call("ALOG10", {1000.0}), 3.0, kTight);
  EXPECT_NEAR(Call("ALOG10", {0.01}), -2.0, kTight);
  EXPECT_NEAR(Call("LOG10", {1e5}), 5.0, kTight);
}

TEST(IntrinsicsFortran, Trigonometric) {
  EXPECT_NEAR(Call("SIN", {kPi / 6}), 0.5, kTight);
  EXPECT_NEAR(Call("SIN", {-kPi / 2}), -1.0, kTight);
  EXPECT_EQ(Call("SIN", {0.0}), 0.0);
  EXPECT_NEAR(Call("COS", {kPi / 3}), 0.5, kTight);
  EXPECT_NEAR(Call("COS", {kPi}), -1.0, kTight);
  EXPECT_NEAR(Call("TAN", {kPi / 4}), 1.0, kTight);
  EXPECT_NEAR(Call("TAN", {-kPi / 3}), -std::sqrt(3.0), 1e-13);
  EXPECT_NEAR(Call("COTAN", {kPi / 4}), 1.0, kTight);
  EXPECT_NEAR(Call("COTAN", {kPi / 6}), std::sqrt(3.0), 1e-13);
}

TEST(IntrinsicsFortran, InverseTrigonometric) {
  EXPECT_NEAR(Call("ATAN", {1.0}), kPi / 4, kTight);
  EXPECT_NEAR(Call("ATAN", {-1.0}), -kPi / 4, kTight);
  EXPECT_EQ(Call("ATAN", {0.0}), 0.0);
  EXPECT_NEAR(Call("ARSIN", {0.5}), kPi / 6, kTight);
  EXPECT_NEAR(Call("ASIN", {-1.0}), -kPi / 2, kTight);
  EXPECT_NEAR(Call("ARCOS", {0.5}), kPi / 3, kTight);
  EXPECT_NEAR(Call("ACOS", {-1.0}), kPi, kTight);
  EXPECT_EQ(Call("ACOS", {1.0}), 0.0);
}

TEST(IntrinsicsFortran, Atan2Quadrants) {
  // ATAN2(Y, X): the angle of the point (X, Y), in (-pi, pi].
  EXPECT_NEAR(Call("ATAN2", {1.0, 1.0}), kPi / 4, kTight);        // first quadrant
  EXPECT_NEAR(Call("ATAN2", {1.0, -1.0}), 3 * kPi / 4, kTight);   // second
  EXPECT_NEAR(Call("ATAN2", {-1.0, -1.0}), -3 * kPi / 4, kTight); // third
  EXPECT_NEAR(Call("ATAN2", {-1.0, 1.0}), -kPi / 4, kTight);      // fourth
  EXPECT_NEAR(Call("ATAN2", {1.0, 0.0}), kPi / 2, kTight);        // on the axes
  EXPECT_NEAR(Call("ATAN2", {-1.0, 0.0}), -kPi / 2, kTight);
  EXPECT_NEAR(Call("ATAN2", {0.0, -1.0}), kPi, kTight);
  EXPECT_EQ(Call("ATAN2", {0.0, 1.0}), 0.0);
  EXPECT_NEAR(Call("ATAN2", {std::sqrt(3.0), 1.0}), kPi / 3, kTight);
}

TEST(IntrinsicsFortran, Hyperbolic) {
  // From e: sinh 1 = (e - 1/e)/2, cosh 1 = (e + 1/e)/2, tanh(1/2) = (e - 1)/(e + 1).
  EXPECT_NEAR(Call("SINH", {1.0}), (kE - 1 / kE) / 2, kTight);
  EXPECT_NEAR(Call("SINH", {-1.0}), -(kE - 1 / kE) / 2, kTight);
  EXPECT_EQ(Call("SINH", {0.0}), 0.0);
  EXPECT_NEAR(Call("COSH", {1.0}), (kE + 1 / kE) / 2, kTight);
  EXPECT_EQ(Call("COSH", {0.0}), 1.0);
  EXPECT_NEAR(Call("TANH", {0.5}), (kE - 1) / (kE + 1), kTight);
  EXPECT_NEAR(Call("TANH", {-0.5}), -(kE - 1) / (kE + 1), kTight);
  EXPECT_EQ(Call("TANH", {0.0}), 0.0);
}

TEST(IntrinsicsFortran, ErrorAndGammaFunctions) {
  EXPECT_EQ(Call("ERF", {0.0}), 0.0);
  EXPECT_NEAR(Call("ERF", {1.0}), 0.8427007929497149, kTight);  // tabulated
  EXPECT_EQ(Call("ERFC", {0.0}), 1.0);
  EXPECT_NEAR(Call("ERFC", {1.0}), 1.0 - 0.8427007929497149, kTight);
  EXPECT_NEAR(Call("GAMMA", {5.0}), 24.0, 1e-12);               // 4!
  EXPECT_NEAR(Call("GAMMA", {0.5}), std::sqrt(kPi), 1e-14);
  EXPECT_NEAR(Call("ALGAMA", {5.0}), std::log(24.0), 1e-14);
}

TEST(IntrinsicsFortran, TruncationAndRoundingIncludingNegatives) {
  // AINT / INT / IFIX truncate toward zero; NINT / ANINT round half away from zero.
  EXPECT_EQ(Call("AINT", {2.7}), 2.0);
  EXPECT_EQ(Call("AINT", {-2.7}), -2.0);
  EXPECT_EQ(Call("AINT", {-0.5}), 0.0);
  EXPECT_EQ(Call("INT", {3.999}), 3.0);
  EXPECT_EQ(Call("INT", {-3.999}), -3.0);
  EXPECT_EQ(Call("IFIX", {7.9}), 7.0);
  EXPECT_EQ(Call("IFIX", {-7.9}), -7.0);
  EXPECT_EQ(Call("NINT", {2.5}), 3.0);
  EXPECT_EQ(Call("NINT", {-2.5}), -3.0);
  EXPECT_EQ(Call("NINT", {2.4999}), 2.0);
  EXPECT_EQ(Call("NINT", {-2.6}), -3.0);
  EXPECT_EQ(Call("ANINT", {0.5}), 1.0);
  EXPECT_EQ(Call("ANINT", {-0.5}), -1.0);
  EXPECT_EQ(Call("ANINT", {-1.49}), -1.0);
}

TEST(IntrinsicsFortran, ModSignsFollowTheFirstArgument) {
  // MOD(A,P) = A - INT(A/P)*P.
  EXPECT_EQ(Call("AMOD", {7.5, 2.0}), 1.5);    // 7.5 - 3*2
  EXPECT_EQ(Call("AMOD", {-7.5, 2.0}), -1.5);  // -7.5 - (-3)*2
  EXPECT_EQ(Call("AMOD", {7.5, -2.0}), 1.5);   // 7.5 - (-3)*(-2)
  EXPECT_EQ(Call("AMOD", {-7.5, -2.0}), -1.5);
  EXPECT_EQ(Call("AMOD", {6.0, 2.0}), 0.0);
  EXPECT_EQ(Call("MOD", {7.0, 3.0}), 1.0);
  EXPECT_EQ(Call("MOD", {-7.0, 3.0}), -1.0);
  EXPECT_EQ(Call("MOD", {7.0, -3.0}), 1.0);
  EXPECT_EQ(Call("MOD", {-7.0, -3.0}), -1.0);
}

TEST(IntrinsicsFortran, SignWithZeroSecondArgumentIsPositive) {
  EXPECT_EQ(Call("SIGN", {3.0, -0.5}), -3.0);
  EXPECT_EQ(Call("SIGN", {-3.0, 2.0}), 3.0);
  EXPECT_EQ(Call("SIGN", {-3.0, -2.0}), -3.0);
  EXPECT_EQ(Call("SIGN", {-3.0, 0.0}), 3.0);  // B = 0: |A| (FORTRAN 77)
  EXPECT_EQ(Call("SIGN", {3.0, 0.0}), 3.0);
  EXPECT_EQ(Call("ISIGN", {-4.0, 0.0}), 4.0);
  EXPECT_EQ(Call("ISIGN", {4.0, -1.0}), -4.0);
}

TEST(IntrinsicsFortran, PositiveDifference) {
  EXPECT_EQ(Call("DIM", {5.0, 3.0}), 2.0);
  EXPECT_EQ(Call("DIM", {3.0, 5.0}), 0.0);
  EXPECT_EQ(Call("DIM", {-1.0, -3.0}), 2.0);
  EXPECT_EQ(Call("DIM", {2.0, 2.0}), 0.0);
  EXPECT_EQ(Call("IDIM", {3.0, 5.0}), 0.0);
  EXPECT_EQ(Call("IDIM", {9.0, 5.0}), 4.0);
}

TEST(IntrinsicsFortran, MaxMinWithTwoAndSixArguments) {
  EXPECT_EQ(Call("AMAX1", {1.0, 3.0}), 3.0);
  EXPECT_EQ(Call("AMAX1", {3.0, 1.0}), 3.0);
  EXPECT_EQ(Call("AMIN1", {1.0, 3.0}), 1.0);
  EXPECT_EQ(Call("AMAX1", {3.0, -1.0, 7.5, 2.0, 7.4, 0.0}), 7.5);
  EXPECT_EQ(Call("AMIN1", {3.0, -1.0, 7.5, 2.0, 7.4, 0.0}), -1.0);
  // All negative: the result must not be a 0 the loop started from.
  EXPECT_EQ(Call("MAX", {-5.0, -2.0, -9.0, -3.0, -7.0, -4.0}), -2.0);
  EXPECT_EQ(Call("MIN", {5.0, 2.0, 9.0, 3.0, 7.0, 4.0}), 2.0);
  // The extreme in the last and the first position.
  EXPECT_EQ(Call("MAX", {1.0, 2.0, 3.0, 4.0, 5.0, 6.0}), 6.0);
  EXPECT_EQ(Call("MIN", {-6.0, 2.0, 3.0, 4.0, 5.0, 6.0}), -6.0);
  EXPECT_EQ(Call("MAX0", {7.0, 2.0}), 7.0);
  EXPECT_EQ(Call("MIN0", {7.0, 2.0}), 2.0);
  EXPECT_EQ(Call("AMAX0", {7.0, 2.0, 9.0}), 9.0);
  EXPECT_EQ(Call("AMIN0", {7.0, 2.0, 9.0}), 2.0);
}

TEST(IntrinsicsFortran, Max1AndMin1TruncateToAnInteger) {
  // MAX1/MIN1: real arguments, INTEGER result = INT(AMAX1(...)).
  EXPECT_EQ(Call("MAX1", {7.5, 2.0}), 7.0);
  EXPECT_EQ(Call("MIN1", {-7.5, 2.0}), -7.0);
  EXPECT_EQ(Call("MAX1", {0.25, -3.5, 2.75, 1.0, 0.0, -9.0}), 2.0);
  EXPECT_EQ(Call("MIN1", {0.25, -3.5, 2.75, 1.0, 0.0, 9.0}), -3.0);
}

TEST(IntrinsicsFortran, Conversions) {
  EXPECT_EQ(Call("FLOAT", {3.0}), 3.0);
  EXPECT_EQ(Call("REAL", {-4.0}), -4.0);
  EXPECT_EQ(Call("DBLE", {0.5}), 0.5);
}

TEST(IntrinsicsFortran, ArgumentCountsInTheRegistry) {
  for (const char* name : {"AMAX1", "AMIN1", "MAX", "MIN", "MAX0", "MIN0", "AMAX0", "AMIN0"}) {
    const stdlib::Intrinsic* f = stdlib::FindIntrinsic(name);
    ASSERT_NE(f, nullptr) << name;
    EXPECT_EQ(f->min_args, 2) << name;
    EXPECT_EQ(f->max_args, -1) << name << " takes any number of arguments";
  }
  for (const char* name : {"ATAN2", "AMOD", "MOD", "SIGN", "DIM"}) {
    const stdlib::Intrinsic* f = stdlib::FindIntrinsic(name);
    ASSERT_NE(f, nullptr) << name;
    EXPECT_EQ(f->min_args, 2) << name;
    EXPECT_EQ(f->max_args, 2) << name;
  }
  // The S/360 Table 2 names and the FORTRAN 77 generic names of section 7.5.
  for (const char* name : {"EXP", "ALOG", "ALOG10", "ATAN", "SIN", "COS", "SQRT", "TANH", "ABS",
                           "IABS", "DIM", "IDIM", "AINT", "INT", "AMOD", "MOD", "AMAX0", "AMAX1",
                           "MAX0", "MAX1", "AMIN0", "AMIN1", "MIN0", "MIN1", "FLOAT", "IFIX",
                           "SIGN", "ISIGN", "ARSIN", "ARCOS", "ATAN2", "SINH", "COSH", "ERF",
                           "ERFC", "GAMMA", "ALGAMA", "COTAN", "ASIN", "ACOS", "TAN", "LOG",
                           "LOG10", "MAX", "MIN", "NINT", "ANINT", "REAL", "DBLE"}) {
    EXPECT_NE(stdlib::FindIntrinsic(name), nullptr) << name;
  }
}

// ---------------------------------------------------------------------------
// Through listings: typing and FORTRAN integer arithmetic.

TEST(IntrinsicsListing, FortranIntegerArithmetic) {
  ExpectListingValues({
      {"7/2", 3.0},
      {"-7/2", -3.0},
      {"(-7)/2", -3.0},
      {"2**(-1)", 0.0},
      {"2.**(-1)", 0.5},
      {"7./2", 3.5},
      {"7/2.", 3.5},
      {"1/2*4.", 0.0},   // (1/2)*4. = 0*4.
      {"4.*1/2", 2.0},   // (4.*1)/2 = 4./2
      {"2**3/3", 2.0},   // 8/3
      {"(-2)**3", -8.0},
      {"2.**2", 4.0},
      {"4.**0.5", 2.0},   // real exponent: pow
  });
}

TEST(IntrinsicsListing, FixedVariablesUseIntegerArithmeticAtRunTime) {
  // PARAM sets FIXED I, J at run time, so nothing here folds at compile time.
  ExpectListingValues(
      {
          {"I/J", 3.0},
          {"-I/J", -3.0},
          {"FLOAT(I)/J", 3.5},
          {"MOD(-I, J)", -1.0},
          {"I/J*J", 6.0},
          {"I/2.", 3.5},
          {"J**3", 8.0},
      },
      "FIXED I, J\nPARAM I=7, J=2\n");
}

TEST(IntrinsicsListing, RealValuesOnDataCardsForFixedVariablesAreTruncated) {
  // A FIXED variable is an INTEGER: PARAM I=7.9 stores 7 and J=-2.7 stores
  // -2 (FORTRAN's REAL to INTEGER conversion truncates), so I itself is 7,
  // I/2. = 3.5 and I/J = 7/(-2) = -3.
  ExpectListingValues(
      {
          {"I", 7.0},
          {"J", -2.0},
          {"I/2.", 3.5},
          {"I/J", -3.0},
      },
      "FIXED I, J\nPARAM I=7.9, J=-2.7\n");
}

TEST(IntrinsicsListing, IntegerResultsTakePartInIntegerDivision) {
  // Folded at compile time: the arguments are literals.
  ExpectListingValues({
      {"INT(-7.9)/2", -3.0},   // -7/2
      {"IFIX(7.9)/2", 3.0},    // 7/2
      {"NINT(6.5)/2", 3.0},    // 7/2
      {"FLOAT(7)/2", 3.5},
      {"REAL(7)/2", 3.5},
      {"DBLE(7)/2", 3.5},
      {"MOD(7,3)/2", 0.0},     // 1/2
      {"MAX(7,2)/2", 3.0},
      {"MAX(7.,2)/2", 3.5},    // a real argument makes MAX real
      {"AMAX0(7,2)/2", 3.5},
      {"MAX0(7,2)/2", 3.0},
      {"ABS(-7)/2", 3.0},
      {"IABS(-7)/2", 3.0},
      {"SIGN(7,-1)/2", -3.0},
      {"DIM(7,2)/2", 2.0},     // 5/2
      {"MAX1(7.5,2.)", 7.0},
      {"MIN1(-7.5,2.)", -7.0},
  });
}

TEST(IntrinsicsListing, IntegerResultsAtRunTime) {
  // The same with PARAM values: compiled calls, not folded ones.
  ExpectListingValues(
      {
          {"INT(B)/2", -3.0},
          {"IFIX(A)/2", 3.0},
          {"NINT(C)/2", 3.0},
          {"AINT(B)/2", -3.5},
          {"ANINT(C)/2", 3.5},
          {"MAX1(A, C)", 7.0},
          {"MIN1(B, C)", -7.0},
          {"AMOD(B, 2.)", -1.9},
          {"SIGN(A, Z)", 7.9},
          {"SIGN(A, B)", -7.9},
      },
      "PARAM A=7.9, B=-7.9, C=6.5, Z=0.\n", 1e-14);
}

TEST(IntrinsicsListing, ManyArgumentMaxMinCompile) {
  ExpectListingValues(
      {
          {"AMAX1(A, B)", 7.9},
          {"AMIN1(A, B)", -7.9},
          {"AMAX1(3., -1., A, 2., 7.4, 0.)", 7.9},
          {"AMIN1(3., -1., A, 2., B, 0.)", -7.9},
          {"MAX(-5., -2., -9., -3., -7., -4.)", -2.0},
          {"MIN(C, 2., 9., 3., 7., 4.)", 2.0},
          {"ATAN2(-1., -1.)", -3 * kPi / 4},
          {"ATAN2(B, 0.)", -kPi / 2},
      },
      "PARAM A=7.9, B=-7.9, C=6.5\n", 1e-14);
}

TEST(IntrinsicsListing, LibraryFunctionsCompile) {
  ExpectListingValues(
      {
          {"SQRT(X)", 1.5},
          {"EXP(ALOG(X))", 2.25},
          {"ALOG10(100.*X/2.25)", 2.0},
          {"SIN(PI6)", 0.5},
          {"COS(2.*PI6)", 0.5},
          {"SINH(1.)", (kE - 1 / kE) / 2},
          {"COSH(-1.)", (kE + 1 / kE) / 2},
          {"TANH(0.5)", (kE - 1) / (kE + 1)},
          {"ARSIN(0.5)", kPi / 6},
          {"ARCOS(0.5)", kPi / 3},
      },
      "PARAM X=2.25, PI6=0.52359877559829887\n", 1e-14);
}

// ---------------------------------------------------------------------------
// Switching blocks without memory (section 7.2), at and around the edges.

TEST(IntrinsicsSwitching, Limit) {
  // LIMIT(P1,P2,X): P1 if X < P1, P2 if X > P2, else X.
  EXPECT_EQ(Call("LIMIT", {-1.0, 2.0, -3.0}), -1.0);
  EXPECT_EQ(Call("LIMIT", {-1.0, 2.0, -1.0}), -1.0);
  EXPECT_EQ(Call("LIMIT", {-1.0, 2.0, -0.999}), -0.999);
  EXPECT_EQ(Call("LIMIT", {-1.0, 2.0, 0.0}), 0.0);
  EXPECT_EQ(Call("LIMIT", {-1.0, 2.0, 2.0}), 2.0);
  EXPECT_EQ(Call("LIMIT", {-1.0, 2.0, 2.001}), 2.0);
  EXPECT_EQ(Call("LIMIT", {-1.0, 2.0, 50.0}), 2.0);
}

TEST(IntrinsicsSwitching, FcnswAtAndAroundZero) {
  // FCNSW(X1,X2,X3,X4): X2 if X1 < 0, X3 if X1 = 0, X4 if X1 > 0.
  EXPECT_EQ(Call("FCNSW", {-1.0, 10.0, 20.0, 30.0}), 10.0);
  EXPECT_EQ(Call("FCNSW", {-1e-300, 10.0, 20.0, 30.0}), 10.0);
  EXPECT_EQ(Call("FCNSW", {0.0, 10.0, 20.0, 30.0}), 20.0);
  EXPECT_EQ(Call("FCNSW", {-0.0, 10.0, 20.0, 30.0}), 20.0);
  EXPECT_EQ(Call("FCNSW", {1e-300, 10.0, 20.0, 30.0}), 30.0);
  EXPECT_EQ(Call("FCNSW", {5.0, 10.0, 20.0, 30.0}), 30.0);
}

TEST(IntrinsicsSwitching, InswZeroGivesTheThirdArgument) {
  // INSW(X1,X2,X3): X2 if X1 < 0, X3 if X1 >= 0.
  EXPECT_EQ(Call("INSW", {-1.0, 2.0, 3.0}), 2.0);
  EXPECT_EQ(Call("INSW", {-1e-300, 2.0, 3.0}), 2.0);
  EXPECT_EQ(Call("INSW", {0.0, 2.0, 3.0}), 3.0);
  EXPECT_EQ(Call("INSW", {1e-300, 2.0, 3.0}), 3.0);
  EXPECT_EQ(Call("INSW", {4.0, 2.0, 3.0}), 3.0);
}

TEST(IntrinsicsSwitching, ComparEqualGivesOne) {
  // COMPAR(X1,X2): 0 if X1 < X2, 1 if X1 >= X2.
  EXPECT_EQ(Call("COMPAR", {1.0, 1.0}), 1.0);
  EXPECT_EQ(Call("COMPAR", {0.0, 0.0}), 1.0);
  EXPECT_EQ(Call("COMPAR", {0.999, 1.0}), 0.0);
  EXPECT_EQ(Call("COMPAR", {1.001, 1.0}), 1.0);
  EXPECT_EQ(Call("COMPAR", {-2.0, -1.0}), 0.0);
}

TEST(IntrinsicsSwitching, Deadsp) {
  // DEADSP(P1,P2,X): 0 on [P1,P2], X-P2 above, X-P1 below.
  EXPECT_EQ(Call("DEADSP", {-1.0, 2.0, -1.0}), 0.0);
  EXPECT_EQ(Call("DEADSP", {-1.0, 2.0, 0.0}), 0.0);
  EXPECT_EQ(Call("DEADSP", {-1.0, 2.0, 2.0}), 0.0);
  EXPECT_EQ(Call("DEADSP", {-1.0, 2.0, 2.5}), 0.5);
  EXPECT_EQ(Call("DEADSP", {-1.0, 2.0, -1.5}), -0.5);
  EXPECT_EQ(Call("DEADSP", {-1.0, 2.0, 10.0}), 8.0);
  EXPECT_EQ(Call("DEADSP", {-1.0, 2.0, -10.0}), -9.0);
}

TEST(IntrinsicsSwitching, QntzrBoundaryRule) {
  // Y = kP for (k-1/2)P < X <= (k+1/2)P: a half-way X goes down. P = 0.5
  // keeps the boundaries exact in binary.
  const double p = 0.5;
  EXPECT_EQ(Call("QNTZR", {p, 0.0}), 0.0);
  EXPECT_EQ(Call("QNTZR", {p, 0.25}), 0.0);     // (0+1/2)P: still k = 0
  EXPECT_EQ(Call("QNTZR", {p, 0.2500001}), 0.5);
  EXPECT_EQ(Call("QNTZR", {p, 0.2499999}), 0.0);
  EXPECT_EQ(Call("QNTZR", {p, -0.25}), -0.5);   // (-1+1/2)P belongs to k = -1
  EXPECT_EQ(Call("QNTZR", {p, -0.2499999}), 0.0);
  EXPECT_EQ(Call("QNTZR", {p, 0.75}), 0.5);     // (1+1/2)P: k = 1
  EXPECT_EQ(Call("QNTZR", {p, 0.7500001}), 1.0);
  EXPECT_EQ(Call("QNTZR", {p, 1.0}), 1.0);
  EXPECT_EQ(Call("QNTZR", {p, -0.75}), -1.0);   // (-2+1/2)P: k = -2
  EXPECT_EQ(Call("QNTZR", {p, -0.7499999}), -0.5);
  EXPECT_EQ(Call("QNTZR", {p, 3.1}), 3.0);      // 5.75P < 3.1 <= 6.25P: k = 6
}

// ---------------------------------------------------------------------------
// Logic blocks (section 7.4): "true" is > 0; zero is false.

struct TruthRow {
  double x1, x2;
  bool t1, t2;  // x1 > 0, x2 > 0
};

constexpr TruthRow kTruthRows[] = {
    {-1.0, -1.0, false, false}, {-1.0, 0.0, false, false}, {0.0, 0.0, false, false},
    {0.0, -2.0, false, false},  {0.0, 1.0, false, true},   {-1.0, 0.5, false, true},
    {1.0, 0.0, true, false},    {2.0, -3.0, true, false},  {1.0, 1.0, true, true},
    {1e-300, 7.0, true, true},
};

double Truth(bool b) { return b ? 1.0 : 0.0; }

TEST(IntrinsicsLogic, TruthTablesWithZeroFalse) {
  for (const TruthRow& r : kTruthRows) {
    SCOPED_TRACE(::testing::Message() << "X1=" << r.x1 << " X2=" << r.x2);
    EXPECT_EQ(Call("AND", {r.x1, r.x2}), Truth(r.t1 && r.t2));
    EXPECT_EQ(Call("IOR", {r.x1, r.x2}), Truth(r.t1 || r.t2));
    EXPECT_EQ(Call("EOR", {r.x1, r.x2}), Truth(r.t1 != r.t2));
    EXPECT_EQ(Call("NAND", {r.x1, r.x2}), Truth(!(r.t1 && r.t2)));
    EXPECT_EQ(Call("NOR", {r.x1, r.x2}), Truth(!r.t1 && !r.t2));
    EXPECT_EQ(Call("EQUIV", {r.x1, r.x2}), Truth(r.t1 == r.t2));
  }
  EXPECT_EQ(Call("NOT", {0.0}), 1.0);
  EXPECT_EQ(Call("NOT", {-1.0}), 1.0);
  EXPECT_EQ(Call("NOT", {1e-300}), 0.0);
  EXPECT_EQ(Call("NOT", {3.0}), 0.0);
}

TEST(IntrinsicsLogic, HandWrittenTruthTables) {
  // The four boolean combinations (0 = false, 1 = true), written out.
  const double f = 0.0, t = 1.0;
  EXPECT_EQ(Call("AND", {f, f}), 0.0);
  EXPECT_EQ(Call("AND", {f, t}), 0.0);
  EXPECT_EQ(Call("AND", {t, f}), 0.0);
  EXPECT_EQ(Call("AND", {t, t}), 1.0);
  EXPECT_EQ(Call("IOR", {f, f}), 0.0);
  EXPECT_EQ(Call("IOR", {f, t}), 1.0);
  EXPECT_EQ(Call("IOR", {t, f}), 1.0);
  EXPECT_EQ(Call("IOR", {t, t}), 1.0);
  EXPECT_EQ(Call("EOR", {f, f}), 0.0);
  EXPECT_EQ(Call("EOR", {f, t}), 1.0);
  EXPECT_EQ(Call("EOR", {t, f}), 1.0);
  EXPECT_EQ(Call("EOR", {t, t}), 0.0);
  EXPECT_EQ(Call("NAND", {f, f}), 1.0);
  EXPECT_EQ(Call("NAND", {f, t}), 1.0);
  EXPECT_EQ(Call("NAND", {t, f}), 1.0);
  EXPECT_EQ(Call("NAND", {t, t}), 0.0);
  EXPECT_EQ(Call("NOR", {f, f}), 1.0);
  EXPECT_EQ(Call("NOR", {f, t}), 0.0);
  EXPECT_EQ(Call("NOR", {t, f}), 0.0);
  EXPECT_EQ(Call("NOR", {t, t}), 0.0);
  EXPECT_EQ(Call("EQUIV", {f, f}), 1.0);
  EXPECT_EQ(Call("EQUIV", {f, t}), 0.0);
  EXPECT_EQ(Call("EQUIV", {t, f}), 0.0);
  EXPECT_EQ(Call("EQUIV", {t, t}), 1.0);
  EXPECT_EQ(Call("NOT", {f}), 1.0);
  EXPECT_EQ(Call("NOT", {t}), 0.0);
}

TEST(IntrinsicsLogic, InAListing) {
  ExpectListingValues({
      {"AND(1., 0.)", 0.0},
      {"IOR(0., -1.)", 0.0},
      {"IOR(0., 2.)", 1.0},
      {"NOT(0.)", 1.0},
      {"EOR(1., 1.)", 0.0},
      {"NAND(1., 1.)", 0.0},
      {"NOR(0., 0.)", 1.0},
      {"EQUIV(0., -5.)", 1.0},
      {"FCNSW(0., 1., 2., 3.)", 2.0},
      {"INSW(0., 1., 2.)", 2.0},
      {"COMPAR(3., 3.)", 1.0},
      {"LIMIT(0., 1., 1.5)", 1.0},
      {"DEADSP(-1., 1., 1.5)", 0.5},
      {"QNTZR(0.5, 0.25)", 0.0},
  });
}

// ---------------------------------------------------------------------------
// Signal sources (section 7.3): functions of TIME.

TEST(IntrinsicsSources, DirectCallsTakeTimeLast) {
  EXPECT_EQ(Call("STEP", {0.0, 0.0}), 1.0);   // STEP(0.0) is 1 from t = 0
  EXPECT_EQ(Call("STEP", {1.0, 0.999}), 0.0);
  EXPECT_EQ(Call("STEP", {1.0, 1.0}), 1.0);
  EXPECT_EQ(Call("RAMP", {1.0, 0.5}), 0.0);
  EXPECT_EQ(Call("RAMP", {1.0, 1.0}), 0.0);
  EXPECT_EQ(Call("RAMP", {1.0, 3.5}), 2.5);
  EXPECT_EQ(Call("SINE", {1.0, 2.0, 0.5, 0.999}), 0.0);
  EXPECT_NEAR(Call("SINE", {1.0, 2.0, 0.5, 1.0}), std::sin(0.5), kTight);  // phase at the delay
  EXPECT_NEAR(Call("SINE", {0.0, kPi, 0.0, 0.5}), 1.0, kTight);  // sin(pi * 0.5)
  EXPECT_NEAR(Call("SINE", {1.0, kPi / 2, kPi / 2, 3.0}), -1.0, kTight);  // sin(pi + pi/2)
}

TEST(IntrinsicsSources, StepRampSineOverTime) {
  const char* text = R"(TITLE SOURCES
S0 = STEP(0.0)
S1 = STEP(1.0)
R = RAMP(1.0)
W = SINE(0.5, 3.14159265358979, 0.25)
METHOD RKSFX
TIMER FINTIM=2.0, DELT=0.125, PRDEL=0.125
PRINT S0, S1, R, W
END
STOP
)";
  RunOutput out = RunText(text);
  ASSERT_TRUE(out.loaded) << out.diagnostics;
  ASSERT_EQ(out.runs.size(), 1u);
  const runtime::Series& s = out.runs.front();
  ASSERT_EQ(s.times.size(), 17u);
  const double pi = 3.14159265358979;
  for (std::size_t k = 0; k < s.times.size(); ++k) {
    double t = 0.125 * static_cast<double>(k);
    SCOPED_TRACE(::testing::Message() << "TIME " << t);
    EXPECT_EQ(s.times[k], t);
    EXPECT_EQ(s.rows[k][s.column("S0")], 1.0);
    EXPECT_EQ(s.rows[k][s.column("S1")], t < 1.0 ? 0.0 : 1.0);
    EXPECT_EQ(s.rows[k][s.column("R")], t < 1.0 ? 0.0 : t - 1.0);
    double w = t < 0.5 ? 0.0 : std::sin(pi * (t - 0.5) + 0.25);
    EXPECT_NEAR(s.rows[k][s.column("W")], w, 1e-14);
  }
  // Spot values worked out by hand: at t = 1, sin(pi/2 + 0.25) = cos(0.25).
  EXPECT_NEAR(ValueAt(s, "W", 1.0), 0.9689124217106447, 1e-14);
  EXPECT_NEAR(ValueAt(s, "W", 0.5), 0.24740395925452294, 1e-14);  // sin(0.25)
}

TEST(IntrinsicsSources, StepZeroDrivesAnIntegratorFromTimeZero) {
  // Y = INTGRL(0, STEP(0.0)) = TIME exactly: the step is on at every stage.
  const char* text = R"(TITLE STEP AT ZERO
Y = INTGRL(0.0, STEP(0.0))
METHOD RK5
TIMER FINTIM=1.0, DELT=0.125, PRDEL=0.25
PRINT Y
END
STOP
)";
  RunOutput out = RunText(text);
  ASSERT_TRUE(out.loaded) << out.diagnostics;
  const runtime::Series& s = out.runs.front();
  for (std::size_t k = 0; k < s.times.size(); ++k) {
    EXPECT_NEAR(s.rows[k][s.column("Y")], s.times[k], 1e-15);
  }
}

}  // namespace
}  // namespace intgrl::testing
