// Summaries of a sample, e.g. one metric over the seeds of a run:
//   mean(x)             = sum x_i / n; NaN when empty.
//   sample_variance(x)  = sum (x_i - mean)^2 / (n - 1) by the corrected two-pass algorithm
//                         (Chan, Golub & LeVeque 1983): the second pass subtracts
//                         (sum (x_i - mean))^2 / n, the rounding error of the mean; NaN for n < 2.
//   t_interval(x, c)    = the two-sided Student t confidence interval for the mean at level c,
//                         mean -+ t_{(1 + c) / 2, n - 1} s / sqrt(n) (Student 1908).
#pragma once

#include <span>

namespace skyweave::stats {

struct Interval {
  double mean;
  double low;
  double high;
  double half_width;  // high - mean = mean - low
  int n;              // the sample size
};

double mean(std::span<const double> x);
double sample_variance(std::span<const double> x);

// n == 0: every field NaN (n = 0). n == 1: low = high = mean and half_width = NaN, which tells
// "no estimate of the spread" apart from the zero width of n >= 2 equal values; a band drawn
// from low to high collapses onto the mean. A confidence outside (0, 1) gives NaN bounds and
// half width.
Interval t_interval(std::span<const double> x, double confidence = 0.95);

}  // namespace skyweave::stats
