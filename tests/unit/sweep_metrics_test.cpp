// The metric language of `intgrl sweep`: the reducers against series whose
// results are worked out by hand, and --metric parsing and evaluation on a
// compiled listing.
#include <cmath>
#include <limits>

#include <gtest/gtest.h>

#include "intgrl/intgrl.h"
#include "intgrl/model.h"
#include "runtime/sweep/metric.h"
#include "runtime/sweep/reducer.h"

namespace intgrl::sweep {
namespace {

// t = 0, 1, 2, 3, 4 with v = 1, 3, -2, 3, 0.
const std::vector<double> kT = {0, 1, 2, 3, 4};
const std::vector<double> kV = {1, 3, -2, 3, 0};

std::optional<double> Reduce(ReducerKind kind, double constant = 0.0, const std::vector<double>& t = kT,
                             const std::vector<double>& v = kV) {
  std::unique_ptr<Reducer> r = MakeReducer(kind, constant);
  for (std::size_t i = 0; i < t.size(); ++i) r->Add(t[i], v[i]);
  return r->Result();
}

TEST(SweepReducers, AgreeWithHandComputedValues) {
  EXPECT_EQ(Reduce(ReducerKind::Max), 3.0);
  EXPECT_EQ(Reduce(ReducerKind::Min), -2.0);
  EXPECT_EQ(Reduce(ReducerKind::Mean), 1.0);                // (1+3-2+3+0)/5
  EXPECT_DOUBLE_EQ(*Reduce(ReducerKind::Rms), std::sqrt(23.0 / 5));  // (1+9+4+9+0)/5
  EXPECT_EQ(Reduce(ReducerKind::Final), 0.0);
  // Trapezoid: (1+3)/2 + (3-2)/2 + (-2+3)/2 + (3+0)/2 = 2 + 0.5 + 0.5 + 1.5.
  EXPECT_EQ(Reduce(ReducerKind::Integral), 4.5);
  EXPECT_EQ(Reduce(ReducerKind::Argmax), 1.0);  // the first of the two 3s
  EXPECT_EQ(Reduce(ReducerKind::Argmin), 2.0);
  // at(2.5): halfway between -2 and 3: 0.5; at a point: its value; outside: none.
  EXPECT_EQ(Reduce(ReducerKind::At, 2.5), 0.5);
  EXPECT_EQ(Reduce(ReducerKind::At, 3.0), 3.0);
  EXPECT_EQ(Reduce(ReducerKind::At, 0.0), 1.0);
  EXPECT_EQ(Reduce(ReducerKind::At, 4.5), std::nullopt);
  // cross(v, 2): first from 1 to 3 between t=0 and 1, at t = 0 + (2-1)/(3-1) = 0.5.
  EXPECT_EQ(Reduce(ReducerKind::Cross, 2.0), 0.5);
  // cross(v, 0): 3 -> -2 between t=1 and 2: 1 + 3/5 = 1.6.
  EXPECT_DOUBLE_EQ(*Reduce(ReducerKind::Cross, 0.0), 1.6);
  EXPECT_EQ(Reduce(ReducerKind::Cross, 5.0), std::nullopt);
}

TEST(SweepReducers, CrossingsAtALevelPointAndEmptySeries) {
  // 0, 1 (= level), 2: crossing upward at the point itself, t = 1.
  EXPECT_EQ(Reduce(ReducerKind::Cross, 1.0, {0, 1, 2}, {0, 1, 2}), 1.0);
  // Starting at the level is not a crossing; leaving it and coming back is.
  EXPECT_EQ(Reduce(ReducerKind::Cross, 1.0, {0, 1, 2}, {1, 2, 0}), 1.5);
  for (ReducerKind k : {ReducerKind::Max, ReducerKind::Mean, ReducerKind::Final, ReducerKind::Integral}) {
    EXPECT_EQ(Reduce(k, 0.0, {}, {}), std::nullopt);
  }
  // A NaN makes max NaN (a fault is not hidden) and argmax skips it.
  double nan = std::numeric_limits<double>::quiet_NaN();
  EXPECT_TRUE(std::isnan(*Reduce(ReducerKind::Max, 0.0, {0, 1, 2}, {1, nan, 0})));
  EXPECT_EQ(Reduce(ReducerKind::Argmax, 0.0, {0, 1, 2}, {1, nan, 2}), 2.0);
}

class SweepMetricParse : public ::testing::Test {
 protected:
  void SetUp() override {
    LoadResult loaded = LoadString("m.csmp", R"(TITLE M
STORAGE A(2)
TABLE A(1-2)=5.,7.
FIXED N
Y = INTGRL(1.0, -K*Y)
N = 3
PARAM K=1.0
TIMER FINTIM=1.0, DELT=0.01, PRDEL=0.25
PRINT Y
END
STOP
)");
    ASSERT_TRUE(loaded) << RenderAll(loaded.diagnostics);
    model_ = loaded.model;
  }
  std::optional<std::vector<Metric>> Parse(const std::vector<std::string>& texts) {
    return ParseMetrics(texts, {"RUN", "K"}, *model_, messages_);
  }
  const std::string& Messages() const { return messages_; }
  std::uint32_t Slot(const std::string& name) const { return model_->slot(name); }
  std::shared_ptr<const Model> model_;
  std::string messages_;
};

TEST_F(SweepMetricParse, ExpressionsUseTheListingsArithmetic) {
  auto m = Parse({"e=final(y*2+1)", "Q=max(N/2)", "R=max(1/2*Y)", "S=max(A(2)+ABS(-K))", "T=at(0.5*2, Y.GT.0.5)",
                  "U=cross(Y, EXP(-0.5))"});
  ASSERT_TRUE(m) << Messages();
  ASSERT_EQ(m->size(), 6u);
  EXPECT_EQ((*m)[0].name, "E");
  std::vector<double> slots(model_->slot_count(), 0.0);
  slots[Slot("Y")] = 0.25;
  slots[Slot("N")] = 3;
  slots[Slot("K")] = 1.5;
  slots[Slot("A(2)")] = 7;
  EXPECT_EQ((*m)[0].expression.Evaluate(0, slots.data()), 1.5);
  EXPECT_EQ((*m)[1].expression.Evaluate(0, slots.data()), 1.0);  // INTEGER 3/2 is 1
  EXPECT_EQ((*m)[2].expression.Evaluate(0, slots.data()), 0.0);  // 1/2 is 0, as in FORTRAN
  EXPECT_EQ((*m)[3].expression.Evaluate(0, slots.data()), 8.5);
  EXPECT_EQ((*m)[4].reducer, ReducerKind::At);
  EXPECT_EQ((*m)[4].constant, 1.0);
  EXPECT_EQ((*m)[4].expression.Evaluate(0, slots.data()), 0.0);
  EXPECT_DOUBLE_EQ((*m)[5].constant, std::exp(-0.5));
}

TEST_F(SweepMetricParse, MistakesAreLocatedWithACaretAndASuggestion) {
  EXPECT_FALSE(Parse({"E=maxx(Y)"}));
  EXPECT_NE(Messages().find("--metric:1:3: error[E1502]: MAXX is not a reducer; did you mean max?"), std::string::npos)
      << Messages();
  EXPECT_NE(Messages().find("    1 | E=maxx(Y)\n      |   ^~~~"), std::string::npos) << Messages();
  EXPECT_FALSE(Parse({"E=max(abs(THX))"}));
  EXPECT_NE(Messages().find("--metric:1:11: error[E1501]: THX is not a variable of the listing"), std::string::npos)
      << Messages();
  EXPECT_FALSE(Parse({"E=max(Y"}));
  EXPECT_NE(Messages().find("E1"), std::string::npos);
  EXPECT_FALSE(Parse({"max(Y)"}));
  EXPECT_NE(Messages().find("E1500"), std::string::npos);
  EXPECT_FALSE(Parse({"K=max(Y)"}));
  EXPECT_NE(Messages().find("K is already a column"), std::string::npos);
  EXPECT_FALSE(Parse({"E=at(K, Y)"}));
  EXPECT_NE(Messages().find("must be a number"), std::string::npos);
  EXPECT_FALSE(Parse({"E=max(INTGRL(0,Y))"}));
  EXPECT_NE(Messages().find("keeps state"), std::string::npos);
  EXPECT_FALSE(Parse({"E=at(Y)"}));
  EXPECT_NE(Messages().find("at(T, e)"), std::string::npos);
  EXPECT_FALSE(Parse({"E=Y+1"}));
  EXPECT_NE(Messages().find("a reducer applied"), std::string::npos);
}

}  // namespace
}  // namespace intgrl::sweep
