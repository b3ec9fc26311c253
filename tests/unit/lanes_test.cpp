// Lanes (runtime/run/lane_group.h): W runs of one model made at once, one
// per SIMD lane, against the same runs made one at a time by the reference
// interpreter. Each lane's arithmetic is its scalar run's, operation for
// operation, except the transcendental functions, which the lanes take from
// SLEEF (runtime/eval/vector_math.h) and the scalar run from glibc. So where
// a model's results do not depend on them, every expected value here is the
// scalar run's own output, bit for bit: the status, the messages, the step
// and evaluation counts and every output row. Where they do (the thesis
// listings with a nonzero ZM, below), the lanes are compared with each other
// bit for bit, for every W and lane position, and with the scalar run to
// 1e-12 of each variable's range. Where a test also states a number (a
// FINISH time, a level an IF holds a state at), it is derived in the test
// from the model's equations.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstring>
#include <filesystem>
#include <string>
#include <vector>

#include "intgrl/sweep.h"
#include "runtime/common/number_format.h"
#include "runtime/eval/jit.h"
#include "runtime/eval/vector_math.h"
#include "runtime/methods/method_table.h"
#include "runtime/run/lane_group.h"
#include "runtime/run/run.h"
#include "runtime/run/run_specs.h"
#include "runtime/sweep/lane_plan.h"
#include "tests/support/cpu_lanes.h"
#include "tests/support/process.h"
#include "tests/support/run_helpers.h"

namespace intgrl::testing {
namespace {

// One run of a listing with its overrides (--set values, --method).
struct Job {
  std::map<std::string, double> set;
  std::string method;
};

struct Output {
  runtime::RunStatus status = runtime::RunStatus::Ok;
  std::vector<runtime::Series> runs;
  runtime::RunStats stats;
  std::vector<std::string> messages;
};

Output RunJob(const Interpreter& in, const Job& job, const runtime::RunRequest& request) {
  runtime::SeriesRecorder recorder;
  lang::DiagnosticSink diags;
  Output out;
  const std::vector<runtime::RunSpec> specs =
      runtime::FinishRunSpecs(in.card_specs(), runtime::RunOverrides{job.set, job.method}, in.program(), diags);
  out.status = runtime::RunSpecs(in.program(), specs, request, recorder, diags, &out.stats);
  out.runs = std::move(recorder.runs());
  for (const lang::Diagnostic& d : diags.all()) out.messages.push_back(d.message);
  return out;
}

// The job alone, interpreted, within `limits`.
Output Scalar(const Interpreter& in, const Job& job, const runtime::RunLimits& limits = {}) {
  runtime::RunRequest request = in.MakeRequest();
  request.tier = runtime::Tier::Interp;
  request.limits = limits;
  return RunJob(in, job, request);
}

// What a lane group of `width` made of `jobs`: lane l takes jobs l, l +
// width, ... in order (so the same job sits in another lane for another
// width), each run a lane of the group.
struct LaneOutputs {
  std::vector<Output> outputs;
  long long lane_steps = 0;
  long long group_steps = 0;
  long long kept_steps = 0;
  long long group_calls = 0;
  std::vector<std::string> scalar_reasons;
};

LaneOutputs Lanes(const Interpreter& in, const std::vector<Job>& jobs, int width,
                  const runtime::RunLimits& limits = {}) {
  std::shared_ptr<runtime::NativeCode> native = runtime::NativeCode::Compile(in.program());
  runtime::LaneGroup group(*native, width);
  LaneOutputs out;
  out.outputs.resize(jobs.size());
  group.Run([&](int lane) {
    runtime::RunRequest request = in.MakeRequest();
    request.native = native;
    request.lanes = &group;
    request.limits = limits;
    for (std::size_t j = static_cast<std::size_t>(lane); j < jobs.size(); j += static_cast<std::size_t>(width)) {
      out.outputs[j] = RunJob(in, jobs[j], request);
    }
  });
  out.lane_steps = group.lane_steps();
  out.group_steps = group.group_steps();
  out.kept_steps = group.kept_steps();
  out.group_calls = group.group_calls();
  out.scalar_reasons = group.scalar_reasons();
  return out;
}

bool SameBits(double x, double y) { return std::memcmp(&x, &y, sizeof x) == 0; }

void ExpectSame(const Output& ref, const Output& got, const std::string& what) {
  SCOPED_TRACE(what);
  EXPECT_EQ(ref.status, got.status);
  EXPECT_EQ(ref.messages, got.messages);
  EXPECT_EQ(ref.stats.steps, got.stats.steps);
  EXPECT_EQ(ref.stats.evaluations, got.stats.evaluations);
  EXPECT_EQ(ref.stats.finish_stops, got.stats.finish_stops);
  ASSERT_EQ(ref.runs.size(), got.runs.size());
  for (std::size_t r = 0; r < ref.runs.size(); ++r) {
    const runtime::Series& a = ref.runs[r];
    const runtime::Series& b = got.runs[r];
    ASSERT_EQ(a.times.size(), b.times.size()) << "run " << r + 1;
    for (std::size_t k = 0; k < a.times.size(); ++k) {
      ASSERT_TRUE(SameBits(a.times[k], b.times[k])) << "run " << r + 1 << " row " << k;
      for (std::size_t j = 0; j < a.rows[k].size(); ++j) {
        ASSERT_TRUE(SameBits(a.rows[k][j], b.rows[k][j]))
            << a.names[j] << " at TIME " << a.times[k] << ": " << a.rows[k][j] << " vs " << b.rows[k][j];
      }
    }
  }
}

void LoadText(Interpreter& in, const std::string& text) { ASSERT_TRUE(in.LoadString("lanes.csmp", text)); }

// Each job of `jobs` made in lanes of `width` is its scalar run.
void ExpectLanesAreScalar(const Interpreter& in, const std::vector<Job>& jobs, int width, const std::string& what) {
  LaneOutputs lanes = Lanes(in, jobs, width);
  EXPECT_TRUE(lanes.scalar_reasons.empty()) << what << ": " << lanes.scalar_reasons.front();
  EXPECT_GT(lanes.lane_steps, 0) << what;
  for (std::size_t j = 0; j < jobs.size(); ++j) {
    ExpectSame(Scalar(in, jobs[j]), lanes.outputs[j], what + ", job " + std::to_string(j) + ", W " + std::to_string(width));
  }
}

const char* const kFixedStepMethods[] = {"RECT", "TRAPZ", "SIMP", "RKSFX", "RKSDP", "RK5"};

class LanesOnThesisListings : public ::testing::TestWithParam<std::string> {};

// Every thesis listing under every fixed-step method, four lanes, each job
// with its own FINTIM and DELT: the lanes step with their own h and end
// at different times (a lane whose run ended is masked out). The listings
// call SIN and COS in DERIVATIVE, but only in a term multiplied by
// Z2DOT, which is 0 since ZM = 0: the results depend on no transcendental
// function, and the lanes give the scalar bits.
TEST_P(LanesOnThesisListings, EveryFixedStepMethodGivesTheScalarBits) {
  if (!runtime::JitAvailable()) GTEST_SKIP() << "this build has no JIT";
  Interpreter in;
  ASSERT_TRUE(in.LoadFile(SourcePath("examples/thesis/" + GetParam() + ".csmp")));
  for (const char* method : kFixedStepMethods) {
    std::vector<Job> jobs;
    for (int j = 0; j < 5; ++j) {
      jobs.push_back(Job{{{"FINTIM", 0.1 + 0.05 * j}, {"DELT", j % 2 == 0 ? 0.001 : 0.0005}}, method});
    }
    ExpectLanesAreScalar(in, jobs, 4, GetParam() + " " + method);
  }
}

INSTANTIATE_TEST_SUITE_P(Thesis, LanesOnThesisListings,
                         ::testing::Values("appendix_a_pd_sine", "appendix_a_pd_step", "appendix_a_pid_sine",
                                           "appendix_a_pid_step", "appendix_b_sine", "appendix_b_step"));

// The largest difference between two runs' outputs, each variable's
// relative to the largest magnitude it takes in `ref` (a variable that
// crosses zero has no relative error at the crossing).
double RelativeDifference(const Output& ref, const Output& got) {
  double worst = 0;
  EXPECT_EQ(ref.runs.size(), got.runs.size());
  for (std::size_t r = 0; r < ref.runs.size() && r < got.runs.size(); ++r) {
    const runtime::Series& a = ref.runs[r];
    const runtime::Series& b = got.runs[r];
    EXPECT_EQ(a.times.size(), b.times.size());
    if (a.times.size() != b.times.size()) return INFINITY;
    for (std::size_t j = 0; j < a.names.size(); ++j) {
      double scale = 0;
      for (const auto& row : a.rows) scale = std::max(scale, std::fabs(row[j]));
      for (std::size_t k = 0; k < a.rows.size(); ++k) {
        const double d = std::fabs(a.rows[k][j] - b.rows[k][j]);
        if (d > 0) worst = std::max(worst, scale > 0 ? d / scale : INFINITY);
      }
    }
  }
  return worst;
}

// `jobs` in lanes: each run gives the same bits for W = 1, 2, 3, 4 and 8
// in whichever lane it is (SLEEF's variants of every width are one
// algorithm), and is its scalar run within 1e-12 of each variable's range
// (issue 16's bound). Returns the largest relative difference from the
// scalar runs, which the test prints: the figure docs/performance.md states.
double ExpectDeterministicLanesNearScalar(const Interpreter& in, const std::vector<Job>& jobs, const std::string& what) {
  const LaneOutputs reference = Lanes(in, jobs, 4);
  EXPECT_TRUE(reference.scalar_reasons.empty()) << what;
  double worst = 0;
  for (std::size_t j = 0; j < jobs.size(); ++j) {
    const double d = RelativeDifference(Scalar(in, jobs[j]), reference.outputs[j]);
    EXPECT_LE(d, 1e-12) << what << ", job " << j;
    worst = std::max(worst, d);
  }
  std::printf("%s, %s: lanes against the scalar runs, largest relative difference %.3g\n", what.c_str(),
              runtime::VectorMathWidths().empty() ? "no vector math (per-lane glibc)" : "SLEEF", worst);
  // Job j in lane j % W; the jobs reversed put them in other lanes again.
  for (int width : {1, 2, 3, 8}) {
    const LaneOutputs lanes = Lanes(in, jobs, width);
    for (std::size_t j = 0; j < jobs.size(); ++j) {
      ExpectSame(reference.outputs[j], lanes.outputs[j], what + ", W " + std::to_string(width) + ", job " + std::to_string(j));
    }
  }
  const std::vector<Job> reversed(jobs.rbegin(), jobs.rend());
  const LaneOutputs lanes = Lanes(in, reversed, 3);
  for (std::size_t j = 0; j < jobs.size(); ++j) {
    ExpectSame(reference.outputs[jobs.size() - 1 - j], lanes.outputs[j], what + ", reversed, W 3, job " + std::to_string(j));
  }
  return worst;
}

// Every vectorized function in DERIVATIVE, where the results depend on
// them: a pendulum swinging up to 3 rad (SIN), driven through COS, damped
// through EXP, and a state P integrating ATAN, ATAN2, TANH, ALOG, ALOG10 and
// a real power of TH and OM. SLEEF's values, within an ulp of glibc's, make
// the lanes' runs differ from the scalar ones in the last bits. COS(20*TH)
// is beyond 15 in some lanes and not in others at the same step (A = 0.5
// keeps it below 10): the lanes' SIN and COS argument classes mix
// (vector_math.h), and each lane still gets the same bits in any lane.
TEST(Lanes, VectorMathIsDeterministicAndWithin1e12OfScalar) {
  if (!runtime::JitAvailable()) GTEST_SKIP() << "this build has no JIT";
  Interpreter in;
  LoadText(in, R"(TITLE VECTOR MATH IN EVERY LANE
PARAM A=2.0, C=0.1
DERIVATIVE
      OM = INTGRL(0.0, -SIN(TH) - C*OM*EXP(-TIME) + 0.01*COS(3.0*TH) + 0.001*COS(20.0*TH))
      TH = INTGRL(A, OM)
      P = INTGRL(0.0, ATAN(OM) + ATAN2(TH, 1.5) + TANH(OM) + ALOG(2.0 + TH*TH) + ALOG10(3.0 + OM*OM) + ...
          (1.5 + SIN(TH))**1.3)
METHOD RK5
TIMER FINTIM=5.0, DELT=0.01, PRDEL=0.1
PRINT TH, OM, P
END
STOP
)");
  std::vector<Job> jobs;
  for (double a : {0.5, 1.0, 2.0, 3.0}) jobs.push_back(Job{{{"A", a}}, ""});
  const double worst = ExpectDeterministicLanesNearScalar(in, jobs, "pendulum");
  // SLEEF is in use: the runs are not all the scalar bits.
  if (!runtime::VectorMathWidths().empty()) {
    EXPECT_GT(worst, 0.0);
  }
}

// The thesis listings with a nonzero ZM (the platform's linear
// acceleration, 386.1 in/s^2 = 1 g): the gimbal torque then depends on
// COS(TH) and SIN(TH) at every stage. A whole run of each (its own FINTIM,
// DELT and METHOD) at four K1 values.
class LanesWithVectorMath : public ::testing::TestWithParam<std::string> {};

TEST_P(LanesWithVectorMath, AnyWidthAndLaneGiveTheSameBitsWithin1e12OfScalar) {
  if (!runtime::JitAvailable()) GTEST_SKIP() << "this build has no JIT";
  Interpreter in;
  ASSERT_TRUE(in.LoadFile(SourcePath("examples/thesis/" + GetParam() + ".csmp")));
  std::vector<Job> jobs;
  for (double k1 : {5.0, 15.0, 25.0, 40.0}) jobs.push_back(Job{{{"ZM", 386.1}, {"K1", k1}}, ""});
  ExpectDeterministicLanesNearScalar(in, jobs, GetParam() + ", ZM = 1 g");
}

INSTANTIATE_TEST_SUITE_P(Thesis, LanesWithVectorMath,
                         ::testing::Values("appendix_a_pd_sine", "appendix_a_pd_step", "appendix_a_pid_sine",
                                           "appendix_a_pid_step", "appendix_b_sine", "appendix_b_step"));

// How the lanes go through SLEEF's widths: one call of the smallest width
// that holds them, else calls of the largest.
TEST(Lanes, VectorCallsCoverEveryLane) {
  const std::vector<int> avx512 = {1, 2, 4, 8}, avx2 = {1, 2, 4};
  EXPECT_EQ(runtime::PlanVectorCalls(1, avx512).width, 1);
  EXPECT_EQ(runtime::PlanVectorCalls(3, avx512).width, 4);
  EXPECT_EQ(runtime::PlanVectorCalls(3, avx512).calls, 1);
  EXPECT_EQ(runtime::PlanVectorCalls(8, avx512).width, 8);
  EXPECT_EQ(runtime::PlanVectorCalls(8, avx2).width, 4);
  EXPECT_EQ(runtime::PlanVectorCalls(8, avx2).calls, 2);
  EXPECT_EQ(runtime::PlanVectorCalls(7, avx2).calls, 2);
  EXPECT_EQ(runtime::PlanVectorCalls(4, {}).calls, 0);
}

// Appendix B's MU x K1 grid: the friction sliders' memory variables THS and
// XS are each lane's own, and the sliders stick and slip at different times
// in different lanes. W = 1, 2 and 4, and the job order reversed (so each
// job sits in other lanes): every run is its scalar run, whatever its lane.
TEST(Lanes, AppendixBGridIsTheScalarRunsForAnyWidthAndLane) {
  if (!runtime::JitAvailable()) GTEST_SKIP() << "this build has no JIT";
  Interpreter in;
  ASSERT_TRUE(in.LoadFile(SourcePath("examples/thesis/appendix_b_sine.csmp")));
  std::vector<Job> jobs;
  for (double mu : {0.05, 0.2, 0.5}) {
    for (double k1 : {10.0, 25.0, 40.0}) jobs.push_back(Job{{{"MU", mu}, {"K1", k1}, {"FINTIM", 0.3}}, "RK5"});
  }
  for (int width : {1, 2, 4}) ExpectLanesAreScalar(in, jobs, width, "grid");
  std::vector<Job> reversed(jobs.rbegin(), jobs.rend());
  ExpectLanesAreScalar(in, reversed, 4, "grid reversed");
  ExpectLanesAreScalar(in, reversed, 3, "grid reversed");
}

// DYNAMIC in the lanes: the DSL/VS statements outside DERIVATIVE run at
// every breakpoint, made with the lanes' step (LaneStep::keep), each lane
// taking its own branch of an IF on TIME. DYNAMIC's SIN and EXP are the
// scalar functions there, so the rows are the scalar runs' bits; U at each
// row is also computed here from its definition, U = A*SIN(3*TIME), plus
// EXP(-TIME) once TIME passes C.
TEST(Lanes, DynamicRunsInTheLanesWithEachLanesBranch) {
  if (!runtime::JitAvailable()) GTEST_SKIP() << "this build has no JIT";
  Interpreter in;
  LoadText(in, R"(TITLE DYNAMIC IN LANES
PARAM A=1.0, C=0.5
INITIAL
      X0 = 0.0
DYNAMIC
      U = A*SIN(3.0*TIME)
      IF (TIME.GT.C) THEN
         U = U+EXP(-TIME)
      ENDIF
DERIVATIVE
      XDOT = U-X
      X = INTGRL(X0,XDOT)
METHOD RK5
CONTRL FINTIM=1.0, DELT=0.01
PRINT 0.1, X, U, XDOT
END
STOP
)");
  std::vector<Job> jobs;
  for (auto [a, c] : {std::pair{1.0, 0.15}, {2.0, 0.35}, {0.5, 0.55}, {3.0, 0.75}, {1.5, 2.0}}) {
    jobs.push_back(Job{{{"A", a}, {"C", c}}, ""});
  }
  for (int width : {4, 8}) {
    LaneOutputs lanes = Lanes(in, jobs, width);
    EXPECT_TRUE(lanes.scalar_reasons.empty());
    // TIME.GT.C is a time event at C, on the DELT grid here: the step that
    // ends there makes its breakpoint alone (Breakpoint with the event),
    // every other step made its breakpoint evaluation in the lanes.
    long long events = 0;
    for (const Output& out : lanes.outputs) events += out.stats.events;
    EXPECT_EQ(events, 4) << "W " << width;  // C = 2 is past FINTIM
    EXPECT_EQ(lanes.kept_steps, lanes.lane_steps - events) << "W " << width;
    for (std::size_t j = 0; j < jobs.size(); ++j) {
      const double a = jobs[j].set["A"], c = jobs[j].set["C"];
      ExpectSame(Scalar(in, jobs[j]), lanes.outputs[j], "A " + std::to_string(a) + ", W " + std::to_string(width));
      const runtime::Series& s = lanes.outputs[j].runs.at(0);
      ASSERT_EQ(s.names.at(1), "U");
      for (std::size_t k = 0; k < s.times.size(); ++k) {
        const double t = s.times[k];
        const double u = a * std::sin(3.0 * t) + (t > c ? std::exp(-t) : 0.0);
        EXPECT_EQ(s.rows[k][1], u) << "A " << a << " at TIME " << t;
      }
    }
  }
}

// DYNAMIC's intrinsics in the lanes are the scalar functions, called once
// for all lanes when every lane's arguments are the same bits (EachLane,
// lane_codegen.cpp) and once per lane otherwise. The four runs step
// together, so COS(TIME) and EXP(-TIME) have one argument in every lane,
// SIN(A*TIME) one per lane (A differs), and (1+TIME)**C two (C = 0.5 or
// 1.5): each lane's U and V are still glibc's values of its own arguments,
// computed here, and every row is the scalar run's (with eight lanes, the
// four idle ones hold copies of the first).
TEST(Lanes, ScalarFunctionsAreCalledOnceForLanesWithTheSameArguments) {
  if (!runtime::JitAvailable()) GTEST_SKIP() << "this build has no JIT";
  Interpreter in;
  LoadText(in, R"(TITLE ONE CALL FOR THE SAME ARGUMENTS
PARAM A=1.0, C=0.5
DYNAMIC
      U = SIN(A*TIME)
      V = COS(TIME)+EXP(-TIME)
      P = (1.0+TIME)**C
DERIVATIVE
      XDOT = U+V+P-X
      X = INTGRL(0.0,XDOT)
METHOD RK5
TIMER FINTIM=1.0, DELT=0.01, PRDEL=0.1
PRINT U, V, P, X
END
STOP
)");
  std::vector<Job> jobs;
  for (auto [a, c] : {std::pair{1.0, 0.5}, {2.0, 1.5}, {3.0, 0.5}, {4.0, 1.5}}) jobs.push_back(Job{{{"A", a}, {"C", c}}, ""});
  for (int width : {4, 8}) {
    const LaneOutputs lanes = Lanes(in, jobs, width);
    EXPECT_TRUE(lanes.scalar_reasons.empty());
    EXPECT_EQ(lanes.kept_steps, lanes.lane_steps) << "W " << width;
    for (std::size_t j = 0; j < jobs.size(); ++j) {
      const double a = jobs[j].set["A"];
      ExpectSame(Scalar(in, jobs[j]), lanes.outputs[j], "A " + std::to_string(a) + ", W " + std::to_string(width));
      const runtime::Series& s = lanes.outputs[j].runs.at(0);
      ASSERT_EQ(s.names.at(0), "U");
      ASSERT_EQ(s.names.at(1), "V");
      for (std::size_t k = 0; k < s.times.size(); ++k) {
        const double t = s.times[k];
        EXPECT_EQ(s.rows[k][0], std::sin(a * t)) << "A " << a << " at TIME " << t;
        EXPECT_EQ(s.rows[k][1], std::cos(t) + std::exp(-t)) << "A " << a << " at TIME " << t;
      }
    }
  }
}

// A fault at a breakpoint in one lane: SQRT(B-TIME) is NaN once TIME passes
// B, and the NaN reaches only a comparison, so only the IEEE flag says so.
// The lanes' breakpoint evaluation raises it for the group; each lane's
// fault scan then replays its own phases: the lanes with B = 0.255 and 0.555
// stop at the first grid point past B (26*DELT and 56*DELT) with the scalar run's
// message, the others run on to FINTIM. A lane with D = 0 divides by D in
// an IF branch it does not take: the vector code divides in every lane, the
// flag is raised at every step, and the replay finds no fault, as the
// scalar run, which never divides, reports none.
TEST(Lanes, AFaultAtABreakpointStopsItsLaneAlone) {
  if (!runtime::JitAvailable()) GTEST_SKIP() << "this build has no JIT";
  Interpreter in;
  LoadText(in, R"(TITLE A FAULT IN ONE LANE
PARAM B=2.0, D=1.0
DERIVATIVE
NOSORT
      IF (SQRT(B-TIME).GT.100.0) Z = 1.0
      Y = 0.0
      IF (D.NE.0.0) Y = 1.0/D
      X = INTGRL(0.0,Y)
METHOD RK5
TIMER FINTIM=1.0, DELT=0.01, PRDEL=0.1
PRINT X, Y
END
STOP
)");
  std::vector<Job> jobs = {Job{{{"B", 2.0}, {"D", 1.0}}, ""}, Job{{{"B", 0.255}, {"D", 2.0}}, ""},
                           Job{{{"B", 3.0}, {"D", 0.0}}, ""}, Job{{{"B", 0.555}, {"D", 4.0}}, ""}};
  LaneOutputs lanes = Lanes(in, jobs, 4);
  EXPECT_TRUE(lanes.scalar_reasons.empty());
  EXPECT_GT(lanes.kept_steps, 0);
  for (std::size_t j = 0; j < jobs.size(); ++j) {
    const double b = jobs[j].set["B"], d = jobs[j].set["D"];
    ExpectSame(Scalar(in, jobs[j]), lanes.outputs[j], "B " + std::to_string(b));
    const Output& out = lanes.outputs[j];
    if (b < 1.0) {
      EXPECT_EQ(out.status, runtime::RunStatus::RuntimeError) << "B " << b;
      ASSERT_EQ(out.messages.size(), 1u) << "B " << b;
      EXPECT_NE(out.messages[0].find("SQRT"), std::string::npos) << out.messages[0];
      // The first grid point past B: TIME = k*DELT, k = 26 or 56.
      const std::string at = runtime::FormatRoundTrip((b < 0.5 ? 26 : 56) * 0.01);
      EXPECT_NE(out.messages[0].find("TIME = " + at + " "), std::string::npos) << out.messages[0];
    } else {
      EXPECT_EQ(out.status, runtime::RunStatus::Ok) << "B " << b;
      EXPECT_TRUE(out.messages.empty()) << "B " << b << ": " << out.messages.front();
      // X = Y*TIME, Y = 1/D (0 for D = 0).
      const runtime::Series& s = out.runs.at(0);
      EXPECT_NEAR(s.rows.back().at(0), (d == 0.0 ? 0.0 : 1.0 / d) * 1.0, 1e-12) << "B " << b;
    }
  }
}

// What a lane group copies into the interleaved array at every step, and
// what only at a lane's first step of a run (LaneStep::varying): in
// Appendix B the PARAMs K1, MU and G1, and K2, which INITIAL sets, keep
// their values through a run; the states, TIME, THCOM (DYNAMIC sets it)
// and the friction slider THS (a memory variable DERIVATIVE sets) may change
// at any step. (That a lane's next run gets its own values is what the
// tests of several runs and of the grid check.)
TEST(Lanes, WhatDoesNotVaryWithinARunIsCopiedOncePerRun) {
  if (!runtime::JitAvailable()) GTEST_SKIP() << "this build has no JIT";
  Interpreter in;
  ASSERT_TRUE(in.LoadFile(SourcePath("examples/thesis/appendix_b_sine.csmp")));
  std::shared_ptr<runtime::NativeCode> native = runtime::NativeCode::Compile(in.program());
  const runtime::LaneStep& step = native->LaneStepFor(*runtime::FindMethod("RK5")->tableau, 4);
  ASSERT_NE(step.fn, nullptr) << step.why_not;
  auto holds = [](const std::vector<std::uint32_t>& list, std::uint32_t s) {
    return std::find(list.begin(), list.end(), s) != list.end();
  };
  const runtime::Program& p = in.program();
  for (const char* name : {"K1", "MU", "G1", "K2"}) {
    const std::uint32_t s = p.slot_of.at(name);
    EXPECT_TRUE(holds(step.slots, s)) << name;
    EXPECT_FALSE(holds(step.varying, s)) << name;
  }
  for (const char* name : {"TH", "XDOT", "THCOM", "THS"}) {
    EXPECT_TRUE(holds(step.varying, p.slot_of.at(name))) << name;
  }
  EXPECT_TRUE(holds(step.varying, p.system_slot(runtime::SystemSlot::Time)));
  for (std::uint32_t s : step.varying) EXPECT_TRUE(holds(step.slots, s)) << "slot " << s;
  EXPECT_LT(step.varying.size(), step.slots.size());
}

// The group makes up to 64 steps in one call (LaneHook::Ask::further),
// past output rows, which it has each run write (Ask::rows): Appendix B to
// FINTIM = 0.3 is 3,000 steps of DELT = 1e-4 (a SAVE row every 10th); the
// four lanes, whose runs are as long, make them in 48 calls: one for the
// first step, whose breakpoint evaluation divides 0/0 in FM/ABS(FM) (X =
// XS = TH = THS = 0 still: DYNAMIC set THCOM = 0 at TIME 0 for all its
// stages), an IF branch no lane takes but the vector code computes, so
// that its flag stops the group there; then the other 2,999 in 46 calls of
// 64 and one of 55. Every step's breakpoint evaluation is the lanes', and
// every row the scalar run's.
TEST(Lanes, UpTo64StepsACallWithTheRowsBetween) {
  if (!runtime::JitAvailable()) GTEST_SKIP() << "this build has no JIT";
  Interpreter in;
  ASSERT_TRUE(in.LoadFile(SourcePath("examples/thesis/appendix_b_sine.csmp")));
  std::vector<Job> jobs;
  for (double k1 : {10.0, 20.0, 30.0, 40.0}) jobs.push_back(Job{{{"K1", k1}, {"FINTIM", 0.3}}, "RK5"});
  const LaneOutputs lanes = Lanes(in, jobs, 4);
  for (std::size_t j = 0; j < jobs.size(); ++j) ExpectSame(Scalar(in, jobs[j]), lanes.outputs[j], "K1 " + std::to_string(j));
  EXPECT_EQ(lanes.group_steps, 3000);
  EXPECT_EQ(lanes.group_calls, 48);
  EXPECT_EQ(lanes.lane_steps, 4 * 3000);
  EXPECT_EQ(lanes.kept_steps, 4 * 3000);
}

// CSMP III evaluates the model again after each output row (KEEP = 0, the
// row's evaluation not being the next step's first stage), which the group
// does not do: a CSMP III run asks for the steps up to its next row only.
// X' = -A*X to FINTIM = 1 in steps of 0.01 with a row every 0.1: 100 steps,
// in 10 calls as CSMP III (no DERIVATIVE card) and in 2 (64 and 36) as
// DSL/VS (the same model under DERIVATIVE); the scalar rows either way.
TEST(Lanes, CsmpIIIRunsStopAtEachRowForItsEvaluation) {
  if (!runtime::JitAvailable()) GTEST_SKIP() << "this build has no JIT";
  for (bool dslvs : {false, true}) {
    Interpreter in;
    LoadText(in, std::string("TITLE DECAY\nPARAM A=1.0\n") + (dslvs ? "DERIVATIVE\n" : "") +
                     "      X = INTGRL(1.0,-A*X)\nMETHOD RK5\nTIMER FINTIM=1.0, DELT=0.01, PRDEL=0.1\nPRINT X\nEND\nSTOP\n");
    std::vector<Job> jobs;
    for (double a : {0.5, 1.0, 2.0, 4.0}) jobs.push_back(Job{{{"A", a}}, ""});
    const LaneOutputs lanes = Lanes(in, jobs, 4);
    for (std::size_t j = 0; j < jobs.size(); ++j) ExpectSame(Scalar(in, jobs[j]), lanes.outputs[j], "A " + std::to_string(j));
    EXPECT_EQ(lanes.group_steps, 100) << (dslvs ? "DSL/VS" : "CSMP III");
    EXPECT_EQ(lanes.group_calls, dslvs ? 2 : 10) << (dslvs ? "DSL/VS" : "CSMP III");
  }
}

// A value that is not finite between two output points (every 100 steps),
// where the lanes make several steps in one call: X' = A*X**2 from X = 1 is
// X = 1/(1 - A*t), with a pole at t = 1/A (step 125, 250 and 333 for A =
// 8, 4 and 3; A = 0.5 has none before FINTIM), which RK5's steps of 0.001
// pass within a few steps before X overflows. The group stops its steps at
// the breakpoint where that lane's values first fail its scan, and that
// lane's own scan reports it as the scalar run does, at the same step,
// while the others go on.
TEST(Lanes, AValueThatIsNotFiniteStopsItsLaneBetweenOutputPoints) {
  if (!runtime::JitAvailable()) GTEST_SKIP() << "this build has no JIT";
  Interpreter in;
  LoadText(in, R"(TITLE BLOW-UP BETWEEN OUTPUT POINTS
PARAM A=1.0
DERIVATIVE
      XDOT = A*X*X
      X = INTGRL(1.0,XDOT)
METHOD RK5
TIMER FINTIM=1.0, DELT=0.001, PRDEL=0.1
PRINT X
END
STOP
)");
  std::vector<Job> jobs;
  for (double a : {8.0, 4.0, 0.5, 3.0}) jobs.push_back(Job{{{"A", a}}, ""});
  const LaneOutputs lanes = Lanes(in, jobs, 4);
  EXPECT_LT(lanes.group_calls, lanes.group_steps);
  for (std::size_t j = 0; j < jobs.size(); ++j) {
    const double a = jobs[j].set["A"];
    const Output& out = lanes.outputs[j];
    ExpectSame(Scalar(in, jobs[j]), out, "A " + std::to_string(a));
    if (a < 1.0) {
      EXPECT_EQ(out.status, runtime::RunStatus::Ok);
      continue;
    }
    EXPECT_EQ(out.status, runtime::RunStatus::RuntimeError) << "A " << a;
    ASSERT_EQ(out.messages.size(), 1u) << "A " << a;
    // Stopped within a few steps of the pole, between two rows.
    EXPECT_LE(out.stats.steps, static_cast<long long>(1000 / a) + 5) << "A " << a;
    EXPECT_GE(out.stats.steps, static_cast<long long>(1000 / a) - 5) << "A " << a;
    EXPECT_NE(out.stats.steps % 100, 0) << "A " << a;
  }
}

// --max-steps and --max-evaluations end a lane's run at the step the scalar
// run ends at, between two output points (every 10th step): 25 steps, and
// 101 evaluations: the run's first point makes one, each RK5 step six (five
// stages and its breakpoint), so the 17th step starts after 97, below the
// limit, and the 18th would start after 103.
TEST(Lanes, StepLimitsStopALaneWhereTheScalarRunStops) {
  if (!runtime::JitAvailable()) GTEST_SKIP() << "this build has no JIT";
  Interpreter in;
  ASSERT_TRUE(in.LoadFile(SourcePath("examples/thesis/appendix_a_pd_step.csmp")));
  std::vector<Job> jobs;
  for (double k1 : {10.0, 20.0, 30.0}) jobs.push_back(Job{{{"K1", k1}, {"DELT", 0.0001}}, "RK5"});
  runtime::RunLimits steps;
  steps.max_steps = 25;
  runtime::RunLimits evaluations;
  evaluations.max_evaluations = 101;
  for (const runtime::RunLimits& limits : {steps, evaluations}) {
    const LaneOutputs lanes = Lanes(in, jobs, 4, limits);
    for (std::size_t j = 0; j < jobs.size(); ++j) {
      const Output& out = lanes.outputs[j];
      ExpectSame(Scalar(in, jobs[j], limits), out, "K1 " + std::to_string(jobs[j].set["K1"]));
      EXPECT_EQ(out.status, runtime::RunStatus::StepLimit);
      EXPECT_EQ(out.stats.steps, limits.max_steps > 0 ? 25 : 17);
      EXPECT_EQ(out.stats.evaluations, 1 + 6 * out.stats.steps);
    }
  }
}

// FINISH at a different time in each lane: X = R*TIME reaches 0.5 at TIME
// 0.5/R, so with R = 1, 2, 4, 8 the lanes stop at 0.5, 0.25, 0.125 and
// 0.0625 while the others go on.
TEST(Lanes, FinishStopsEachLaneAtItsOwnTime) {
  if (!runtime::JitAvailable()) GTEST_SKIP() << "this build has no JIT";
  Interpreter in;
  LoadText(in, R"(TITLE FINISH PER LANE
PARAM R=1.0
X = INTGRL(0.0, R)
FINISH X = 0.5
METHOD RK5
TIMER FINTIM=2.0, DELT=0.01, PRDEL=0.01
PRINT X
END
STOP
)");
  std::vector<Job> jobs;
  for (double r : {1.0, 2.0, 4.0, 8.0}) jobs.push_back(Job{{{"R", r}}, ""});
  LaneOutputs lanes = Lanes(in, jobs, 4);
  for (std::size_t j = 0; j < jobs.size(); ++j) {
    ExpectSame(Scalar(in, jobs[j]), lanes.outputs[j], "R " + std::to_string(jobs[j].set["R"]));
    const runtime::Series& s = lanes.outputs[j].runs.at(0);
    const double r = jobs[j].set["R"];
    EXPECT_NEAR(s.times.back(), 0.5 / r, 1e-9) << "R " << r;
    EXPECT_NEAR(s.rows.back().at(0), 0.5, 1e-9) << "R " << r;
    EXPECT_EQ(lanes.outputs[j].stats.finish_stops, 1);
  }
  EXPECT_GT(lanes.lane_steps, 0);
  // The lanes end at different steps: fewer lane steps than 4 per group step.
  EXPECT_LT(lanes.lane_steps, 4 * lanes.group_steps);
}

// An IF that sends lanes different ways at the same time (a model with no
// transcendental function: the lanes give the scalar bits): X rises at rate 1
// until it passes C, then stays. With DELT = 0.01 and RECT, X is k*0.01
// after step k, so X ends at the first multiple of 0.01 at or above C.
TEST(Lanes, LanesTakeDifferentIfBranches) {
  if (!runtime::JitAvailable()) GTEST_SKIP() << "this build has no JIT";
  Interpreter in;
  LoadText(in, R"(TITLE IF PER LANE
PARAM C=0.5
DERIVATIVE
NOSORT
      IF (X .LT. C) THEN
         D = 1.0
      ELSE
         D = 0.0
      ENDIF
      X = INTGRL(0.0, D)
METHOD RECT
TIMER FINTIM=1.0, DELT=0.01, PRDEL=0.1
PRINT X, D
END
STOP
)");
  std::vector<Job> jobs;
  for (double c : {0.105, 0.305, 0.505, 0.705}) jobs.push_back(Job{{{"C", c}}, ""});
  LaneOutputs lanes = Lanes(in, jobs, 4);
  EXPECT_TRUE(lanes.scalar_reasons.empty());
  for (std::size_t j = 0; j < jobs.size(); ++j) {
    ExpectSame(Scalar(in, jobs[j]), lanes.outputs[j], "C " + std::to_string(jobs[j].set["C"]));
    const double c = jobs[j].set["C"];
    EXPECT_NEAR(lanes.outputs[j].runs.at(0).rows.back().at(0), std::ceil(c / 0.01) * 0.01, 1e-9) << "C " << c;
    EXPECT_EQ(lanes.outputs[j].runs.at(0).rows.back().at(1), 0.0) << "C " << c;
  }
}

// A GO TO loop has no vector form: the group makes those steps alone, says
// why, and the runs are still the scalar runs.
TEST(Lanes, AGoToLoopIsSteppedAloneWithTheReason) {
  if (!runtime::JitAvailable()) GTEST_SKIP() << "this build has no JIT";
  Interpreter in;
  LoadText(in, R"(TITLE GO TO LOOP
PARAM K=3.0
DERIVATIVE
NOSORT
      N = 0
30    N = N + 1
      IF (N .LT. 4) GO TO 30
      X = INTGRL(0.0, K*N)
METHOD RK5
TIMER FINTIM=0.5, DELT=0.01, PRDEL=0.1
PRINT X, N
END
STOP
)");
  std::vector<Job> jobs = {Job{{{"K", 1.0}}, ""}, Job{{{"K", 2.0}}, ""}};
  LaneOutputs lanes = Lanes(in, jobs, 4);
  ASSERT_EQ(lanes.scalar_reasons.size(), 1u);
  EXPECT_NE(lanes.scalar_reasons[0].find("GO TO loop"), std::string::npos) << lanes.scalar_reasons[0];
  EXPECT_EQ(lanes.lane_steps, 0);
  for (std::size_t j = 0; j < jobs.size(); ++j) ExpectSame(Scalar(in, jobs[j]), lanes.outputs[j], "K");
  // X = 4*K*TIME.
  EXPECT_NEAR(lanes.outputs[1].runs.at(0).rows.back().at(0), 4.0 * 2.0 * 0.5, 1e-9);
}

// A listing of several runs with TERMINAL, each run a lane's: the runs of
// the listing follow each other in the lane as they do alone.
TEST(Lanes, SeveralRunsOfAListingInALane) {
  if (!runtime::JitAvailable()) GTEST_SKIP() << "this build has no JIT";
  Interpreter in;
  LoadText(in, R"(TITLE SEVERAL RUNS, TERMINAL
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
)");
  std::vector<Job> jobs;
  for (double g : {0.5, 1.0, 1.5}) jobs.push_back(Job{{{"G", g}}, ""});
  ExpectLanesAreScalar(in, jobs, 2, "runs");
}

// The public sweep: the same rows with lanes of 1, 2 and 4 (Appendix B, a
// MU x K1 grid, max |THE| and the final THE).
TEST(Lanes, SweepRowsAreTheSameForAnyLaneWidth) {
  if (!runtime::JitAvailable()) GTEST_SKIP() << "this build has no JIT";
  LoadOptions load;
  LoadResult loaded = LoadFile(SourcePath("examples/thesis/appendix_b_sine.csmp"), load);
  ASSERT_TRUE(loaded.model != nullptr);
  std::vector<std::vector<SweepRow>> results;
  for (int lanes : {1, 2, 4}) {
    SweepOptions o;
    o.axes = {{SweepAxisOption::Kind::List, "MU=0.1,0.3", false, ""}, {SweepAxisOption::Kind::Grid, "K1=10:40:5", false, ""}};
    o.metrics = {"EMAX=max(abs(THE))", "EEND=final(THE)"};
    o.run.set["FINTIM"] = 0.2;
    o.lanes = lanes;
    SweepProblem problem;
    std::unique_ptr<Sweep> s = Sweep::Prepare(loaded.model, o, problem);
    ASSERT_TRUE(s != nullptr) << problem.message;
    if (lanes == 1) {
      EXPECT_NE(s->lanes(2).find("not used"), std::string::npos) << s->lanes(2);
    } else {
      EXPECT_EQ(s->lanes(2), "lanes: " + std::to_string(lanes) + " runs per lane group (METHOD RK5)");
    }
    SweepResults r = s->Run(2);
    ASSERT_EQ(r.status, RunStatus::Ok) << r.failure;
    ASSERT_EQ(r.rows.size(), 10u);
    results.push_back(r.rows);
  }
  for (std::size_t k = 1; k < results.size(); ++k) {
    for (std::size_t i = 0; i < results[0].size(); ++i) {
      for (std::size_t m = 0; m < 2; ++m) {
        ASSERT_TRUE(results[0][i].metrics[m].has_value());
        EXPECT_TRUE(SameBits(*results[0][i].metrics[m], *results[k][i].metrics[m])) << "row " << i;
      }
    }
  }
}

std::string LaneText(int width) { return "lanes: " + std::to_string(width) + " runs per lane group (METHOD RK5)"; }

// The default width follows the threads the sweep runs on: the widest on
// one thread, at most 4 on two or more (docs/performance.md: AVX-512 code on
// both cores at once is slower); a width asked for is used whatever the
// threads. The threads are those the sweep runs on: no more than its points.
TEST(Lanes, TheDefaultWidthFollowsTheThreadsAndAWidthAskedForWins) {
  const int one = WidestLanes();
  const int many = std::min(one, 4);
  EXPECT_EQ(runtime::HostLaneWidth(), one);
  EXPECT_EQ(sweep::LaneWidthFor(0, 1), one);
  EXPECT_EQ(sweep::LaneWidthFor(0, 2), many);
  EXPECT_EQ(sweep::LaneWidthFor(0, 16), many);
  for (int asked : {2, 3, 8}) {
    EXPECT_EQ(sweep::LaneWidthFor(asked, 1), asked);
    EXPECT_EQ(sweep::LaneWidthFor(asked, 2), asked);
  }
  if (!runtime::JitAvailable()) GTEST_SKIP() << "this build has no JIT";
  LoadOptions load;
  LoadResult loaded = LoadFile(SourcePath("examples/thesis/appendix_b_sine.csmp"), load);
  ASSERT_TRUE(loaded.model != nullptr);
  auto prepare = [&](int lanes, const char* k1) {
    SweepOptions o;
    o.axes = {{SweepAxisOption::Kind::Grid, k1, false, ""}};
    o.metrics = {"EMAX=max(abs(THE))"};
    o.run.set["FINTIM"] = 0.05;
    o.lanes = lanes;
    SweepProblem problem;
    std::unique_ptr<Sweep> s = Sweep::Prepare(loaded.model, o, problem);
    EXPECT_TRUE(s != nullptr) << problem.message;
    return s;
  };
  std::unique_ptr<Sweep> chosen = prepare(0, "K1=10:40:12");
  ASSERT_TRUE(chosen != nullptr);
  EXPECT_EQ(chosen->lanes(1), LaneText(one));
  EXPECT_EQ(chosen->lanes(2), LaneText(many));
  EXPECT_EQ(chosen->lanes(8), LaneText(many));
  std::unique_ptr<Sweep> single = prepare(0, "K1=10:10:1");  // one point: one thread whatever jobs is
  ASSERT_TRUE(single != nullptr);
  EXPECT_EQ(single->lanes(2), LaneText(one));
  for (int asked : {2, 8}) {
    std::unique_ptr<Sweep> s = prepare(asked, "K1=10:40:12");
    ASSERT_TRUE(s != nullptr);
    EXPECT_EQ(s->lanes(1), LaneText(asked));
    EXPECT_EQ(s->lanes(2), LaneText(asked));
  }
  // The rows do not depend on the width chosen: one thread and two give the
  // same bits.
  SweepResults a = chosen->Run(1), b = chosen->Run(2);
  ASSERT_EQ(a.status, RunStatus::Ok) << a.failure;
  ASSERT_EQ(b.status, RunStatus::Ok) << b.failure;
  ASSERT_EQ(a.rows.size(), 12u);
  ASSERT_EQ(b.rows.size(), 12u);
  for (std::size_t i = 0; i < a.rows.size(); ++i) {
    ASSERT_TRUE(a.rows[i].metrics[0].has_value() && b.rows[i].metrics[0].has_value());
    EXPECT_TRUE(SameBits(*a.rows[i].metrics[0], *b.rows[i].metrics[0])) << "row " << i;
  }
}

}  // namespace
}  // namespace intgrl::testing
