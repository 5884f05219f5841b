// A claim of the paper put to a test: for one metric with one value per seed, does variant `a`
// beat variant `b`? Welch's t-test (Welch 1947) for metrics that are means, the Mann-Whitney U
// test (Mann & Whitney 1947) for censored ones (a completion slot of an episode that did not
// complete counts as T + 1, the worst rank), both reported; the primary one decides at
// alpha = 0.05. A claim made of several comparisons holds when every comparison goes a's way
// significantly, does not hold when none does, and holds partly otherwise (the report says which).
#pragma once

#include <string>
#include <vector>

#include "common/stats/hypothesis.h"
#include "common/stats/summary.h"

namespace skyweave {

enum class Better { kHigher, kLower };
enum class PrimaryTest { kWelch, kMannWhitney };

struct Comparison {
  std::string claim;   // "C1"
  std::string metric;  // "final_reward"
  Better better = Better::kHigher;
  std::string a, b;            // the claim: a beats b
  std::vector<double> xa, xb;  // one value per seed
  PrimaryTest test = PrimaryTest::kWelch;
};

struct ComparisonResult {
  Comparison comparison;
  stats::Interval ia, ib;  // 95 % t intervals of the means
  stats::TestResult welch, mann_whitney;
  double p_value = 1.0;  // the primary test's
  // "a" (a beats b at alpha), "b" (b beats a at alpha), "none".
  std::string winner;
};

inline constexpr double kAlpha = 0.05;

ComparisonResult compare(Comparison c);

// "holds", "holds partly" or "does not hold" over the comparisons of one claim.
std::string verdict(const std::vector<ComparisonResult>& results);

// tables/claims.csv: one row per comparison, with the claim's verdict on each of its rows.
void write_claims(const std::vector<ComparisonResult>& results, const std::string& file);

// The claims as markdown: per claim its verdict, then one line per comparison.
std::vector<std::string> claims_markdown(const std::vector<ComparisonResult>& results);

}  // namespace skyweave
