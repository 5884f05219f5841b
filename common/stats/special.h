// Special functions under the t distribution and the tests of hypothesis.h.
//
// log_gamma(x) = log Gamma(x), x > 0: the Lanczos approximation (Lanczos 1964) with g = 7 and
//   Godfrey's nine coefficients, ~1e-15 relative; below 1/2 through Gamma(x) = Gamma(x + 1) / x.
//   Ours rather than std::lgamma, which writes the global `signgam` (a data race when two
//   threads draw at once).
// log_beta(a, b) = log B(a, b) = log Gamma(a) + log Gamma(b) - log Gamma(a + b), with
//   log Gamma(big) - log Gamma(big + small) not as a difference of two log-gammas, whose
//   rounding grows with their size (~1e-8 absolute for log B(df / 2, 1 / 2) at df = 1e7): by
//   the recurrence up to 100 and Stirling's series of the difference from there; a few 1e-15.
// regularized_incomplete_beta(x, a, b) = I_x(a, b) = B(x; a, b) / B(a, b): the continued
//   fraction of Abramowitz & Stegun 26.5.8 where it converges fast, x < (a + 1) / (a + b + 2),
//   and I_x(a, b) = 1 - I_{1-x}(b, a) elsewhere: the method of Numerical Recipes (3rd ed., 6.4).
//   Two changes keep large parameters accurate: the fraction is evaluated as its odd part, whose
//   leading term 1 + d1 is formed from 1 - x without cancellation (near the switch point that
//   term is ~2 / (a + b), and the plain fraction lost digits in proportion to a: 2e-10 relative
//   in the t CDF at df = 1e7), by the modified Lentz method (Lentz 1976; Thompson & Barnett 1986);
//   and x^a (1 - x)^b / B(a, b) takes out the terms of order a + b that cancel when both are large
//   (the way of DiDonato & Morris 1992). Checked against 60-digit arithmetic for a, b in
//   [0.01, 3e4]: within ~3e-13 of I (relative; absolute where I > 1/2), ~2e-12 below 1e-200;
//   the t distribution's lower tail within ~1e-14 relative for df from 0.5 to 1e11 (1e-13 below
//   1e-100).
// normal_cdf(z) = Phi(z), through std::erfc, which keeps the lower tail accurate (to ~z^2 1e-16
//   relative, the rounding of z / sqrt 2).
// normal_quantile(p) = Phi^-1(p): Newton's method on log Phi (concave, as Phi is log-concave)
//   from -sqrt(-2 log p), which lies below the root (Chernoff: Phi(-s) <= exp(-s^2 / 2) / 2), so
//   the iterates rise to the root without overshooting; to the precision of Phi.
//
// Arguments outside the domain (x <= 0 for log_gamma; a, b <= 0; x or p outside [0, 1]; NaN)
// give NaN.
#pragma once

namespace skyweave::stats {

double log_gamma(double x);
double log_beta(double a, double b);

// I_x(a, b) for a, b > 0, x in [0, 1]: 0 at x = 0, 1 at x = 1.
double regularized_incomplete_beta(double x, double a, double b);
// The same with y = 1 - x from the caller, who may know it to more digits than 1 - x has (the t
// distribution: x = df / (df + t^2), y = t^2 / (df + t^2)).
double regularized_incomplete_beta(double x, double y, double a, double b);

double normal_cdf(double z);
// -inf at p = 0, +inf at p = 1.
double normal_quantile(double p);

}  // namespace skyweave::stats
