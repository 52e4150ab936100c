#pragma once
// packed_sqrt(x, count): x[i] = sqrt(x[i]) for a chunk of values with the processor's packed
// square root, for the batch API's half-vector loops (batch.hpp).
//
// Why it exists: under -fmath-errno (the default of GCC and Clang) std::sqrt must set errno for a
// negative argument, so the compiler keeps a branch to libm's sqrt in every loop that calls it
// and will not vectorize that loop (GCC 12: "not vectorized: control flow in loop"), even where
// the argument is provably positive: a select-guarded argument, std::fmax or an optimize
// attribute on a helper do not change that (docs/performance.md). The packed instructions
// (SSE sqrtps/sqrtpd, AVX vsqrtps/vsqrtpd on ymm, AVX-512 on zmm) are IEEE square roots,
// correctly rounded like std::sqrt, so the results are the same bits; they never touch errno
// (a negative argument gives NaN, as std::sqrt's result would be).
//
// Where it is used: SBRDF_PACKED_SQRT (config.hpp) is 1 for x86 builds with SSE2 outside CUDA
// while math errno is on; there the batch API splits its half-vector loops around packed_sqrt.
// With -fno-math-errno or -ffast-math (GCC and Clang then define __NO_MATH_ERRNO__) the plain
// loop vectorizes by itself and stays one pass.

#include <cmath>
#include <cstddef>
#include <type_traits>

#include "../config.hpp"

#if SBRDF_PACKED_SQRT
#include <immintrin.h>
#endif

namespace schlickbrdf {
namespace detail {

#if SBRDF_PACKED_SQRT

#if defined(__AVX512F__)
inline constexpr __mmask16 all_lanes_16 = 0xFFFF;
inline constexpr __mmask8 all_lanes_8 = 0xFF;
#endif

inline void packed_sqrt(float* x, std::size_t count) {
  std::size_t i = 0;
#if defined(__AVX512F__)
  // The zero-masking form with every lane selected: _mm512_sqrt_ps is the same instruction, but
  // GCC 12 warns -Wmaybe-uninitialized inside it (its _mm512_undefined_ps) where it is inlined.
  for (; i + 16 <= count; i += 16)
    _mm512_storeu_ps(x + i, _mm512_maskz_sqrt_ps(all_lanes_16, _mm512_loadu_ps(x + i)));
#endif
#if defined(__AVX__)
  for (; i + 8 <= count; i += 8) _mm256_storeu_ps(x + i, _mm256_sqrt_ps(_mm256_loadu_ps(x + i)));
#endif
  for (; i + 4 <= count; i += 4) _mm_storeu_ps(x + i, _mm_sqrt_ps(_mm_loadu_ps(x + i)));
  // The last 0 to 3 values: the scalar instruction, for the same reason (no errno branch).
  for (; i < count; ++i) x[i] = _mm_cvtss_f32(_mm_sqrt_ss(_mm_set_ss(x[i])));
}

inline void packed_sqrt(double* x, std::size_t count) {
  std::size_t i = 0;
#if defined(__AVX512F__)
  for (; i + 8 <= count; i += 8) _mm512_storeu_pd(x + i, _mm512_maskz_sqrt_pd(all_lanes_8, _mm512_loadu_pd(x + i)));
#endif
#if defined(__AVX__)
  for (; i + 4 <= count; i += 4) _mm256_storeu_pd(x + i, _mm256_sqrt_pd(_mm256_loadu_pd(x + i)));
#endif
  for (; i + 2 <= count; i += 2) _mm_storeu_pd(x + i, _mm_sqrt_pd(_mm_loadu_pd(x + i)));
  for (; i < count; ++i) x[i] = _mm_cvtsd_f64(_mm_sqrt_sd(_mm_setzero_pd(), _mm_set_sd(x[i])));
}

#endif

// Every other type (long double; float and double where SBRDF_PACKED_SQRT is 0): std::sqrt.
template <class T>
inline void packed_sqrt(T* x, std::size_t count) {
  for (std::size_t i = 0; i < count; ++i) x[i] = std::sqrt(x[i]);
}

// Whether packed_sqrt<T> is the packed instruction (then the batch API splits its half-vector
// loops around it).
template <class T>
inline constexpr bool has_packed_sqrt = SBRDF_PACKED_SQRT != 0 && (std::is_same_v<T, float> || std::is_same_v<T, double>);

}  // namespace detail
}  // namespace schlickbrdf
