// The evaluator's tiers against each other: every listing, run with the
// code as the compiler made it (the reference interpreter, Code::instrs)
// and with each tier of runtime::Optimize (Code::run), and compiled to
// native code by the JIT (runtime/eval/jit.h) from either stream, gives the same
// output bit for bit, the same status, messages and counts. The listings:
// the thesis examples and small ones for what they do not use (GO TO,
// block IF, logic, integer arithmetic, intrinsics of several arguments,
// memory blocks, AFGEN, CSMP III sorting, several runs, TERMINAL).
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstring>
#include <filesystem>
#include <memory>
#include <string>
#include <thread>
#include <utility>
#include <vector>

#include "runtime/compile/compile.h"
#include "runtime/solve/integrator.h"
#include "runtime/eval/fixed_constants.h"
#include "runtime/eval/jit.h"
#include "runtime/eval/jit_do_loops.h"
#include "runtime/compile/optimize.h"
#include "tests/support/heat_listing.h"
#include "tests/support/process.h"
#include "tests/support/run_helpers.h"

namespace intgrl::testing {
namespace {

struct Listing {
  std::string name;
  std::string text;
};

struct Tier {
  const char* name;
  runtime::OptimizeOptions options;
};

const Tier kTiers[] = {
    {"threaded", {false, false, false}},
    {"simplified", {true, false, false}},
    {"hoisted", {true, true, false}},
    {"fused", {true, false, true}},
    {"optimized", {true, true, true}},
};

std::vector<Listing> Listings() {
  std::vector<Listing> out;
  for (const auto& e : std::filesystem::directory_iterator(SourcePath("examples/thesis"))) {
    if (e.path().extension() == ".csmp") {
      out.push_back({e.path().stem().string(), ReadFile(e.path().string())});
    }
  }
  out.push_back({"goto_and_block_if", R"(TITLE GO TO, BLOCK IF, LOGIC, INTEGERS
PARAM A=3.0, B=0.25
DERIVATIVE
NOSORT
      C = 2.0*A
      IF (C .GT. 5.0) GO TO 10
      D = 0.0
      GO TO 20
10    D = 1.0
20    CONTINUE
      N = 0
30    N = N + 1
      IF (N .LT. 4) GO TO 30
      I = 7/2
      IF (X .GT. 0.5 .AND. .NOT. (X .GT. 2.0)) THEN
         E = -X + MOD(X, B)
      ELSE IF (X .LE. 0.5 .OR. X .EQ. 3.0) THEN
         E = SQRT(ABS(X)) + AMAX1(X, B, C) - EXP(-X)
      ELSE
         E = X**3 + X**B + X**N + ATAN2(X, C)
      ENDIF
      F = ABS(E)/SQRT(C*C + A*B) + SIN(C)*COS(A) - ABS(X)*B/ABS(A - 2.0)
      X = INTGRL(0.0, D + F*0.01 + I + N)
METHOD RKSFX
TIMER FINTIM=2.0, DELT=0.01, PRDEL=0.05
PRINT C, D, E, F, X, N, I
END
STOP
)"});
  out.push_back({"csmp3_sorted_blocks", R"(TITLE CSMP III, MEMORY BLOCKS, TABLES
PARAM K=2.0, TAU=0.5
FUNCTION TAB = 0.0,0.0, 1.0,2.0, 2.0,3.0, 5.0,3.5
Y = REALPL(0.0, TAU, U)
A = AFGEN(TAB, TIME)
U = K*STEP(0.2) + RAMP(0.5)*0.1 + A
Z = INTGRL(0.0, Y - LIMIT(-1.0, 1.0, W))
W1 = DELAY(4, 0.25, Y)
H = STEP(1.0)
W2 = ZHOLD(H, Z)
W = W1 + W2 + SINE(0.1, 3.0, 0.0)
V = INSW(Z - 0.5, K*Y, -Y) + FCNSW(W - 1.0, 1.0, 2.0, 3.0)
AN = 2.0*AFGEN(TAB, 2.0*TIME) - NLFGEN(TAB, Z)
METHOD RKSFX
TIMER FINTIM=3.0, DELT=0.01, PRDEL=0.1
PRINT Y, U, Z, W, V, AN
END
STOP
)"});
  out.push_back({"runs_and_terminal", R"(TITLE SEVERAL RUNS, TERMINAL
PARAM G=1.0, M=2.0
INITIAL
      GM = G*M
      R = SQRT(GM)
DYNAMIC
      P = GM*COS(TIME)
DERIVATIVE
      A = (P - R*V - GM*X)/(M + 0.5)
      V = INTGRL(1.0, A)
      X = INTGRL(0.0, V)
TERMINAL
      Q = X + V
METHOD RK5
TIMER FINTIM=1.0, DELT=0.01, PRDEL=0.1
PRINT A, V, X, P, R
END
PARAM G=3.0
END
PARAM M=0.5
END
STOP
)"});
  return out;
}

// Runs `program` over `in`'s listing and returns everything it produced.
struct Output {
  runtime::RunStatus status;
  std::vector<runtime::Series> runs;
  runtime::RunStats stats;
  std::vector<std::string> messages;
};

Output RunProgram(const Interpreter& in, const runtime::Program& program, const std::string& method,
                  runtime::Tier tier = runtime::Tier::Interp, runtime::JitOptions jit = {}) {
  runtime::SeriesRecorder recorder;
  lang::DiagnosticSink diags;
  Output out;
  runtime::RunRequest request;
  request.tier = tier;
  request.jit = std::move(jit);
  // These tests prove every phase's native code against the interpreter,
  // the ones that run once a run too.
  request.jit.once_a_run_phases = true;
  const std::vector<runtime::RunSpec> specs =
      runtime::FinishRunSpecs(in.card_specs(), runtime::RunOverrides{{}, method}, program, diags);
  out.status = runtime::RunSpecs(program, specs, request, recorder, diags, &out.stats);
  out.runs = std::move(recorder.runs());
  for (const lang::Diagnostic& d : diags.all()) out.messages.push_back(d.message);
  return out;
}

bool SameBits(double x, double y) { return std::memcmp(&x, &y, sizeof x) == 0; }

void ExpectSame(const Output& ref, const Output& got) {
  EXPECT_EQ(ref.status, got.status);
  EXPECT_EQ(ref.messages, got.messages);
  EXPECT_EQ(ref.stats.steps, got.stats.steps);
  EXPECT_EQ(ref.stats.evaluations, got.stats.evaluations);
  ASSERT_EQ(ref.runs.size(), got.runs.size());
  for (std::size_t r = 0; r < ref.runs.size(); ++r) {
    const runtime::Series& a = ref.runs[r];
    const runtime::Series& b = got.runs[r];
    ASSERT_EQ(a.times.size(), b.times.size()) << "run " << r + 1;
    for (std::size_t k = 0; k < a.times.size(); ++k) {
      ASSERT_TRUE(SameBits(a.times[k], b.times[k])) << "run " << r + 1 << " row " << k;
      for (std::size_t j = 0; j < a.rows[k].size(); ++j) {
        ASSERT_TRUE(SameBits(a.rows[k][j], b.rows[k][j]))
            << a.names[j] << " at TIME " << a.times[k] << ": " << a.rows[k][j] << " vs "
            << b.rows[k][j];
      }
    }
  }
}

class OptimizerTiers : public ::testing::TestWithParam<std::string> {};

TEST_P(OptimizerTiers, AgreeBitForBitWithTheCompiledCode) {
  for (const Listing& l : Listings()) {
    SCOPED_TRACE(l.name + " METHOD " + (GetParam().empty() ? "of the listing" : GetParam()));
    Interpreter in;
    ASSERT_TRUE(in.LoadString(l.name + ".csmp", l.text)) << in.RenderDiagnostics();
    lang::DiagnosticSink diags;
    const runtime::Program raw = runtime::Compile(in.model(), diags);
    ASSERT_TRUE(raw.derivative.run.empty());
    // A method this tree does not have is an input error for every tier.
    const Output ref = RunProgram(in, raw, GetParam());
    if (ref.status != runtime::RunStatus::InputError) {
      ASSERT_FALSE(ref.runs.empty());
    }
    for (const Tier& tier : kTiers) {
      SCOPED_TRACE(tier.name);
      runtime::Program p = raw;
      runtime::Optimize(p, tier.options);
      ExpectSame(ref, RunProgram(in, p, GetParam()));
    }
    // What the interpreter itself runs.
    ExpectSame(ref, RunProgram(in, in.program(), GetParam()));
    // Native code, of the optimized stream and of the compiler's own.
    if (!runtime::JitAvailable()) continue;
    for (const runtime::Program* p : {&in.program(), &raw}) {
      SCOPED_TRACE(p == &raw ? "JIT of Code::instrs" : "JIT of Code::run");
      const Output jit = RunProgram(in, *p, GetParam(), runtime::Tier::Jit);
      ExpectSame(ref, jit);
      if (ref.status != runtime::RunStatus::InputError) {
        EXPECT_TRUE(jit.stats.jit_compiled);
        EXPECT_EQ(jit.stats.native_phases, 6);
        EXPECT_EQ(jit.stats.jit_fallbacks, std::vector<std::string>{});
        // A fixed-step Runge-Kutta method is stepped by native code too.
        const runtime::MethodInfo* method = runtime::FindMethod(GetParam());
        if (method != nullptr && method->kind == runtime::MethodKind::RungeKutta) {
          EXPECT_EQ(jit.stats.native_steps, std::vector<std::string>{GetParam()});
        }
      }
    }
  }
}

// Array loads and stores in DERIVATIVE (Load and Store, with a computed
// subscript) and the array INTGRL: every interpreter tier and the native
// code give the compiled code's bits.
constexpr const char* kArrays = R"(TITLE ARRAYS: LOADS AND STORES IN DERIVATIVE, ARRAY INTGRL
STORAGE K(3), W(3)
TABLE K(1-3)=1.0,2.0,0.5, IC(1-3)=3*1.0
FIXED I
PARAM C=0.5
NOSORT
      DO 10 I=1,3
      W(I) = C*K(I)
      X(I) = -W(I)*Y(I) + W(4-I)*0.1
   10 CONTINUE
      S = X(1) + 2.0*W(2)
SORT
Y=INTGRL(IC,X,3)
METHOD RKSFX
TIMER FINTIM=2.0, DELT=0.01, PRDEL=0.1
PRINT Y(1-3), X(2), S
END
STOP
)";

TEST(OptimizerTiers, ArraysAgreeBitForBitWithTheCompiledCode) {
  Interpreter in;
  ASSERT_TRUE(in.LoadString("arrays.csmp", kArrays)) << in.RenderDiagnostics();
  lang::DiagnosticSink diags;
  const runtime::Program raw = runtime::Compile(in.model(), diags);
  const Output ref = RunProgram(in, raw, "");
  ASSERT_FALSE(ref.runs.empty());
  for (const Tier& tier : kTiers) {
    SCOPED_TRACE(tier.name);
    runtime::Program p = raw;
    runtime::Optimize(p, tier.options);
    ExpectSame(ref, RunProgram(in, p, ""));
  }
  if (runtime::JitAvailable()) {
    const Output jit = RunProgram(in, in.program(), "", runtime::Tier::Jit);
    ExpectSame(ref, jit);
    EXPECT_EQ(jit.stats.native_phases, 6);  // no phase left to the interpreter
  }
}

INSTANTIATE_TEST_SUITE_P(Methods, OptimizerTiers,
                         ::testing::Values("", "RECT", "TRAPZ", "SIMP", "RKSFX", "RKSDP", "RK5", "RKS",
                                           "CVODE"),
                         [](const auto& info) {
                           return info.param.empty() ? std::string("ListingMethod") : info.param;
                         });

// The heat equation of examples/heat at 150 cells (DELT = 2E-5 times the
// largest eigenvalue 4*151^2 is 1.8, inside RKSFX's and RK5's stability
// intervals): the array INTGRL's copies (150 of them per phase, which the
// JIT writes as loops), the
// stencil's computed subscripts in a PROCEDURE's DO loop (Load and Store in
// a loop), and 150 states, more than the straight-line native step's 64, so
// the native step's loops over the states. Every tier and the native code
// of either stream give the reference interpreter's bits, RK5 and RKSFX
// stepped natively; CVODE's band solver too.
TEST(JitTier, ArraysAndDoLoopsOfALargeModelAgreeBitForBit) {
  Interpreter in;
  ASSERT_TRUE(in.LoadString("heat.csmp", HeatListing(150, "U1,U(1-150)"))) << in.RenderDiagnostics();
  ASSERT_EQ(in.program().state_count, 150u);
  ASSERT_GT(in.program().state_count, runtime::kStraightLineStepStates);
  lang::DiagnosticSink diags;
  const runtime::Program raw = runtime::Compile(in.model(), diags);
  for (const std::string method : {"RK5", "RKSFX", "CVODE"}) {
    SCOPED_TRACE(method);
    const Output ref = RunProgram(in, raw, method);
    ASSERT_EQ(ref.status, runtime::RunStatus::Ok);
    ASSERT_EQ(ref.runs.front().times.size(), 3u);
    for (const Tier& tier : kTiers) {
      SCOPED_TRACE(tier.name);
      runtime::Program p = raw;
      runtime::Optimize(p, tier.options);
      ExpectSame(ref, RunProgram(in, p, method));
    }
    if (!runtime::JitAvailable()) continue;
    for (const runtime::Program* p : {&in.program(), &raw}) {
      SCOPED_TRACE(p == &raw ? "JIT of Code::instrs" : "JIT of Code::run");
      const Output jit = RunProgram(in, *p, method, runtime::Tier::Jit);
      ExpectSame(ref, jit);
      EXPECT_EQ(jit.stats.native_phases, 6);
      EXPECT_EQ(jit.stats.jit_fallbacks, std::vector<std::string>{});
      if (method != "CVODE") {
        EXPECT_EQ(jit.stats.native_steps, std::vector<std::string>{method});
      }
    }
  }
}

// 65 states, one past the straight-line native step: the loop form from
// its first size on, against the C++ step. Its loops do 8 states a pass as
// one vector (jit_step.cpp): 65 is 8 passes and one state after them, both
// parts giving the C++ step's bits (150 in the test above: 18 and 6).
TEST(JitTier, NativeStepOfOneStatePastTheStraightLineFormAgrees) {
  if (!runtime::JitAvailable()) GTEST_SKIP() << "this build has no JIT";
  const int n = static_cast<int>(runtime::kStraightLineStepStates) + 1;
  Interpreter in;
  ASSERT_TRUE(in.LoadString("heat.csmp", HeatListing(n, "U1,U(" + std::to_string(n) + ")")))
      << in.RenderDiagnostics();
  for (const std::string method : {"RK5", "RECT", "SIMP", "TRAPZ", "RKSFX"}) {
    SCOPED_TRACE(method);
    const Output ref = RunProgram(in, in.program(), method);
    const Output jit = RunProgram(in, in.program(), method, runtime::Tier::Jit);
    ExpectSame(ref, jit);
    EXPECT_EQ(jit.stats.native_steps, std::vector<std::string>{method});
  }
}

// The straight-line native step reads a stage's derivatives from the slots
// DERIVATIVE copies them from (UDOT(k) of the heat equation's array INTGRL)
// only where that copy runs at every evaluation and nothing writes either
// slot after it (jit_step.cpp, StageDerivativeSlots). Here X is set again
// after the INTGRL copied it, and a GO TO skips the copy after TIME 0.5:
// the derivative slot then holds what the copy left, not X. Every
// fixed-step method gives the interpreter's bits, and the values are the
// closed forms: Y' = -Y, so Y(1) = exp(-1); in the second Y' = -Y until
// TIME 0.5 and -Y(0.5) after it (the KEEP = 1 evaluation at 0.5 still
// copies), so Y(1) = exp(-0.5)/2. RK5 at DELT 0.01 is within 1E-10 of both.
constexpr const char* kSetAgainAfterTheCopy = R"(TITLE THE INPUT OF AN INTGRL SET AGAIN AFTER IT
DERIVATIVE
NOSORT
      X = -Y
      Y = INTGRL(1.0, X)
      X = 2.0*X
METHOD RK5
TIMER FINTIM=1.0, DELT=0.01, PRDEL=0.5
PRINT Y, X
END
STOP
)";
constexpr const char* kCopySkipped = R"(TITLE AN INTGRL WHOSE INPUT COPY A GO TO SKIPS
DERIVATIVE
NOSORT
      X = -Y
      IF (TIME .GT. 0.5) GO TO 10
      Y = INTGRL(1.0, X)
   10 CONTINUE
      Z = 3.0*X
METHOD RK5
TIMER FINTIM=1.0, DELT=0.01, PRDEL=0.5
PRINT Y, X
END
STOP
)";

TEST(JitTier, TheStraightLineStepReadsTheStagesDerivativesWhereTheyStayTheDerivativesBits) {
  if (!runtime::JitAvailable()) GTEST_SKIP() << "this build has no JIT";
  const struct {
    const char* name;
    std::string text;
    double y_at_1;  // the closed form, NaN: none
  } cases[] = {
      {"set_again", kSetAgainAfterTheCopy, std::exp(-1.0)},
      {"skipped", kCopySkipped, 0.5 * std::exp(-0.5)},
      {"heat10", HeatListing(10, "U1,U(1-10)"), std::nan("")},
  };
  for (const auto& c : cases) {
    SCOPED_TRACE(c.name);
    Interpreter in;
    ASSERT_TRUE(in.LoadString(std::string(c.name) + ".csmp", c.text)) << in.RenderDiagnostics();
    ASSERT_LE(in.program().state_count, runtime::kStraightLineStepStates);
    for (const std::string method : {"RK5", "RKSFX", "RKSDP", "RECT", "TRAPZ", "SIMP"}) {
      SCOPED_TRACE(method);
      const Output ref = RunProgram(in, in.program(), method);
      ASSERT_EQ(ref.status, runtime::RunStatus::Ok);
      const Output jit = RunProgram(in, in.program(), method, runtime::Tier::Jit);
      ExpectSame(ref, jit);
      EXPECT_EQ(jit.stats.native_steps, std::vector<std::string>{method});
      if (method == "RK5" && !std::isnan(c.y_at_1)) {
        EXPECT_NEAR(jit.runs.front().rows.back().front(), c.y_at_1, 1e-10);
      }
    }
  }
}

// A stencil that reads one cell past the end (DO 20 I=2,NC reads U(NC+1)
// at its last pass): both tiers stop at the same statement, with the same
// message (the subscript, the array, the statement) and status, after the
// same evaluations.
TEST(JitTier, ASubscriptPastTheEndOfALargeArrayStopsAsInterpreted) {
  std::string text = HeatListing(200);
  const std::string loop = "DO 20 I=2,NM1";
  ASSERT_NE(text.find(loop), std::string::npos);
  text.replace(text.find(loop), loop.size(), "DO 20 I=2,NC");
  Interpreter in;
  ASSERT_TRUE(in.LoadString("heat.csmp", text)) << in.RenderDiagnostics();
  const Output ref = RunProgram(in, in.program(), "RK5");
  ASSERT_EQ(ref.status, runtime::RunStatus::RuntimeError);
  ASSERT_FALSE(ref.messages.empty());
  EXPECT_TRUE(Has(ref.messages.front(), "201")) << ref.messages.front();
  if (!runtime::JitAvailable()) return;
  const Output jit = RunProgram(in, in.program(), "RK5", runtime::Tier::Jit);
  ExpectSame(ref, jit);
  EXPECT_EQ(jit.stats.native_phases, 6);
}

// The native phases keep the slots a stream names one at a time in locals
// and write them back wherever the function returns: after a DERIVATIVE
// that stops at a subscript past the end (the DO variable I, the stencil's
// temporaries and the elements set before the fault) and after one that
// runs to its end, every slot holds the interpreter's bits.
TEST(JitTier, ThePhasesLeaveTheInterpretersSlotsAlsoAfterAFault) {
  if (!runtime::JitAvailable()) GTEST_SKIP() << "this build has no JIT";
  for (const bool past_the_end : {false, true}) {
    SCOPED_TRACE(past_the_end ? "DO 20 I=2,NC" : "DO 20 I=2,NM1");
    std::string text = HeatListing(200);
    if (past_the_end) text.replace(text.find("DO 20 I=2,NM1"), 13, "DO 20 I=2,NC");
    Interpreter in;
    ASSERT_TRUE(in.LoadString("heat.csmp", text)) << in.RenderDiagnostics();
    const runtime::Program& p = in.program();
    std::unique_ptr<runtime::NativeCode> native = runtime::NativeCode::Compile(p);
    runtime::NativeFn derivative = native->For(p.derivative);
    ASSERT_NE(derivative, nullptr);
    const std::vector<stdlib::Table> tables;  // the listing has none
    std::vector<stdlib::BlockEvent> events;
    runtime::ExecFault interpreted_fault, native_fault;
    runtime::ExecEnv env{&tables, &events, &interpreted_fault, nullptr, p.slot_count};
    std::vector<double> interpreted = p.initial_values;
    // The PARAM card's values, which a run's spec would set.
    for (const auto& [name, value] : {std::pair<const char*, double>{"NC", 200.0}, {"K", 1.0}, {"XL", 1.0}}) {
      interpreted[p.slot_of.at(name)] = value;
    }
    runtime::Execute(p.initial, p, interpreted.data(), env);
    runtime::Execute(p.ic, p, interpreted.data(), env);
    std::vector<double> slots = interpreted;
    const long long stopped_at = runtime::Execute(p.derivative, p, interpreted.data(), env);
    env.fault = &native_fault;
    EXPECT_EQ(derivative(slots.data(), &env), stopped_at);
    EXPECT_EQ(native_fault.kind, interpreted_fault.kind);
    EXPECT_TRUE(SameBits(native_fault.value, interpreted_fault.value));
    EXPECT_EQ(interpreted_fault.kind == runtime::FaultKind::None, !past_the_end);
    for (std::size_t s = 0; s < slots.size(); ++s) {
      ASSERT_TRUE(SameBits(slots[s], interpreted[s]))
          << "slot " << s << " '" << p.slot_name(static_cast<std::uint32_t>(s)) << "': " << slots[s] << " vs " << interpreted[s];
    }
  }
}

// DO loops of every kind the JIT treats apart (jit_do_loops.h): those whose
// iterations it may run unchecked (a unit step with subscripts I-1, I,
// I+1; a step of 2 with a sum carried over the iterations; a one-trip
// DO I=5,1; a step of -3; a REAL limit X = 4.7; a subscript I+M with M a
// PARAM) and those it leaves checked (the body sets I; an IF in the body).
// The trip counts and the variables after the loops are FORTRAN IV's,
// counted by hand: DO 30 I=1,12,2 runs 6 times, DO 40 I=5,1 once (I = 6
// after it), DO 50 I=12,1,-3 at 12, 9, 6, 3 (I = 0 after it), DO 60 I=1,X
// 4 times, DO 70 with I = I + 1 in its body at 1, 3, ..., 11 (I = 13
// after it); S2 = TIME * (0.5 + 1.5 + ... + 5.5) = 18 TIME, so Y = 9
// TIME^2. Both tiers give the same bits.
const char* const kDoLoops = R"(TITLE DO LOOPS: STEPS, TRIPS, OFFSETS, A MODIFIED VARIABLE
STORAGE A(12), B(12)
FIXED I, N, M, NT2, NT4, NT5, NT6, NT7, I4, I5, I7
PARAM M=2, X=4.7
INITIAL
NOSORT
      N = 12
      DO 10 I=1,N
      A(I) = 0.5*I
   10 CONTINUE
DYNAMIC
NOSORT
      DO 20 I=2,11
      B(I) = (A(I-1) - 2.0*A(I)) + A(I+1) + TIME
   20 CONTINUE
      S2 = 0.0
      NT2 = 0
      DO 30 I=1,N,2
      S2 = S2 + A(I)*TIME
      NT2 = NT2 + 1
   30 CONTINUE
      NT4 = 0
      DO 40 I=5,1
      NT4 = NT4 + 1
   40 CONTINUE
      I4 = I
      NT5 = 0
      DO 50 I=N,1,-3
      B(I) = B(I) + A(I)*TIME
      NT5 = NT5 + 1
   50 CONTINUE
      I5 = I
      NT6 = 0
      DO 60 I=1,X
      B(I) = B(I) - TIME
      NT6 = NT6 + 1
   60 CONTINUE
      NT7 = 0
      DO 70 I=1,N
      B(I) = B(I) + 1.0
      I = I + 1
      NT7 = NT7 + 1
   70 CONTINUE
      I7 = I
      DO 80 I=1,10
      B(I) = B(I) + A(I+M)
   80 CONTINUE
      DO 90 I=1,N
      IF (A(I) .GT. 2.0) B(I) = B(I) + 2.0
   90 CONTINUE
      Y = INTGRL(0.0, S2)
TIMER FINTIM=1.0, DELT=0.25, PRDEL=0.5
METHOD RK5
PRINT Y, S2, NT2, NT4, I4, NT5, I5, NT6, NT7, I7, B(1-12)
END
STOP
)";

double LastValue(const Output& out, const std::string& name) {
  const runtime::Series& s = out.runs.back();
  const auto at = std::find(s.names.begin(), s.names.end(), name);
  EXPECT_NE(at, s.names.end()) << name;
  return at == s.names.end() ? 0.0 : s.rows.back()[static_cast<std::size_t>(at - s.names.begin())];
}

TEST(JitTier, DoLoopsAgreeBitForBitWhetherTheirIterationsRunCheckedOrNot) {
  Interpreter in;
  ASSERT_TRUE(in.LoadString("loops.csmp", kDoLoops)) << in.RenderDiagnostics();
  const Output ref = RunProgram(in, in.program(), "");
  ASSERT_EQ(ref.status, runtime::RunStatus::Ok);
  const std::pair<const char*, double> counted[] = {{"NT2", 6}, {"NT4", 1}, {"I4", 6}, {"NT5", 4}, {"I5", 0},
                                                    {"NT6", 4}, {"NT7", 6}, {"I7", 13}, {"S2", 18}, {"Y", 9}};
  for (const auto& [name, value] : counted) EXPECT_EQ(LastValue(ref, name), value) << name;
  if (!runtime::JitAvailable()) return;
  const Output jit = RunProgram(in, in.program(), "", runtime::Tier::Jit);
  ExpectSame(ref, jit);
  EXPECT_EQ(jit.stats.native_phases, 6);
  // After one DERIVATIVE every slot holds the interpreter's bits: the
  // variables and temporaries the checked last iterations leave.
  const runtime::Program& p = in.program();
  std::unique_ptr<runtime::NativeCode> native = runtime::NativeCode::Compile(p);
  ASSERT_NE(native->For(p.derivative), nullptr);
  const std::vector<stdlib::Table> tables;
  std::vector<stdlib::BlockEvent> events;
  runtime::ExecFault fault;
  runtime::ExecEnv env{&tables, &events, &fault, nullptr, p.slot_count};
  std::vector<double> interpreted = p.initial_values;
  interpreted[p.slot_of.at("M")] = 2.0;
  interpreted[p.slot_of.at("X")] = 4.7;
  interpreted[p.system_slot(runtime::SystemSlot::Time)] = 0.75;
  runtime::Execute(p.initial, p, interpreted.data(), env);
  std::vector<double> slots = interpreted;
  EXPECT_EQ(runtime::Execute(p.derivative, p, interpreted.data(), env), -1);
  EXPECT_EQ(native->For(p.derivative)(slots.data(), &env), -1);
  for (std::size_t s = 0; s < slots.size(); ++s) {
    ASSERT_TRUE(SameBits(slots[s], interpreted[s]))
        << "slot " << s << " '" << p.slot_name(static_cast<std::uint32_t>(s)) << "': " << slots[s] << " vs " << interpreted[s];
  }
}

// Which of those loops the JIT may run unchecked: all but DO 70 (its body
// sets I) and DO 90 (its IF jumps); DO 20's body has four elements, each
// I plus a constant's slot or I itself.
TEST(JitTier, FindsTheDoLoopsWhoseSubscriptsFollowTheirVariable) {
  Interpreter in;
  ASSERT_TRUE(in.LoadString("loops.csmp", kDoLoops)) << in.RenderDiagnostics();
  const runtime::Program& p = in.program();
  const std::vector<runtime::Instr>& stream = p.derivative.run;
  std::vector<bool> starts_block(stream.size() + 1, false);
  std::vector<std::size_t> jumps_back;
  for (std::size_t i = 0; i < stream.size(); ++i) {
    const runtime::Instr& in = stream[i];
    if (in.op == runtime::Op::Jump) {
      starts_block[in.a] = true;
      if (in.a < i) jumps_back.push_back(i);
    }
    if (in.op == runtime::Op::JumpIfNotGe || in.op == runtime::Op::JumpIfNotGt) starts_block[in.aux] = true;
    if (in.op == runtime::Op::JumpIfZero) starts_block[in.b] = true;
    if (in.op == runtime::Op::Jump || in.op == runtime::Op::JumpIfZero || in.op == runtime::Op::JumpIfNotGe ||
        in.op == runtime::Op::JumpIfNotGt) {
      starts_block[i + 1] = true;
    }
  }
  ASSERT_EQ(jumps_back.size(), 8u);  // DO 20 to DO 90
  std::vector<bool> found;
  for (std::size_t j : jumps_back) found.push_back(runtime::FindDoLoop(stream, j, starts_block).found());
  EXPECT_EQ(found, (std::vector<bool>{true, true, true, true, true, false, true, false}));
  const runtime::DoLoop first = runtime::FindDoLoop(stream, jumps_back.front(), starts_block);
  ASSERT_EQ(first.accesses.size(), 4u);
  EXPECT_EQ(first.var, p.slot_of.at("I"));
  for (const runtime::DoLoopAccess& a : first.accesses) {
    if (a.offset != runtime::DoLoopAccess::kNoOffset) {
      EXPECT_EQ(std::abs(p.initial_values[a.offset]), 1.0);
    }
  }
}

// A subscript that leaves its array at a DO loop's last pass, below its
// first element (DO I=12,1,-3 reading A(I-3): A(0) at I = 3) or past its
// end through a PARAM offset (A(I+M), M = 3: A(13) at I = 10): the JIT's
// check before the loop fails, the checked iterations run, and both tiers
// stop at the same statement with the same message after the same
// evaluations.
TEST(JitTier, ADoLoopWhoseSubscriptWouldLeaveItsArrayStopsAsInterpreted) {
  const std::pair<const char*, const char*> loops[] = {
      {"      DO 20 I=12,1,-3\n      B(I) = A(I-3) + TIME\n", "0"},
      {"      DO 20 I=1,10\n      B(I) = A(I+M) + TIME\n", "13"}};
  for (const auto& [loop, subscript] : loops) {
    SCOPED_TRACE(loop);
    const std::string text = std::string("STORAGE A(12), B(12)\nFIXED I, M\nPARAM M=3\nNOSORT\n") + loop +
                             "   20 CONTINUE\nY = INTGRL(0.0, B(1))\nTIMER FINTIM=1.0, DELT=0.5, PRDEL=0.5\n"
                             "PRINT Y\nEND\nSTOP\n";
    Interpreter in;
    ASSERT_TRUE(in.LoadString("fault.csmp", text)) << in.RenderDiagnostics();
    const Output ref = RunProgram(in, in.program(), "RK5");
    ASSERT_EQ(ref.status, runtime::RunStatus::RuntimeError);
    ASSERT_FALSE(ref.messages.empty());
    EXPECT_TRUE(Has(ref.messages.front(), subscript)) << ref.messages.front();
    if (!runtime::JitAvailable()) continue;
    const Output jit = RunProgram(in, in.program(), "RK5", runtime::Tier::Jit);
    ExpectSame(ref, jit);
    EXPECT_EQ(jit.stats.native_phases, 6);
  }
}

// --ibm-float programs (HexRound after every REAL operation, states
// truncated at every evaluation): native code gives the interpreter's bits.
TEST(JitTier, AgreesUnderIbmFloat) {
  if (!runtime::JitAvailable()) GTEST_SKIP() << "this build has no JIT";
  for (const Listing& l : Listings()) {
    SCOPED_TRACE(l.name);
    Options options;
    options.ibm_float = true;
    Interpreter in(options);
    ASSERT_TRUE(in.LoadString(l.name + ".csmp", l.text)) << in.RenderDiagnostics();
    ASSERT_TRUE(in.program().hex_float);
    const Output ref = RunProgram(in, in.program(), "");
    const Output jit = RunProgram(in, in.program(), "", runtime::Tier::Jit);
    ExpectSame(ref, jit);
    EXPECT_EQ(jit.stats.native_phases, 6);
  }
}

// Native code stops where and as the interpreter stops, with the same
// message (statement, kind of fault) and status: a GO TO loop that never
// ends (Jump), a computed subscript out of range on either side (Load at
// I = 4 at TIME 3, Store at 4 in a DO loop at TIME 0) and IMPL's iteration
// limit (Fail: Y = 2Y + 1 diverges).
TEST(JitTier, StopsAsInterpreted) {
  if (!runtime::JitAvailable()) GTEST_SKIP() << "this build has no JIT";
  const char* listings[] = {
      "INITIAL\nNOSORT\n10 X = X + 1.0\n   GO TO 10\nDYNAMIC\nY = INTGRL(0.0, X)\nMETHOD RK5\n"
      "TIMER FINTIM=1\nEND\n",
      "STORAGE A(3)\nFIXED I\nNOSORT\nI = 1 + TIME\nB = A(I)\nMETHOD RECT\n"
      "TIMER FINTIM=5.0, DELT=0.5, PRDEL=0.5\nPRINT B\nEND\nSTOP\n",
      "STORAGE A(3)\nFIXED I\nNOSORT\n      DO 10 I=1,4\n      A(I) = I\n   10 CONTINUE\n"
      "X = INTGRL(0.0, A(1))\nTIMER FINTIM=1.0, DELT=0.5, PRDEL=0.5\nPRINT X\nEND\nSTOP\n",
      "Y = IMPL(1.0, 1.0E-6, FY)\nFY = 2.0*Y + 1.0\nX = INTGRL(0.0, Y)\n"
      "TIMER FINTIM=1.0, DELT=0.5, PRDEL=0.5\nPRINT Y\nEND\nSTOP\n"};
  for (const char* text : listings) {
    SCOPED_TRACE(text);
    Interpreter in;
    ASSERT_TRUE(in.LoadString("stop.csmp", text)) << in.RenderDiagnostics();
    const Output ref = RunProgram(in, in.program(), "");
    ASSERT_EQ(ref.status, runtime::RunStatus::RuntimeError);
    ASSERT_FALSE(ref.messages.empty());
    const Output jit = RunProgram(in, in.program(), "", runtime::Tier::Jit);
    ExpectSame(ref, jit);
    EXPECT_EQ(jit.stats.native_phases, 6);
  }
}

// The literals no code writes may be IR constants in the phases: the
// JIT folds the start a DO loop's variable is set to (DO 10 I=2,NM1 and
// DO 20 J=1,3,2 below) and its check, but no operation of constants alone,
// which LLVM would fold at compile time: the compiler leaves 1.0/0.0 for
// run time, whose division-by-zero flag the fault check reads (AMIN1 drops
// the infinity), so native code must divide too and stop where the
// interpreter stops. Without the fault the values agree bit for bit under
// every fixed-step method.
TEST(JitTier, ReadsTheFixedConstantsAsConstantsButDividesByAConstantZeroAtRunTime) {
  if (!runtime::JitAvailable()) GTEST_SKIP() << "this build has no JIT";
  const std::string model =
      "TITLE FIXED CONSTANTS\nSTORAGE W(4)\nFIXED I, J, NM1\nPARAM A=3.0, NM1=3\n"
      "X = INTGRL(1.0, XD)\nXD = -2.0*X + 0.5*(X - A) + W(2)\n"
      "Y = INTGRL(0.0, YD)\nYD = AMIN1(X*2.0, 0.25) - (X + 1.5)/4.0 + W(3)\n"
      "PROCEDURE W=SPREAD(X, Y)\n      W(1) = X\n      DO 10 I=2,NM1\n      W(I) = 0.5*(W(I-1) - Y)\n"
      "   10 CONTINUE\n      DO 20 J=1,3,2\n      W(J+1) = W(J+1) + 0.25*W(J)\n   20 CONTINUE\nENDPRO\n";
  const std::string tail = "TIMER FINTIM=1.0, DELT=0.125, PRDEL=0.25\nPRINT X, Y, W(1-4)\nEND\nSTOP\n";
  for (const char* method : {"RK5", "RKSFX", "RECT", "SIMP", "TRAPZ"}) {
    SCOPED_TRACE(method);
    Interpreter in;
    ASSERT_TRUE(in.LoadString("fixed.csmp", model + tail)) << in.RenderDiagnostics();
    const Output ref = RunProgram(in, in.program(), method);
    ASSERT_EQ(ref.status, runtime::RunStatus::Ok);
    ExpectSame(ref, RunProgram(in, in.program(), method, runtime::Tier::Jit));
  }
  Interpreter in;
  ASSERT_TRUE(in.LoadString("fixed.csmp", model + "Z = AMIN1(1.0, 1.0/0.0)\n" + tail)) << in.RenderDiagnostics();
  const Output ref = RunProgram(in, in.program(), "RK5");
  ASSERT_EQ(ref.status, runtime::RunStatus::RuntimeError);
  ASSERT_FALSE(ref.messages.empty());
  EXPECT_NE(ref.messages.front().find("1 / 0"), std::string::npos) << ref.messages.front();
  const Output jit = RunProgram(in, in.program(), "RK5", runtime::Tier::Jit);
  ExpectSame(ref, jit);
  EXPECT_EQ(jit.stats.native_phases, 6);
}

// Which slots FixedConstantSlots calls fixed: the literals (2.0, 0.5)
// that nothing writes, not a PARAM, a state, a variable or TIME; none in a
// program that calls a block, which gets the whole slot array.
TEST(JitTier, TheFixedConstantsAreTheLiteralsNoCodeWrites) {
  Interpreter in;
  ASSERT_TRUE(in.LoadString("fixed.csmp",
                            "PARAM A=3.0\nX = INTGRL(1.0, XD)\nXD = -2.0*X + 0.5*A\n"
                            "TIMER FINTIM=1.0, DELT=0.125\nPRINT X\nEND\nSTOP\n"))
      << in.RenderDiagnostics();
  const runtime::Program& p = in.program();
  const std::vector<bool> fixed = runtime::FixedConstantSlots(p);
  ASSERT_EQ(fixed.size(), p.slot_count);
  int literals = 0;
  for (std::uint32_t s = 0; s < p.slot_count; ++s) {
    if (!p.named(s) && (p.initial_values[s] == 2.0 || p.initial_values[s] == 0.5)) {
      EXPECT_TRUE(fixed[s]) << "slot " << s;
      ++literals;
    }
  }
  EXPECT_EQ(literals, 2);
  for (const char* name : {"A", "X", "XD", "TIME"}) EXPECT_FALSE(fixed[p.find(name)]) << name;
  Interpreter with_block;
  ASSERT_TRUE(with_block.LoadString("block.csmp",
                                    "X = INTGRL(1.0, XD)\nXD = -2.0*X + XL\nXL = DELAY(10, 0.5, X)\n"
                                    "TIMER FINTIM=1.0, DELT=0.125\nPRINT X\nEND\nSTOP\n"))
      << with_block.RenderDiagnostics();
  const std::vector<bool> none = runtime::FixedConstantSlots(with_block.program());
  EXPECT_EQ(std::count(none.begin(), none.end(), true), 0);
}

// Opcodes the JIT does not know leave their phase to the interpreter, and
// the results do not change: every phase with a block call (memory blocks,
// AFGEN) or an addition is interpreted, the others run natively.
TEST(JitTier, FallsBackToTheInterpreterForUnknownOpcodes) {
  if (!runtime::JitAvailable()) GTEST_SKIP() << "this build has no JIT";
  const std::vector<std::vector<runtime::Op>> refusals = {
      {runtime::Op::Block}, {runtime::Op::Add, runtime::Op::Mov2}, {runtime::Op::Halt}};
  for (const Listing& l : Listings()) {
    SCOPED_TRACE(l.name);
    Interpreter in;
    ASSERT_TRUE(in.LoadString(l.name + ".csmp", l.text)) << in.RenderDiagnostics();
    const Output ref = RunProgram(in, in.program(), "");
    for (const std::vector<runtime::Op>& refuse : refusals) {
      SCOPED_TRACE(runtime::OpName(refuse[0]));
      runtime::JitOptions refusing;
      refusing.refuse = refuse;
      const Output jit = RunProgram(in, in.program(), "", runtime::Tier::Jit, refusing);
      ExpectSame(ref, jit);
      int refused_phases = 0;
      for (const runtime::Code* c : {&in.program().initial, &in.program().ic, &in.program().step_start,
                                     &in.program().derivative, &in.program().terminal,
                                     &in.program().event_times}) {
        bool has = false;
        for (const runtime::Instr& i : c->run) has = has || std::count(refuse.begin(), refuse.end(), i.op) > 0;
        refused_phases += has ? 1 : 0;
      }
      EXPECT_EQ(jit.stats.native_phases, 6 - refused_phases);
      EXPECT_EQ(jit.stats.jit_fallbacks.size(), static_cast<std::size_t>(refused_phases));
    }
  }
}

// An opcode the code generator has never heard of (as when another opcode
// is added to opcodes.def and not to the JIT) is a fallback, not an error.
TEST(JitTier, AnOpcodeItDoesNotKnowIsInterpreted) {
  if (!runtime::JitAvailable()) GTEST_SKIP() << "this build has no JIT";
  Interpreter in;
  ASSERT_TRUE(in.LoadFile(SourcePath("examples/thesis/appendix_b_sine.csmp")));
  runtime::Program p = in.program();
  p.derivative.run.insert(p.derivative.run.begin(), runtime::Instr{static_cast<runtime::Op>(0xFFFF)});
  p.derivative.run_origin.insert(p.derivative.run_origin.begin(), 0);
  runtime::JitOptions all_phases;
  all_phases.once_a_run_phases = true;
  auto native = runtime::NativeCode::Compile(p, all_phases);
  EXPECT_EQ(native->For(p.derivative), nullptr);
  EXPECT_NE(native->For(p.initial), nullptr);
  EXPECT_NE(native->For(p.step_start), nullptr);
  EXPECT_EQ(native->native_phases(), 5);
  ASSERT_EQ(native->fallbacks().size(), 1u);
  EXPECT_EQ(native->fallbacks()[0], "DERIVATIVE: opcode ?");
}

// By default the JIT compiles only the phases that run at every step or
// evaluation; INITIAL, the initial conditions and TERMINAL, which run once
// a run, are left to the interpreter (their results are the same either
// way: the tests above compile them too and compare).
TEST(JitTier, ThePhasesThatRunOnceARunAreInterpretedByDefault) {
  if (!runtime::JitAvailable()) GTEST_SKIP() << "this build has no JIT";
  Interpreter in;
  ASSERT_TRUE(in.LoadFile(SourcePath("examples/thesis/appendix_b_sine.csmp")));
  const runtime::Program& p = in.program();
  auto native = runtime::NativeCode::Compile(p);
  EXPECT_EQ(native->For(p.initial), nullptr);
  EXPECT_EQ(native->For(p.ic), nullptr);
  EXPECT_EQ(native->For(p.terminal), nullptr);
  EXPECT_NE(native->For(p.step_start), nullptr);
  EXPECT_NE(native->For(p.derivative), nullptr);
  EXPECT_NE(native->For(p.event_times), nullptr);
  EXPECT_EQ(native->native_phases(), 3);
  EXPECT_EQ(native->fallbacks(), std::vector<std::string>{});
}

const char* const kLongRun = R"(TITLE A LONG RUN
PARAM W=3.0, Z=0.1
DERIVATIVE
      A = -2.0*Z*W*V - W*W*X + SIN(TIME)
      V = INTGRL(1.0, A)
      X = INTGRL(0.0, V)
METHOD RK5
TIMER FINTIM=10.0, DELT=0.0001, PRDEL=0.5
PRINT A, V, X
END
STOP
)";

// Tier::Auto: a run planned to make more than kJitAfterEvaluations
// evaluations (RK5's 6 stages x 100,000 steps) starts compiling on a
// second thread at once and goes on interpreting; it switches to native
// code at an accepted point once the code is ready. The test makes it wait
// at the first accepted point after evaluation 3,000 so the switch falls
// there: the run gives the interpreter's bits, with the native RK5 step.
TEST(JitTier, AutoCompilesInTheBackgroundAndSwitchesMidRun) {
  Interpreter in;
  ASSERT_TRUE(in.LoadString("long.csmp", kLongRun));
  const Output ref = RunProgram(in, in.program(), "");
  ASSERT_GT(ref.stats.evaluations, runtime::kJitAfterEvaluations);
  runtime::JitOptions jit;
  jit.wait_for_background_at = 3'000;
  const Output automatic = RunProgram(in, in.program(), "", runtime::Tier::Auto, jit);
  ExpectSame(ref, automatic);
  EXPECT_EQ(automatic.stats.jit_compiled, runtime::JitAvailable());
  EXPECT_FALSE(automatic.stats.jit_unfinished);
  if (runtime::JitAvailable()) {
    EXPECT_EQ(automatic.stats.native_phases, 6);
    // Accepted points come every DELT (6 evaluations, and the one at the
    // point itself): the switch is within a step of evaluation 3,000.
    EXPECT_GE(automatic.stats.jit_native_from, 3'000);
    EXPECT_LE(automatic.stats.jit_native_from, 3'000 + 7);
    EXPECT_EQ(automatic.stats.native_steps, std::vector<std::string>{"RK5"});
  }
}

// A run not planned to be long (FINTIM = 1 announces 60,000 evaluations)
// that turns out long (CONTINUE runs after it, here: a second run deck
// that goes on to FINTIM = 10) starts its compile at the 300,000th
// evaluation, and agrees.
TEST(JitTier, AutoStartsCompilingAtTheThresholdWhenTheRunsGrowLong) {
  std::string text = kLongRun;
  text.replace(text.find("FINTIM=10.0"), 11, "FINTIM=1.0");
  text.replace(text.find("END\nSTOP"), 8, "END\nTIMER FINTIM=3.0\nCONTINUE\nTIMER FINTIM=6.0\nCONTINUE\nTIMER FINTIM=9.0\nCONTINUE\nSTOP");
  Interpreter in;
  ASSERT_TRUE(in.LoadString("grow.csmp", text)) << text;
  const Output ref = RunProgram(in, in.program(), "");
  ASSERT_EQ(ref.runs.size(), 4u);
  runtime::JitOptions jit;
  jit.wait_for_background_at = runtime::kJitAfterEvaluations;
  const Output automatic = RunProgram(in, in.program(), "", runtime::Tier::Auto, jit);
  ExpectSame(ref, automatic);
  if (runtime::JitAvailable()) {
    EXPECT_TRUE(automatic.stats.jit_compiled);
    EXPECT_GE(automatic.stats.jit_native_from, runtime::kJitAfterEvaluations);
    EXPECT_LE(automatic.stats.jit_native_from, runtime::kJitAfterEvaluations + 7);
  }
}

// Without waiting, wherever the switch falls (or if the compile is not done
// when the run ends), the results are the interpreter's.
TEST(JitTier, AutoAgreesWhereverTheSwitchFalls) {
  Interpreter in;
  ASSERT_TRUE(in.LoadString("long.csmp", kLongRun));
  const Output ref = RunProgram(in, in.program(), "");
  const Output automatic = RunProgram(in, in.program(), "", runtime::Tier::Auto);
  ExpectSame(ref, automatic);
  EXPECT_NE(automatic.stats.jit_compiled, automatic.stats.jit_unfinished);
}

// A run planned long, without the test knob: on one or two cores the run
// waits while the phases and the step compile on two threads, and is
// native from its first accepted point (the evaluation at TIME 0); with
// three or more it interprets meanwhile and switches later. Either way the
// bits are the interpreter's.
TEST(JitTier, AutoWaitsForAPlannedCompileOnTwoCoresOrFewer) {
  if (!runtime::JitAvailable()) GTEST_SKIP() << "this build has no JIT";
  Interpreter in;
  ASSERT_TRUE(in.LoadString("long.csmp", kLongRun));
  const Output ref = RunProgram(in, in.program(), "");
  const Output automatic = RunProgram(in, in.program(), "", runtime::Tier::Auto);
  ExpectSame(ref, automatic);
  EXPECT_TRUE(automatic.stats.jit_compiled);
  EXPECT_EQ(automatic.stats.native_steps, std::vector<std::string>{"RK5"});
  if (std::thread::hardware_concurrency() < 3) {
    EXPECT_EQ(automatic.stats.jit_native_from, 1);
  } else {
    EXPECT_GE(automatic.stats.jit_native_from, 1);
  }
}

// A short run never compiles: Tier::Auto is the Interpreter's default.
TEST(JitTier, AutoDoesNotCompileAShortRun) {
  Options options;
  options.overrides["FINTIM"] = 1.0;
  Interpreter short_run(options);
  ASSERT_TRUE(short_run.LoadString("long.csmp", kLongRun));
  runtime::SeriesRecorder recorder;
  runtime::RunStats stats;
  EXPECT_EQ(short_run.Run(recorder, &stats), runtime::RunStatus::Ok);
  EXPECT_LT(stats.evaluations, runtime::kJitAfterEvaluations);
  EXPECT_FALSE(stats.jit_compiled);
  EXPECT_FALSE(stats.jit_unfinished);
}

// The optimizer removes work: Appendix B's DERIVATIVE runs fewer than half
// of the compiled instructions, and hoisting moves its loop-invariant values
// (COS(PH), SIN(PH), IM+SM*R**2, SM*Z2DOT*R, ...) to INITIAL and DYNAMIC.
TEST(Optimizer, ShortensAppendixB) {
  Interpreter in;
  ASSERT_TRUE(in.LoadFile(SourcePath("examples/thesis/appendix_b_sine.csmp")));
  lang::DiagnosticSink diags;
  runtime::Program unhoisted = runtime::Compile(in.model(), diags);
  runtime::Optimize(unhoisted, runtime::OptimizeOptions{true, false, true});
  const runtime::Program& p = in.program();
  EXPECT_LT(p.derivative.run.size(), p.derivative.instrs.size() / 2);
  EXPECT_LT(p.derivative.run.size(), unhoisted.derivative.run.size());
  EXPECT_GT(p.initial.run.size(), unhoisted.initial.run.size());
  EXPECT_GT(p.step_start.run.size(), unhoisted.step_start.run.size());
  EXPECT_EQ(p.derivative.run.back().op, runtime::Op::Halt);
  EXPECT_GT(p.slot_count, unhoisted.slot_count);
}

}  // namespace
}  // namespace intgrl::testing
