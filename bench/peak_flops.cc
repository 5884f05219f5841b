// Single-core FP32 peak, the yardstick of the MADDPG update's GFLOP/s (README
// "Performance"). Two measures, one JSON line each:
//   fma:  the machine's arithmetic ceiling, independent vector FMAs in registers (16 chains, more
//         than latency x pipes on any current x86 core), widest ISA this build targets;
//   gemm: a practical ceiling, Eigen's float GEMM on 1024 x 1024 matrices (cache-blocked, what
//         Eigen can reach when the shapes are kind).
// Build for x86-64-v3 (AVX2) or -march=native (AVX-512 where the CPU has it), run on an idle
// core; take the best of a few runs.
#include <immintrin.h>

#include <Eigen/Core>
#include <algorithm>
#include <chrono>
#include <cstdio>

namespace {

using Clock = std::chrono::steady_clock;

#if defined(__AVX512F__)
using Vec = __m512;
constexpr int kLanes = 16;
constexpr const char* kIsa = "avx512";
inline Vec splat(float x) { return _mm512_set1_ps(x); }
inline Vec fma(Vec a, Vec b, Vec c) { return _mm512_fmadd_ps(a, b, c); }
// Not _mm512_reduce_add_ps: GCC 12 warns inside it (-Wuninitialized, a false positive).
inline float sum(Vec v) {
  alignas(64) float f[16];
  _mm512_store_ps(f, v);
  float s = 0;
  for (float x : f) s += x;
  return s;
}
#elif defined(__AVX2__) && defined(__FMA__)
using Vec = __m256;
constexpr int kLanes = 8;
constexpr const char* kIsa = "avx2";
inline Vec splat(float x) { return _mm256_set1_ps(x); }
inline Vec fma(Vec a, Vec b, Vec c) { return _mm256_fmadd_ps(a, b, c); }
inline float sum(Vec v) {
  alignas(32) float f[8];
  _mm256_store_ps(f, v);
  return f[0] + f[1] + f[2] + f[3] + f[4] + f[5] + f[6] + f[7];
}
#else
#error "peak_flops needs AVX2+FMA or AVX-512: configure with -DSKYWEAVE_MARCH=x86-64-v3 or native"
#endif

constexpr int kChains = 16;

// Returns FLOP/s; `sink` keeps the chains alive.
double fma_peak(long iterations, float& sink) {
  Vec acc[kChains];
  for (int c = 0; c < kChains; ++c) acc[c] = splat(1.0f + 1e-3f * c);
  // x -> x * a + b with a just below 1 stays bounded over any number of iterations.
  const Vec a = splat(0.999999f), b = splat(1e-6f);
  const auto t0 = Clock::now();
  for (long k = 0; k < iterations; ++k) {
    // Without -ffast-math the compiler must perform every one of these roundings.
    for (int c = 0; c < kChains; ++c) acc[c] = fma(acc[c], a, b);
  }
  const double s = std::chrono::duration<double>(Clock::now() - t0).count();
  float total = 0;
  for (int c = 0; c < kChains; ++c) total += sum(acc[c]);
  sink += total;
  return 2.0 * kLanes * kChains * static_cast<double>(iterations) / s;
}

double gemm_peak(int n, int repeats, float& sink) {
  Eigen::MatrixXf a = Eigen::MatrixXf::Random(n, n), b = Eigen::MatrixXf::Random(n, n);
  Eigen::MatrixXf c(n, n);
  c.noalias() = a * b;  // warm-up
  const auto t0 = Clock::now();
  for (int r = 0; r < repeats; ++r) c.noalias() = a * b;
  const double s = std::chrono::duration<double>(Clock::now() - t0).count();
  sink += c(0, 0);
  return 2.0 * n * n * static_cast<double>(n) * repeats / s;
}

}  // namespace

int main() {
  float sink = 0;
  double best_fma = 0, best_gemm = 0;
  for (int run = 0; run < 5; ++run) {
    best_fma = std::max(best_fma, fma_peak(200'000'000, sink));
    best_gemm = std::max(best_gemm, gemm_peak(1024, 20, sink));
  }
  std::printf("{\"measure\": \"fma\", \"isa\": \"%s\", \"chains\": %d, \"gflops\": %.1f}\n", kIsa,
              kChains, best_fma * 1e-9);
  std::printf("{\"measure\": \"gemm\", \"n\": 1024, \"gflops\": %.1f, \"checksum\": %g}\n",
              best_gemm * 1e-9, static_cast<double>(sink));
  return 0;
}
