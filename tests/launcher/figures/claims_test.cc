#include "launcher/figures/claims.h"

#include <gtest/gtest.h>

namespace skyweave {
namespace {

// a = 10..14 and b = 1..5: means 12 and 3, both variances 2.5, so the standard error is
// sqrt(2.5/5 + 2.5/5) = 1 and Welch's t = 9 with df = 8 (equal variances and sizes).
const std::vector<double> kHigh{10, 11, 12, 13, 14}, kLow{1, 2, 3, 4, 5};

TEST(Claims, HigherIsBetterGoesToTheLargerSample) {
  const ComparisonResult r = compare({"C", "m", Better::kHigher, "a", "b", kHigh, kLow});
  EXPECT_DOUBLE_EQ(r.welch.statistic, 9.0);
  EXPECT_NEAR(r.welch.df, 8.0, 1e-12);
  EXPECT_LT(r.p_value, kAlpha);
  EXPECT_EQ(r.winner, "a");
  EXPECT_DOUBLE_EQ(r.ia.mean, 12.0);
}

TEST(Claims, LowerIsBetterGoesTheOtherWay) {
  EXPECT_EQ(compare({"C", "m", Better::kLower, "a", "b", kHigh, kLow}).winner, "b");
  EXPECT_EQ(compare({"C", "m", Better::kLower, "a", "b", kLow, kHigh}).winner, "a");
}

TEST(Claims, OverlappingSamplesHaveNoWinner) {
  // Means 3 and 3.2, standard error 1: t = -0.2, far from significant.
  const std::vector<double> shifted{1.2, 2.2, 3.2, 4.2, 5.2};
  EXPECT_EQ(compare({"C", "m", Better::kHigher, "a", "b", kLow, shifted}).winner, "none");
}

TEST(Claims, MannWhitneyDecidesWhenItIsThePrimaryTest) {
  // Completion slots, lower is better, a = {1, 2, 3} against b = {4, 5, 6}: U_a = 0, the exact
  // two-sided p = 2 / C(6, 3) = 0.1 > alpha, so no winner although every a beats every b.
  const ComparisonResult r = compare(
      {"C", "m", Better::kLower, "a", "b", {1, 2, 3}, {4, 5, 6}, PrimaryTest::kMannWhitney});
  EXPECT_NEAR(r.p_value, 0.1, 1e-12);
  EXPECT_EQ(r.winner, "none");
}

TEST(Claims, VerdictHoldsOnlyWhenEveryComparisonGoesTheClaimsWay) {
  const ComparisonResult win = compare({"C", "m", Better::kHigher, "a", "b", kHigh, kLow});
  const ComparisonResult loss = compare({"C", "m", Better::kHigher, "a", "b", kLow, kHigh});
  EXPECT_EQ(verdict({win, win}), "holds");
  EXPECT_EQ(verdict({win, loss}), "holds partly");
  EXPECT_EQ(verdict({loss, loss}), "does not hold");
  EXPECT_EQ(verdict({}), "does not hold");
}

}  // namespace
}  // namespace skyweave
