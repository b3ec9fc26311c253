// vector_math_bench: the vector math libraries the lanes could call for
// SIN, COS, EXP, ALOG, ALOG10, ATAN, ATAN2, TANH and ** (docs/performance.md,
// "Lanes: vector math"), against glibc's scalar functions.
//
// First a table of accuracy: for each function, 1,000,000 arguments drawn
// over a range (a fixed seed), the largest error in ulps of each library
// against the long double function (x87, 64-bit mantissa: its own error is
// about 2^-11 of a double ulp, so it stands for the exact value), and how
// many results differ in any bit between SLEEF's FMA variants of every
// width (purecfma W=1, avx2128 W=2, avx2 W=4, avx512f W=8) and between
// libmvec's widths (SSE W=2, AVX2 W=4, AVX-512 W=8), and how many of a
// lane's SLEEF values change with what the other lanes hold. Then Google
// Benchmark's timings, nanoseconds per value, for glibc (a loop of scalar
// calls), SLEEF (1.0-ulp variants) and libmvec, 4 and 8 values per call.
//
// Needs a CPU with AVX-512F (the development machine): it is compiled with
// -mavx2 -mfma -mavx512f and refuses to run elsewhere.
#include <immintrin.h>
#include <sleef.h>

#include <benchmark/benchmark.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstring>
#include <random>
#include <string_view>
#include <vector>

// glibc's libmvec (the x86_64 vector ABI names: b = SSE, d = AVX2,
// e = AVX-512; N2/N4/N8 the width; v / vv one or two vector arguments).
extern "C" {
#define MVEC1(name)                         \
  __m128d _ZGVbN2v_##name(__m128d);         \
  __m256d _ZGVdN4v_##name(__m256d);         \
  __m512d _ZGVeN8v_##name(__m512d);
#define MVEC2(name)                            \
  __m128d _ZGVbN2vv_##name(__m128d, __m128d);  \
  __m256d _ZGVdN4vv_##name(__m256d, __m256d);  \
  __m512d _ZGVeN8vv_##name(__m512d, __m512d);
MVEC1(sin) MVEC1(cos) MVEC1(exp) MVEC1(log) MVEC1(log10) MVEC1(atan) MVEC1(tanh)
MVEC2(atan2) MVEC2(pow)
#undef MVEC1
#undef MVEC2
}

namespace {

// One function in every form: glibc's double and long double, SLEEF at
// W = 1, 2, 4, 8, libmvec at W = 2, 4, 8. A one-argument function ignores y.
struct Function {
  const char* name;
  double (*glibc)(double, double);
  long double (*exact)(long double, long double);
  double (*sleef1)(double, double);
  __m128d (*sleef2)(__m128d, __m128d);
  __m256d (*sleef4)(__m256d, __m256d);
  __m512d (*sleef8)(__m512d, __m512d);
  __m128d (*mvec2)(__m128d, __m128d);
  __m256d (*mvec4)(__m256d, __m256d);
  __m512d (*mvec8)(__m512d, __m512d);
  // The arguments: x uniform in [lo, hi] (log-uniform when log_x), y in
  // [ylo, yhi].
  double lo, hi;
  bool log_x;
  double ylo, yhi;
};

#define ONE(F, f, sl, lo, hi, logx)                                                                  \
  Function {                                                                                         \
    F, [](double x, double) { return f(x); }, [](long double x, long double) { return f##l(x); },  \
        [](double x, double) { return Sleef_##sl##d1_u10purecfma(x); },                              \
        [](__m128d x, __m128d) { return Sleef_##sl##d2_u10avx2128(x); },                             \
        [](__m256d x, __m256d) { return Sleef_##sl##d4_u10avx2(x); },                                \
        [](__m512d x, __m512d) { return Sleef_##sl##d8_u10avx512f(x); },                             \
        [](__m128d x, __m128d) { return _ZGVbN2v_##f(x); },                                          \
        [](__m256d x, __m256d) { return _ZGVdN4v_##f(x); },                                          \
        [](__m512d x, __m512d) { return _ZGVeN8v_##f(x); }, lo, hi, logx, 0, 0                      \
  }
#define TWO(F, f, lo, hi, logx, ylo, yhi)                                                                    \
  Function {                                                                                                 \
    F, [](double x, double y) { return f(x, y); }, [](long double x, long double y) { return f##l(x, y); }, \
        [](double x, double y) { return Sleef_##f##d1_u10purecfma(x, y); },                                  \
        [](__m128d x, __m128d y) { return Sleef_##f##d2_u10avx2128(x, y); },                                 \
        [](__m256d x, __m256d y) { return Sleef_##f##d4_u10avx2(x, y); },                                    \
        [](__m512d x, __m512d y) { return Sleef_##f##d8_u10avx512f(x, y); },                                 \
        [](__m128d x, __m128d y) { return _ZGVbN2vv_##f(x, y); },                                            \
        [](__m256d x, __m256d y) { return _ZGVdN4vv_##f(x, y); },                                            \
        [](__m512d x, __m512d y) { return _ZGVeN8vv_##f(x, y); }, lo, hi, logx, ylo, yhi                     \
  }

// SIN and COS over the thesis's angles and far beyond (argument reduction);
// EXP over the whole finite range; ALOG over the normal doubles.
const Function kFunctions[] = {
    ONE("SIN", sin, sin, -1e4, 1e4, false),       ONE("COS", cos, cos, -1e4, 1e4, false),
    ONE("EXP", exp, exp, -700, 700, false),       ONE("ALOG", log, log, 1e-300, 1e300, true),
    ONE("ALOG10", log10, log10, 1e-300, 1e300, true), ONE("ATAN", atan, atan, 1e-6, 1e6, true),
    ONE("TANH", tanh, tanh, -20, 20, false),      TWO("ATAN2", atan2, -10, 10, false, -10, 10),
    TWO("**", pow, 1e-3, 1e3, true, -30, 30),
};
#undef ONE
#undef TWO

constexpr int kValues = 1 << 20;  // values per function in the accuracy table (a multiple of 8)

struct Arguments {
  std::vector<double> x, y;
};

Arguments Draw(const Function& f, int n) {
  std::mt19937_64 random(20261224);
  std::uniform_real_distribution<double> ux(f.log_x ? std::log(f.lo) : f.lo, f.log_x ? std::log(f.hi) : f.hi);
  std::uniform_real_distribution<double> uy(f.ylo, f.yhi);
  Arguments a{std::vector<double>(static_cast<std::size_t>(n)), std::vector<double>(static_cast<std::size_t>(n))};
  for (int i = 0; i < n; ++i) {
    const double x = ux(random);
    a.x[i] = f.log_x ? std::exp(x) : x;
    a.y[i] = uy(random);
  }
  return a;
}

// |got - exact| in units of the double ulp at the exact value.
double UlpError(double got, long double exact) {
  if (std::isnan(got) && std::isnan(static_cast<double>(exact))) return 0;
  const double e = static_cast<double>(exact);
  if (!std::isfinite(e)) return got == e ? 0 : INFINITY;
  const double magnitude = std::fabs(e);
  const double ulp = magnitude < 0x1p-1022 ? 0x1p-1074 : std::nextafter(magnitude, INFINITY) - magnitude;
  return static_cast<double>(std::fabs(static_cast<long double>(got) - exact) / ulp);
}

// Every value of `x`, `y` through a vector function of width W.
template <typename V, int W>
std::vector<double> Vectorwise(V (*fn)(V, V), const Arguments& a) {
  std::vector<double> out(a.x.size());
  for (std::size_t i = 0; i < a.x.size(); i += W) {
    V x, y;
    std::memcpy(&x, &a.x[i], sizeof x);
    std::memcpy(&y, &a.y[i], sizeof y);
    V r = fn(x, y);
    std::memcpy(&out[i], &r, sizeof r);
  }
  return out;
}

// Lane 0 of SLEEF's W=4 function when the other three lanes hold `other`,
// against the one-value function: how many of `a` differ. SIN and COS
// choose their argument reduction for the whole vector (vector_math.h),
// which shows when lane 0 is small and another lane is not: their lane 0
// takes the arguments divided by 1,000 (within [-10, 10]).
long DifferWithOtherLanes(const Function& f, const Arguments& a) {
  const double others[] = {0.0, 20.0, 1e15, INFINITY, NAN};
  const std::string_view name = f.name;
  const double scale = name == "SIN" || name == "COS" ? 1e-3 : 1.0;
  long n = 0;
  for (double other : others) {
    for (std::size_t i = 0; i < a.x.size(); i += 16) {
      const double x0 = a.x[i] * scale;
      const __m256d x = _mm256_set_pd(other, other, other, x0);
      const __m256d y = _mm256_set_pd(other, other, other, a.y[i]);
      const double lane0 = _mm256_cvtsd_f64(f.sleef4(x, y));
      const double alone = f.sleef1(x0, a.y[i]);
      n += std::memcmp(&lane0, &alone, sizeof lane0) != 0;
    }
  }
  return n;
}

long Differ(const std::vector<double>& a, const std::vector<double>& b) {
  long n = 0;
  for (std::size_t i = 0; i < a.size(); ++i) n += std::memcmp(&a[i], &b[i], sizeof(double)) != 0;
  return n;
}

double MaxUlps(const std::vector<double>& got, const std::vector<long double>& exact) {
  double m = 0;
  for (std::size_t i = 0; i < got.size(); ++i) m = std::max(m, UlpError(got[i], exact[i]));
  return m;
}

void PrintAccuracy() {
  std::printf("| function | range of x | glibc max ulp | SLEEF u10 max ulp | libmvec max ulp (W=4) |"
              " SLEEF W=1,2,8 vs W=4: values differing | libmvec W=2,8 vs W=4: values differing |"
              " SLEEF vs glibc: values differing | SLEEF W=4 lane 0 vs W=1, other lanes 0, 20, 1e15, inf, NaN:"
              " values differing (of %d) |\n",
              5 * kValues / 16);
  std::printf("| --- | --- | --- | --- | --- | --- | --- | --- | --- |\n");
  for (const Function& f : kFunctions) {
    const Arguments a = Draw(f, kValues);
    std::vector<long double> exact(a.x.size());
    std::vector<double> glibc(a.x.size()), sleef1(a.x.size());
    for (std::size_t i = 0; i < a.x.size(); ++i) {
      exact[i] = f.exact(a.x[i], a.y[i]);
      glibc[i] = f.glibc(a.x[i], a.y[i]);
      sleef1[i] = f.sleef1(a.x[i], a.y[i]);
    }
    const std::vector<double> sleef2 = Vectorwise<__m128d, 2>(f.sleef2, a);
    const std::vector<double> sleef4 = Vectorwise<__m256d, 4>(f.sleef4, a);
    const std::vector<double> sleef8 = Vectorwise<__m512d, 8>(f.sleef8, a);
    const std::vector<double> mvec2 = Vectorwise<__m128d, 2>(f.mvec2, a);
    const std::vector<double> mvec4 = Vectorwise<__m256d, 4>(f.mvec4, a);
    const std::vector<double> mvec8 = Vectorwise<__m512d, 8>(f.mvec8, a);
    std::printf("| %s | [%g, %g]%s | %.3f | %.3f | %.3f | %ld, %ld, %ld | %ld, %ld | %ld of %d | %ld |\n", f.name, f.lo,
                f.hi, f.log_x ? " log-uniform" : "", MaxUlps(glibc, exact), MaxUlps(sleef4, exact),
                MaxUlps(mvec4, exact), Differ(sleef1, sleef4), Differ(sleef2, sleef4), Differ(sleef8, sleef4),
                Differ(mvec2, mvec4), Differ(mvec8, mvec4), Differ(sleef4, glibc), kValues,
                DifferWithOtherLanes(f, a));
  }
  std::printf("\n");
}

constexpr int kBatch = 1024;  // values per benchmark iteration

void Glibc(benchmark::State& state, const Function* f) {
  const Arguments a = Draw(*f, kBatch);
  std::vector<double> out(kBatch);
  for (auto _ : state) {
    for (int i = 0; i < kBatch; ++i) out[i] = f->glibc(a.x[i], a.y[i]);
    benchmark::DoNotOptimize(out.data());
    benchmark::ClobberMemory();
  }
  state.SetItemsProcessed(state.iterations() * kBatch);
}

template <typename V, int W>
void Vector(benchmark::State& state, V (*fn)(V, V), const Function* f) {
  const Arguments a = Draw(*f, kBatch);
  std::vector<double> out(kBatch);
  for (auto _ : state) {
    for (int i = 0; i < kBatch; i += W) {
      V x, y;
      std::memcpy(&x, &a.x[i], sizeof x);
      std::memcpy(&y, &a.y[i], sizeof y);
      V r = fn(x, y);
      std::memcpy(&out[i], &r, sizeof r);
    }
    benchmark::DoNotOptimize(out.data());
    benchmark::ClobberMemory();
  }
  state.SetItemsProcessed(state.iterations() * kBatch);
}

void Register() {
  for (const Function& f : kFunctions) {
    const std::string n = f.name;
    benchmark::RegisterBenchmark((n + "/glibc").c_str(), Glibc, &f);
    benchmark::RegisterBenchmark((n + "/sleef_avx2_W4").c_str(), Vector<__m256d, 4>, f.sleef4, &f);
    benchmark::RegisterBenchmark((n + "/sleef_avx512f_W8").c_str(), Vector<__m512d, 8>, f.sleef8, &f);
    benchmark::RegisterBenchmark((n + "/libmvec_avx2_W4").c_str(), Vector<__m256d, 4>, f.mvec4, &f);
    benchmark::RegisterBenchmark((n + "/libmvec_avx512_W8").c_str(), Vector<__m512d, 8>, f.mvec8, &f);
  }
}

}  // namespace

int main(int argc, char** argv) {
  __builtin_cpu_init();
  if (!__builtin_cpu_supports("avx512f") || !__builtin_cpu_supports("fma")) {
    std::fprintf(stderr, "vector_math_bench: needs a CPU with AVX-512F and FMA\n");
    return 77;
  }
  benchmark::Initialize(&argc, argv);
  if (benchmark::ReportUnrecognizedArguments(argc, argv)) return 1;
  PrintAccuracy();
  Register();
  benchmark::RunSpecifiedBenchmarks();
  benchmark::Shutdown();
  return 0;
}
