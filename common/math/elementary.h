// The elementary functions of the result path (exp, log, pow, the trigonometric functions, erfc),
// written out in this library rather than taken from the C library.
//
// Why: glibc picks the code of exp, log, pow, sin, cos, atan2 (and of erfc, which calls exp) when
// a program loads, by the CPU it finds: an FMA variant on a CPU with FMA, another without. The
// variants round differently in the last bit now and then, and one bit in a radio rate or a GP
// kernel is enough for training to take another path. These functions are plain double
// arithmetic (+, -, *, /, sqrt, exact scaling by powers of two), compiled without contraction
// into FMA, so a given binary gives the same bits on every x86-64 CPU it runs on.
//
// Accuracy (tests/math/elementary_test.cc checks it against long double references): exp within
// 1 ulp; log, log2 1.5; expm1 1 for |x| < 0.35, 4 beyond; sin, cos 1.5 for |x| < 7, 2.5 up to 1e5
// (deterministic but inexact beyond 2^20 pi/2); atan2 2.5; tanh 3; erfc 4; pow(x, y) =
// exp(y log x) within 2 + 1.5 |y log x|. Special values follow C (NaN in, NaN out; exp(-inf) = 0,
// log(0) = -inf, sin(-0) = -0, ...).
#pragma once

namespace skyweave::math {

double exp(double x);
// exp(x) - 1, accurate near 0.
double expm1(double x);
double log(double x);
double log2(double x);
// x^y for x >= 0 (and for x < 0 with an integral y).
double pow(double x, double y);
double tanh(double x);

double sin(double x);
double cos(double x);
// The angle of (x, y) in [-pi, pi].
double atan2(double y, double x);

// The complementary error function, 1 - erf(x).
double erfc(double x);

}  // namespace skyweave::math
