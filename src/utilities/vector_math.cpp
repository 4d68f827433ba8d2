#include "utilities/vector_math.h"

#include <algorithm>
#include <cmath>

#ifdef MESHQ_HAVE_LIBMVEC
#include <immintrin.h>

// libmvec's entry points, named by the x86-64 vector function ABI: _ZGV, b = SSE2 / d = AVX2, N =
// unmasked, lane count, one v per vector argument.
extern "C" {
__m128d _ZGVbN2vv_atan2(__m128d y, __m128d x);
__m128d _ZGVbN2v_atan(__m128d x);
__m128d _ZGVbN2v_sin(__m128d x);
__m128d _ZGVbN2v_cos(__m128d x);
__m256d _ZGVdN4vv_atan2(__m256d y, __m256d x);
__m256d _ZGVdN4v_atan(__m256d x);
__m256d _ZGVdN4v_sin(__m256d x);
__m256d _ZGVdN4v_cos(__m256d x);
}
#endif

namespace geometrycentral {

namespace {

// Each routine maps kIn input arrays to kOut output arrays over [0, n), n a multiple of the lane
// count, with the SSE2 and the AVX2 variant (both run on any x86-64 that has the instructions).
// kPad is the input a padded lane gets: a value of no consequence.

#ifdef MESHQ_HAVE_LIBMVEC
#define MESHQ_AVX2 __attribute__((target("avx2")))

struct Atan2 {
  static constexpr int kIn = 2, kOut = 1;
  static constexpr double kPad[kIn] = {0., 1.};
  static void sse2(const double* const* in, double* const* out, size_t n) {
    for (size_t i = 0; i < n; i += 2)
      _mm_storeu_pd(out[0] + i, _ZGVbN2vv_atan2(_mm_loadu_pd(in[0] + i), _mm_loadu_pd(in[1] + i)));
  }
  MESHQ_AVX2 static void avx2(const double* const* in, double* const* out, size_t n) {
    for (size_t i = 0; i < n; i += 4)
      _mm256_storeu_pd(out[0] + i, _ZGVdN4vv_atan2(_mm256_loadu_pd(in[0] + i), _mm256_loadu_pd(in[1] + i)));
  }
};

struct Atan {
  static constexpr int kIn = 1, kOut = 1;
  static constexpr double kPad[kIn] = {0.};
  static void sse2(const double* const* in, double* const* out, size_t n) {
    for (size_t i = 0; i < n; i += 2) _mm_storeu_pd(out[0] + i, _ZGVbN2v_atan(_mm_loadu_pd(in[0] + i)));
  }
  MESHQ_AVX2 static void avx2(const double* const* in, double* const* out, size_t n) {
    for (size_t i = 0; i < n; i += 4) _mm256_storeu_pd(out[0] + i, _ZGVdN4v_atan(_mm256_loadu_pd(in[0] + i)));
  }
};

struct SinCos {
  static constexpr int kIn = 1, kOut = 2;
  static constexpr double kPad[kIn] = {0.};
  static void sse2(const double* const* in, double* const* out, size_t n) {
    for (size_t i = 0; i < n; i += 2) {
      const __m128d a = _mm_loadu_pd(in[0] + i);
      const __m128d s = _ZGVbN2v_sin(a), c = _ZGVbN2v_cos(a);
      _mm_storeu_pd(out[0] + i, s);
      _mm_storeu_pd(out[1] + i, c);
    }
  }
  MESHQ_AVX2 static void avx2(const double* const* in, double* const* out, size_t n) {
    for (size_t i = 0; i < n; i += 4) {
      const __m256d a = _mm256_loadu_pd(in[0] + i);
      const __m256d s = _ZGVdN4v_sin(a), c = _ZGVdN4v_cos(a);
      _mm256_storeu_pd(out[0] + i, s);
      _mm256_storeu_pd(out[1] + i, c);
    }
  }
};

bool haveAvx2() {
  static const bool avx2 = [] {
    __builtin_cpu_init();
    return __builtin_cpu_supports("avx2") != 0;
  }();
  return avx2;
}

template <typename R>
void runFull(const double* const* in, double* const* out, size_t n) {
  if (haveAvx2()) {
    R::avx2(in, out, n);
  } else {
    R::sse2(in, out, n);
  }
}

// The whole vectors in place, then the tail through a padded vector.
template <typename R>
void apply(const double* const (&in)[R::kIn], double* const (&out)[R::kOut], size_t n) {
  const size_t lanes = haveAvx2() ? 4 : 2;
  const size_t full = n - n % lanes;
  runFull<R>(in, out, full);
  if (full == n) return;
  double padIn[R::kIn][4], padOut[R::kOut][4];
  const double* padInPtr[R::kIn];
  double* padOutPtr[R::kOut];
  for (int k = 0; k < R::kIn; k++) {
    for (size_t j = 0; j < 4; j++) padIn[k][j] = full + j < n ? in[k][full + j] : R::kPad[k];
    padInPtr[k] = padIn[k];
  }
  for (int k = 0; k < R::kOut; k++) padOutPtr[k] = padOut[k];
  runFull<R>(padInPtr, padOutPtr, lanes);
  for (int k = 0; k < R::kOut; k++) std::copy(padOut[k], padOut[k] + (n - full), out[k] + full);
}
#undef MESHQ_AVX2

#else // no libmvec: the scalar functions

struct Atan2 {
  static constexpr int kIn = 2, kOut = 1;
  static void at(const double* const* in, double* const* out, size_t i) { out[0][i] = std::atan2(in[0][i], in[1][i]); }
};
struct Atan {
  static constexpr int kIn = 1, kOut = 1;
  static void at(const double* const* in, double* const* out, size_t i) { out[0][i] = std::atan(in[0][i]); }
};
struct SinCos {
  static constexpr int kIn = 1, kOut = 2;
  static void at(const double* const* in, double* const* out, size_t i) {
    const double a = in[0][i];
    out[0][i] = std::sin(a);
    out[1][i] = std::cos(a);
  }
};

template <typename R>
void apply(const double* const (&in)[R::kIn], double* const (&out)[R::kOut], size_t n) {
  for (size_t i = 0; i < n; i++) R::at(in, out, i);
}

#endif

} // namespace

void atan2Array(const double* y, const double* x, double* out, size_t n) { apply<Atan2>({y, x}, {out}, n); }

double atan2One(double y, double x) {
  double out;
  atan2Array(&y, &x, &out, 1);
  return out;
}

void atanArray(const double* x, double* out, size_t n) { apply<Atan>({x}, {out}, n); }

double atanOne(double x) {
  double out;
  atanArray(&x, &out, 1);
  return out;
}

void sinCosArray(const double* a, double* sines, double* cosines, size_t n) { apply<SinCos>({a}, {sines, cosines}, n); }

void sinCosOne(double a, double& sine, double& cosine) { sinCosArray(&a, &sine, &cosine, 1); }

} // namespace geometrycentral
