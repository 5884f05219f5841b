#include "launcher/figures/claims.h"

#include <fmt/format.h>

#include <algorithm>

#include "launcher/figures/run_table.h"

namespace skyweave {
namespace {

// Higher-is-better and lower-is-better metrics alike: > 0 when a's values are the better ones.
double a_side(const stats::TestResult& t, Better better) {
  // Hedges' g and the rank-biserial r are both > 0 when a's values are the larger.
  return better == Better::kHigher ? t.effect_size : -t.effect_size;
}

std::string interval_text(const stats::Interval& i) {
  return fmt::format("{:.4g} [{:.4g}, {:.4g}]", i.mean, i.low, i.high);
}

// The claims in order of first appearance, each with its comparisons.
std::vector<std::pair<std::string, std::vector<ComparisonResult>>> by_claim(
    const std::vector<ComparisonResult>& results) {
  std::vector<std::pair<std::string, std::vector<ComparisonResult>>> out;
  for (const auto& r : results) {
    auto it = std::find_if(out.begin(), out.end(),
                           [&](const auto& p) { return p.first == r.comparison.claim; });
    if (it == out.end()) {
      out.push_back({r.comparison.claim, {}});
      it = out.end() - 1;
    }
    it->second.push_back(r);
  }
  return out;
}

}  // namespace

ComparisonResult compare(Comparison c) {
  ComparisonResult r;
  r.ia = stats::t_interval(c.xa);
  r.ib = stats::t_interval(c.xb);
  r.welch = stats::welch_t_test(c.xa, c.xb);
  r.mann_whitney = stats::mann_whitney_u(c.xa, c.xb);
  const stats::TestResult& primary = c.test == PrimaryTest::kWelch ? r.welch : r.mann_whitney;
  r.p_value = primary.p_value;
  const double side = a_side(primary, c.better);
  r.winner = !(r.p_value < kAlpha) || side == 0 ? "none" : side > 0 ? "a" : "b";
  r.comparison = std::move(c);
  return r;
}

std::string verdict(const std::vector<ComparisonResult>& results) {
  int won = 0;
  for (const auto& r : results) won += r.winner == "a";
  if (!results.empty() && won == static_cast<int>(results.size())) return "holds";
  return won == 0 ? "does not hold" : "holds partly";
}

void write_claims(const std::vector<ComparisonResult>& results, const std::string& file) {
  TableWriter t({"claim",  "metric", "better",        "a",        "b",       "n_a",
                 "mean_a", "low_a",  "high_a",        "n_b",      "mean_b",  "low_b",
                 "high_b", "test",   "welch_t",       "welch_df", "welch_p", "hedges_g",
                 "mw_u",   "mw_p",   "rank_biserial", "winner",   "verdict"});
  for (const auto& [claim, group] : by_claim(results)) {
    const std::string v = verdict(group);
    for (const auto& r : group) {
      const Comparison& c = r.comparison;
      std::vector<std::string> row = {c.claim, c.metric,
                                      c.better == Better::kHigher ? "higher" : "lower", c.a, c.b};
      for (const stats::Interval* i : {&r.ia, &r.ib}) {
        for (double x : {static_cast<double>(i->n), i->mean, i->low, i->high}) {
          row.push_back(cell(x));
        }
      }
      row.push_back(c.test == PrimaryTest::kWelch ? "welch" : "mann_whitney");
      for (double x :
           {r.welch.statistic, r.welch.df, r.welch.p_value, r.welch.effect_size,
            r.mann_whitney.statistic, r.mann_whitney.p_value, r.mann_whitney.effect_size}) {
        row.push_back(cell(x));
      }
      row.push_back(r.winner);
      row.push_back(v);
      t.add(std::move(row));
    }
  }
  t.write(file);
}

std::vector<std::string> claims_markdown(const std::vector<ComparisonResult>& results) {
  std::vector<std::string> lines;
  for (const auto& [claim, group] : by_claim(results)) {
    lines.push_back(fmt::format("**{}: {}.**", claim, verdict(group)));
    lines.push_back("");
    lines.push_back(
        "| metric | better | a: mean [95% t] | b: mean [95% t] | Welch p | g | MW p | r | wins |");
    lines.push_back("|---|---|---|---|---|---|---|---|---|");
    for (const auto& r : group) {
      const Comparison& c = r.comparison;
      const std::string primary = c.test == PrimaryTest::kWelch ? "Welch" : "MW";
      lines.push_back(
          fmt::format("| {} | {} | {}: {} | {}: {} | {:.3g} | {:.2f} | {:.3g} | {:.2f} | {} ({}) |",
                      c.metric, c.better == Better::kHigher ? "higher" : "lower", c.a,
                      interval_text(r.ia), c.b, interval_text(r.ib), r.welch.p_value,
                      r.welch.effect_size, r.mann_whitney.p_value, r.mann_whitney.effect_size,
                      r.winner == "a"   ? c.a
                      : r.winner == "b" ? c.b
                                        : "neither",
                      primary));
    }
    lines.push_back("");
  }
  return lines;
}

}  // namespace skyweave
