// intgrl::Sweep (intgrl/sweep.h), the sweep engine as a library call, on the
// public interface alone: rows in RUN order with closed-form metric values,
// paired lists, a subset of points equal to the same points of the whole,
// random draws that do not depend on the threads, and each kind of problem
// refused before any run.
//
// The listing is Y' = -K*Y, Y(0) = 1 (RK5, DELT 0.01): final(Y) is EXP(-K*FINTIM)
// to 1e-10, as tests/cli/sweep_cli_test.cpp derives.
#include <cmath>

#include <gtest/gtest.h>

#include "intgrl/intgrl.h"

namespace intgrl {
namespace {

constexpr const char* kDecay = R"(TITLE DECAY
Y = INTGRL(1.0, -K*Y)
Z = SQRT(K - 0.5)
PARAM K=1.0
METHOD RK5
TIMER FINTIM=1.0, DELT=0.01, OUTDEL=0.01, PRDEL=0.25
PRINT Y
END
STOP
)";

std::shared_ptr<const Model> Decay() {
  LoadResult loaded = LoadString("decay.csmp", kDecay);
  EXPECT_TRUE(loaded) << RenderAll(loaded.diagnostics);
  return loaded.model;
}

using Kind = SweepAxisOption::Kind;

// An axis as the command line gives it (messages name --grid, --list, ...).
SweepAxisOption Axis(Kind kind, std::string text, bool together = false) {
  SweepAxisOption axis;
  axis.kind = kind;
  axis.text = std::move(text);
  axis.together = together;
  return axis;
}

std::unique_ptr<Sweep> Prepare(const SweepOptions& o, SweepProblem& problem) {
  return Sweep::Prepare(Decay(), o, problem);
}

TEST(SweepApi, RowsInRunOrderWithClosedFormMetrics) {
  SweepOptions o;
  o.axes = {Axis(Kind::Grid, "K=1:3:3"), Axis(Kind::List, "FINTIM=0.5,1")};
  o.metrics = {"YF=final(Y)", "NEVER=cross(Y, 2)"};
  SweepProblem problem;
  std::unique_ptr<Sweep> s = Prepare(o, problem);
  ASSERT_TRUE(s) << problem.message << RenderAll(problem.diagnostics);
  EXPECT_EQ(s->size(), 6);
  EXPECT_EQ(s->swept(), (std::vector<std::string>{"K", "FINTIM"}));
  SweepResults r = s->Run(2);
  ASSERT_EQ(r.status, RunStatus::Ok) << r.failure;
  ASSERT_EQ(r.rows.size(), 6u);
  for (std::size_t i = 0; i < 6; ++i) {
    const SweepRow& row = r.rows[i];
    double k = 1.0 + static_cast<double>(i / 2), fintim = i % 2 == 0 ? 0.5 : 1.0;  // K outermost
    EXPECT_EQ(row.run, static_cast<long long>(i) + 1);
    EXPECT_EQ(row.values, (std::vector<double>{k, fintim}));
    ASSERT_TRUE(row.metrics[0]);
    EXPECT_NEAR(*row.metrics[0], std::exp(-k * fintim), 1e-10);
    EXPECT_FALSE(row.metrics[1]);  // Y never reaches 2: no value
  }
}

TEST(SweepApi, PairedListsAndASubsetOfPoints) {
  SweepOptions o;
  o.axes = {Axis(Kind::List, "K=1,2,3"), Axis(Kind::List, "FINTIM=0.5,1,2", true)};
  o.metrics = {"YF=final(Y)"};
  SweepProblem problem;
  std::unique_ptr<Sweep> s = Prepare(o, problem);
  ASSERT_TRUE(s) << problem.message;
  EXPECT_EQ(s->size(), 3);  // taken together: 3 points, not 9
  EXPECT_EQ(s->Point(2), (std::vector<double>{3, 2}));
  SweepResults all = s->Run(1);
  SweepResults some = s->RunPoints({2, 0}, 2);  // in the order given
  ASSERT_EQ(some.rows.size(), 2u);
  EXPECT_EQ(some.rows[0].run, 3);
  EXPECT_EQ(some.rows[0].values, all.rows[2].values);
  EXPECT_EQ(some.rows[0].metrics, all.rows[2].metrics);
  EXPECT_EQ(some.rows[1].metrics, all.rows[0].metrics);
  EXPECT_NEAR(*all.rows[2].metrics[0], std::exp(-6.0), 1e-10);
}

TEST(SweepApi, RandomDrawsDoNotDependOnThreads) {
  SweepOptions o;
  o.axes = {Axis(Kind::Random, "K=uniform(1,2)")};
  o.samples = 8;
  o.seed = 12345;
  o.metrics = {"YF=final(Y)"};
  SweepProblem problem;
  std::unique_ptr<Sweep> s = Prepare(o, problem);
  ASSERT_TRUE(s) << problem.message;
  SweepResults one = s->Run(1), two = s->Run(2);
  ASSERT_EQ(one.rows.size(), 8u);
  for (std::size_t i = 0; i < 8; ++i) {
    EXPECT_EQ(one.rows[i].values, two.rows[i].values);
    EXPECT_EQ(one.rows[i].metrics, two.rows[i].metrics);
    double k = one.rows[i].values[0];
    EXPECT_GT(k, 1.0);
    EXPECT_LT(k, 2.0);
    EXPECT_NEAR(*one.rows[i].metrics[0], std::exp(-k), 1e-10);
  }
}

TEST(SweepApi, KeepGoingRecordsTheFailureAndStoppingReportsIt) {
  SweepOptions o;
  o.axes = {Axis(Kind::List, "K=1,0.25,2")};  // SQRT(K - 0.5) fails at K = 0.25
  o.metrics = {"YF=final(Y)"};
  SweepProblem problem;
  std::unique_ptr<Sweep> stop = Prepare(o, problem);
  ASSERT_TRUE(stop);
  SweepResults stopped = stop->Run(1);
  EXPECT_EQ(stopped.status, RunStatus::RuntimeError);
  EXPECT_EQ(stopped.rows.size(), 1u);  // the rows before the failed point
  EXPECT_EQ(stopped.failure.rfind("RUN 2 (K=0.25): ", 0), 0u) << stopped.failure;
  EXPECT_TRUE(HasErrors(stopped.failure_diagnostics));
  o.keep_going = true;
  SweepResults kept = Prepare(o, problem)->Run(2);
  EXPECT_EQ(kept.status, RunStatus::Ok);
  ASSERT_EQ(kept.rows.size(), 3u);
  EXPECT_EQ(kept.failed_points, 1);
  EXPECT_FALSE(kept.rows[1].error.empty());
  EXPECT_TRUE(kept.rows[1].metrics.empty());  // a failed run has no metrics
  EXPECT_TRUE(kept.rows[2].error.empty());
}

TEST(SweepApi, ProblemsAreRefusedBeforeAnyRun) {
  auto problem_of = [](SweepOptions o) {
    SweepProblem problem;
    EXPECT_FALSE(Sweep::Prepare(Decay(), o, problem));
    return problem;
  };
  SweepOptions o;
  o.metrics = {"YF=final(Y)"};
  EXPECT_EQ(problem_of(o).kind, SweepProblem::Kind::Option);  // nothing to sweep
  o.axes = {Axis(Kind::Random, "K=uniform(1,2)")};
  EXPECT_NE(problem_of(o).message.find("samples"), std::string::npos);
  o.axes = {Axis(Kind::List, "K=1,2"), Axis(Kind::List, "FINTIM=1", true)};
  EXPECT_NE(problem_of(o).message.find("2 and 1 values"), std::string::npos);
  o.axes = {Axis(Kind::List, "K=1"), Axis(Kind::Grid, "k=1:2:2")};
  EXPECT_NE(problem_of(o).message.find("swept twice"), std::string::npos);
  o.axes = {Axis(Kind::List, "K=1")};
  o.run.set["K"] = 2.0;
  EXPECT_NE(problem_of(o).message.find("both set and swept"), std::string::npos);
  o.run.set.clear();
  o.axes = {Axis(Kind::List, "Y=1")};  // computed by the listing
  SweepProblem listing = problem_of(o);
  EXPECT_EQ(listing.kind, SweepProblem::Kind::Listing);
  EXPECT_TRUE(HasErrors(listing.diagnostics));
  o.axes = {Axis(Kind::List, "K=1")};
  o.metrics = {"YF=final(YY)"};
  SweepProblem metric = problem_of(o);
  EXPECT_EQ(metric.kind, SweepProblem::Kind::Metric);
  ASSERT_EQ(metric.diagnostics.size(), 1u);
  EXPECT_EQ(metric.diagnostics[0].code, "E1501");
  EXPECT_EQ(metric.diagnostics[0].where.file, "--metric");
  EXPECT_EQ(metric.diagnostics[0].where.column, 10);  // YF=final(YY): YY is the 10th character
}

}  // namespace
}  // namespace intgrl
