// Student's t distribution with df > 0 degrees of freedom, df real (Welch's df is fractional):
//   student_t_cdf(t, df) = P(T <= t) = I_x(df / 2, 1 / 2) / 2 for t <= 0, x = df / (df + t^2),
//                          and 1 - P(T <= -t) for t > 0 (Abramowitz & Stegun, ch. 26),
//                          with 1 - x = t^2 / (df + t^2) handed over as formed, not as 1 - x
//                          (special.h: ~1e-14 relative in the lower tail, df 0.5 to 1e11).
//   student_t_quantile(p, df) = the t with P(T <= t) = p: Newton's method on the lower tail from
//                          the normal quantile. The CDF is convex for t <= 0 (the density rises
//                          towards 0) and the t quantile of q < 1/2 lies below the normal one
//                          (P(T <= z) = E[Phi(z sqrt(V / df))] >= Phi(z) for z <= 0 by Jensen,
//                          Phi(z sqrt(s)) being convex in s), so the iterates fall to the root
//                          without overshooting it; to ~1e-15 relative.
// df = +inf is the standard normal. df <= 0, NaN arguments and p outside [0, 1] give NaN;
// the quantile is -inf at p = 0 and +inf at p = 1.
#pragma once

namespace skyweave::stats {

double student_t_cdf(double t, double df);
double student_t_quantile(double p, double df);

}  // namespace skyweave::stats
