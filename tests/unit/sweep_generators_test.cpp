// The run-list generators of `intgrl sweep`: --grid (linspace), --list, the
// product order, --random with its distributions and --lhs. Expected values
// are derived by hand from the definitions (docs/sweeps.md).
#include <algorithm>
#include <cmath>
#include <set>

#include <gtest/gtest.h>

#include "runtime/sweep/distribution.h"
#include "runtime/sweep/run_list.h"
#include "runtime/sweep/shard.h"
#include "runtime/sweep/sweep_axis.h"

namespace intgrl::sweep {
namespace {

SweepAxis Grid(const std::string& text) {
  SweepAxis a;
  std::string error;
  EXPECT_TRUE(ParseGrid(text, a, error)) << error;
  return a;
}

SweepAxis List(const std::string& text) {
  SweepAxis a;
  std::string error;
  EXPECT_TRUE(ParseList(text, a, error)) << error;
  return a;
}

SweepAxis Random(const std::string& text) {
  SweepAxis a;
  std::string error;
  EXPECT_TRUE(ParseRandom(text, a, error)) << error;
  return a;
}

TEST(SweepGrid, IncludesBothEndsAndIsEvenlySpaced) {
  SweepAxis a = Grid("k1=5:30:6");
  EXPECT_EQ(a.name, "K1");
  // 5 + i*(30-5)/5: 5, 10, 15, 20, 25, 30, each exact in binary.
  EXPECT_EQ(a.values, (std::vector<double>{5, 10, 15, 20, 25, 30}));
  // (0*(10-i) + 1*i)/10 is the double nearest i/10: 0.3 prints as 0.3.
  SweepAxis b = Grid("MU=0:1:11");
  ASSERT_EQ(b.values.size(), 11u);
  EXPECT_EQ(b.values[3], 0.3);
  EXPECT_EQ(b.values[7], 0.7);
  EXPECT_EQ(b.values.front(), 0.0);
  EXPECT_EQ(b.values.back(), 1.0);
  // Descending grids are fine.
  EXPECT_EQ(Grid("X=1:0:3").values, (std::vector<double>{1, 0.5, 0}));
  EXPECT_EQ(Grid("X=2:2:1").values, (std::vector<double>{2}));
}

TEST(SweepGrid, MalformedIsRefusedWithTheForm) {
  SweepAxis a;
  std::string error;
  EXPECT_FALSE(ParseGrid("K1=5:30", a, error));
  EXPECT_NE(error.find("NAME=FROM:TO:COUNT"), std::string::npos);
  EXPECT_FALSE(ParseGrid("K1=5:30:2.5", a, error));
  EXPECT_NE(error.find("whole number"), std::string::npos);
  EXPECT_FALSE(ParseGrid("K1=5:30:0", a, error));
  EXPECT_FALSE(ParseGrid("K1=5:30:1", a, error));
  EXPECT_NE(error.find("both FROM and TO"), std::string::npos);
  EXPECT_FALSE(ParseGrid("=5:30:3", a, error));
  EXPECT_FALSE(ParseList("K1=1,x,3", a, error));
  EXPECT_NE(error.find("'x' is not a number"), std::string::npos);
}

TEST(SweepRunList, ProductWithTheFirstOptionOutermost) {
  RunList list({List("MU=0.1,0.2,0.3"), Grid("K1=10:30:3")}, {});
  ASSERT_EQ(list.size(), 9);
  EXPECT_EQ(list.Point(0), (std::vector<double>{0.1, 10}));
  EXPECT_EQ(list.Point(1), (std::vector<double>{0.1, 20}));
  EXPECT_EQ(list.Point(2), (std::vector<double>{0.1, 30}));
  EXPECT_EQ(list.Point(3), (std::vector<double>{0.2, 10}));
  EXPECT_EQ(list.Point(8), (std::vector<double>{0.3, 30}));
}

TEST(SweepDistribution, QuantilesMatchClosedForms) {
  // Standard normal quantiles from tables (Abramowitz & Stegun 26.2):
  // Phi^-1(0.975) = 1.959963984540054, Phi^-1(0.5) = 0, Phi^-1(1e-10) = -6.361340902404056.
  EXPECT_NEAR(NormalQuantile(0.975), 1.959963984540054, 1e-14);
  EXPECT_NEAR(NormalQuantile(0.5), 0.0, 1e-15);
  EXPECT_NEAR(NormalQuantile(0.025), -1.959963984540054, 1e-14);
  EXPECT_NEAR(NormalQuantile(1e-10), -6.361340902404056, 1e-11);
  Distribution d;
  std::string error;
  ASSERT_TRUE(ParseDistribution("uniform(0.1, 0.3)", d, error));
  EXPECT_DOUBLE_EQ(d.Quantile(0.25), 0.15);
  ASSERT_TRUE(ParseDistribution("NORMAL(2,0.5)", d, error));
  EXPECT_NEAR(d.Quantile(0.975), 2 + 0.5 * 1.959963984540054, 1e-13);
  ASSERT_TRUE(ParseDistribution("lognormal(0,1)", d, error));
  EXPECT_NEAR(d.Quantile(0.975), std::exp(1.959963984540054), 1e-12);
  // triangular(0, 1, 4): F(1) = (c-a)/(b-a) = 1/4, F(x) = x^2/4 below the
  // mode, so the 0.0625 quantile is 0.5; above it 1-(4-x)^2/12.
  ASSERT_TRUE(ParseDistribution("triangular(0,1,4)", d, error));
  EXPECT_NEAR(d.Quantile(0.0625), 0.5, 1e-15);
  EXPECT_NEAR(d.Quantile(0.25), 1.0, 1e-15);
  EXPECT_NEAR(d.Quantile(1 - 1.0 / 12), 3.0, 1e-14);
}

TEST(SweepDistribution, BadTextIsRefused) {
  Distribution d;
  std::string error;
  EXPECT_FALSE(ParseDistribution("gauss(0,1)", d, error));
  EXPECT_NE(error.find("unknown distribution 'GAUSS'"), std::string::npos);
  EXPECT_FALSE(ParseDistribution("uniform(1)", d, error));
  EXPECT_FALSE(ParseDistribution("uniform(2,1)", d, error));
  EXPECT_FALSE(ParseDistribution("normal(0,-1)", d, error));
  EXPECT_FALSE(ParseDistribution("triangular(0,5,4)", d, error));
}

TEST(SweepRandom, CountBoundsAndReproducibility) {
  RandomOptions r{1000, 42, false};
  RunList list({Random("MU=uniform(0.1,0.3)"), Random("DELTA=triangular(0.01,0.05,0.1)")}, r);
  ASSERT_EQ(list.size(), 1000);
  RunList again({Random("MU=uniform(0.1,0.3)"), Random("DELTA=triangular(0.01,0.05,0.1)")}, r);
  double sum = 0;
  for (long long i = 0; i < list.size(); ++i) {
    std::vector<double> p = list.Point(i);
    EXPECT_GT(p[0], 0.1);
    EXPECT_LT(p[0], 0.3);
    EXPECT_GT(p[1], 0.01);
    EXPECT_LT(p[1], 0.1);
    EXPECT_EQ(p, again.Point(i));
    sum += p[0];
  }
  // The mean of 1000 uniform(0.1,0.3) draws: 0.2 +- 3 sigma, sigma = 0.2/sqrt(12*1000).
  EXPECT_NEAR(sum / 1000, 0.2, 3 * 0.2 / std::sqrt(12000.0));
  // Another seed, other values.
  RunList other({Random("MU=uniform(0.1,0.3)"), Random("DELTA=triangular(0.01,0.05,0.1)")}, {1000, 43, false});
  EXPECT_NE(list.Point(0), other.Point(0));
}

TEST(SweepRandom, APointDependsOnItsIndexAloneSoShardsAndThreadsAgree) {
  RandomOptions r{50, 7, true};
  RunList list({Random("MU=normal(0.3,0.05)")}, r);
  // Every shard computes its points without the others: the values of the
  // 3 shards together are the values of the whole list, point by point.
  for (long long k = 1; k <= 3; ++k) {
    Shard shard{k, 3};
    RunList fresh({Random("MU=normal(0.3,0.05)")}, r);
    for (long long i = 0; i < 50; ++i) {
      if (shard.Contains(i)) {
        EXPECT_EQ(fresh.Point(i), list.Point(i));
      }
    }
  }
  // Asking in reverse order gives the same values (no generator state).
  std::vector<std::vector<double>> forward, backward;
  for (long long i = 0; i < 50; ++i) forward.push_back(list.Point(i));
  for (long long i = 50; i-- > 0;) backward.insert(backward.begin(), list.Point(i));
  EXPECT_EQ(forward, backward);
}

TEST(SweepRandom, LatinHypercubePutsOneValueInEachStratum) {
  const long long n = 40;
  RunList list({Random("A=uniform(0,1)"), Random("B=uniform(10,20)")}, {n, 3, true});
  std::set<long long> strata_a, strata_b;
  for (long long i = 0; i < n; ++i) {
    std::vector<double> p = list.Point(i);
    strata_a.insert(static_cast<long long>(std::floor(p[0] * n)));
    strata_b.insert(static_cast<long long>(std::floor((p[1] - 10) / 10 * n)));
  }
  EXPECT_EQ(strata_a.size(), static_cast<std::size_t>(n));
  EXPECT_EQ(strata_b.size(), static_cast<std::size_t>(n));
  EXPECT_EQ(*strata_a.begin(), 0);
  EXPECT_EQ(*strata_a.rbegin(), n - 1);
}

TEST(SweepRandom, WithAGridEveryGridPointSeesTheSameSamples) {
  RunList list({List("K1=10,20"), Random("MU=uniform(0,1)")}, {5, 9, false});
  ASSERT_EQ(list.size(), 10);
  for (long long s = 0; s < 5; ++s) {
    EXPECT_EQ(list.Point(s)[0], 10);
    EXPECT_EQ(list.Point(5 + s)[0], 20);
    EXPECT_EQ(list.Point(s)[1], list.Point(5 + s)[1]);
  }
}

TEST(SweepShard, InterleavedSlicesCoverTheListOnce) {
  std::vector<int> owner(23, 0);
  for (long long k = 1; k <= 4; ++k) {
    for (long long i = 0; i < 23; ++i) {
      if (Shard{k, 4}.Contains(i)) ++owner[static_cast<std::size_t>(i)];
    }
  }
  EXPECT_TRUE(std::all_of(owner.begin(), owner.end(), [](int n) { return n == 1; }));
  EXPECT_TRUE((Shard{2, 4}.Contains(1)));
  EXPECT_TRUE((Shard{2, 4}.Contains(5)));
  Shard s;
  std::string error;
  EXPECT_TRUE(ParseShard("3/8", s, error));
  EXPECT_EQ(s.index, 3);
  EXPECT_FALSE(ParseShard("0/8", s, error));
  EXPECT_FALSE(ParseShard("9/8", s, error));
  EXPECT_FALSE(ParseShard("3", s, error));
}

}  // namespace
}  // namespace intgrl::sweep
