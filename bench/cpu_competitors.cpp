// Competitors a renderer engineer would pick instead of the pow-based lobes the library ships:
// Phong and Blinn-Phong with the vector pow of a SIMD math library (SLEEF 3.5, Debian's
// libsleef-dev), named phong_simd_pow and blinn_phong_simd_pow. Each computes what the library's
// phong / blinn_phong BRDF computes (lobe cosine, saturate, pow with the clamped specularity,
// the horizon test), a vector of lanes at a time: GCC's vector extensions for the arithmetic and
// the selects, SLEEF for pow (Sleef_pow*_u10: at most 1.0 ulp of error) and, for the half-vector
// cosine, sqrt (Sleef_sqrt*_u05), at the widest vector width the build targets (AVX-512, else
// AVX2; without either, or without SLEEF, the rows are absent). Why SLEEF rather than xsimd 8.1:
// its functions state their error bound (u10 = 1.0 ulp) and its library picks the instruction set
// at run time, which is how a renderer that ships one binary would use it; xsimd's pow states
// none.
//
// Before it is timed, every case checks its output against the library's BRDF on the first chunk
// of inputs (competitor_tolerance below) and reports an error instead of a time if they differ:
// a fast wrong answer is not a competitor.
#include <algorithm>
#include <cmath>
#include <cstddef>
#include <limits>
#include <string>
#include <vector>

#if defined(SBRDF_BENCH_SLEEF) && (defined(__AVX512F__) || defined(__AVX2__))
#include <immintrin.h>
#include <sleef.h>
#define SBRDF_BENCH_COMPETITORS 1
#endif

#include "bench_models.hpp"
#include "cpu_cases.hpp"
#include "cpu_kernels.hpp"
#include "inputs.hpp"
#include "registry.hpp"

namespace schlickbrdf::bench {
namespace {

#ifdef SBRDF_BENCH_COMPETITORS

// One SIMD width of T: the vector type, its lane count and SLEEF's functions for it.
template <class T>
struct simd;
#if defined(__AVX512F__)
template <>
struct simd<float> {
  using v = __m512;
  static constexpr std::size_t lanes = 16;
  static v load(const float* p) { return _mm512_loadu_ps(p); }
  static void store(float* p, v x) { _mm512_storeu_ps(p, x); }
  static v pow(v a, v b) { return Sleef_powf16_u10(a, b); }
  static v sqrt(v a) { return Sleef_sqrtf16_u05(a); }
};
template <>
struct simd<double> {
  using v = __m512d;
  static constexpr std::size_t lanes = 8;
  static v load(const double* p) { return _mm512_loadu_pd(p); }
  static void store(double* p, v x) { _mm512_storeu_pd(p, x); }
  static v pow(v a, v b) { return Sleef_powd8_u10(a, b); }
  static v sqrt(v a) { return Sleef_sqrtd8_u05(a); }
};
#else
template <>
struct simd<float> {
  using v = __m256;
  static constexpr std::size_t lanes = 8;
  static v load(const float* p) { return _mm256_loadu_ps(p); }
  static void store(float* p, v x) { _mm256_storeu_ps(p, x); }
  static v pow(v a, v b) { return Sleef_powf8_u10(a, b); }
  static v sqrt(v a) { return Sleef_sqrtf8_u05(a); }
};
template <>
struct simd<double> {
  using v = __m256d;
  static constexpr std::size_t lanes = 4;
  static v load(const double* p) { return _mm256_loadu_pd(p); }
  static void store(double* p, v x) { _mm256_storeu_pd(p, x); }
  static v pow(v a, v b) { return Sleef_powd4_u10(a, b); }
  static v sqrt(v a) { return Sleef_sqrtd4_u05(a); }
};
#endif

template <class T>
typename simd<T>::v splat(T x) {
  typename simd<T>::v r = {};
  return r + x;  // GCC's vector extensions: a scalar operand is broadcast
}

// The competitor of model ID (a cosine-power model): the library's formula, lanes at a time; the
// tail (count not a multiple of the lanes) goes through the library itself.
template <int ID, class T>
void simd_pow_brdf(const T* __restrict NoL, const T* __restrict NoV, const T* __restrict LoV, material<T> m,
                   T* __restrict out, std::size_t count) {
  using S = simd<T>;
  using V = typename S::v;
  constexpr bool half = info(static_cast<model>(ID)).param == parametrization::half;
  const V zero = splat(T(0)), one = splat(T(1)), two = splat(T(2));
  const V tiny = splat(std::numeric_limits<T>::min());  // half_cosine's floor of |L + V|^2
  const V n = splat(lobe_specularity(m.shape)), coef = splat(m.coef);
  std::size_t i = 0;
  for (; i + S::lanes <= count; i += S::lanes) {
    const V nl = S::load(NoL + i), nv = S::load(NoV + i), lv = S::load(LoV + i);
    V u;
    if constexpr (half) {
      const V len2 = two + two * lv;
      u = (nl + nv) / S::sqrt(len2 < tiny ? tiny : len2);
    } else {
      u = two * (nl * nv) - lv;
    }
    const V uc = u > zero ? (u < one ? u : one) : zero;  // saturate; NaN reads as 0
    const V f = coef * S::pow(uc, n);
    S::store(out + i, ((nl > zero) & (nv > zero) & (uc > zero)) ? f : zero);
  }
  for (; i < count; ++i) out[i] = bench_model<ID>::brdf(NoL[i], NoV[i], LoV[i], m);
}

// Largest allowed relative difference from the library's BRDF: pow's 1 ulp on each side, and at
// most 1 ulp of u (the sqrt of the half-vector cosine) turned into n ulp by the power.
template <class T>
T competitor_tolerance(T n) {
  return T(4) * (T(1) + n) * std::numeric_limits<T>::epsilon();
}

// "" when the competitor's first chunk matches the library's BRDF, else what differs.
template <int ID, class T>
std::string check_competitor(const input_set<T>& in, const material<T>& m) {
  std::vector<T> got(chunk_size), want(chunk_size);
  simd_pow_brdf<ID>(in.NoL.data(), in.NoV.data(), in.LoV.data(), m, got.data(), chunk_size);
  api_brdf_cos<ID>(in.NoL.data(), in.NoV.data(), in.LoV.data(), m, want.data(), chunk_size);
  const T peak = *std::max_element(want.begin(), want.end());
  const T tol = competitor_tolerance(m.shape);
  for (std::size_t i = 0; i < chunk_size; ++i) {
    const T err = std::fabs(got[i] - want[i]) / std::max(std::fabs(want[i]), peak * T(1e-6));
    if (!(err <= tol))
      return "differs from the library's BRDF at input " + std::to_string(i) + ": " + std::to_string(double(got[i])) +
             " vs " + std::to_string(double(want[i])) + " (relative " + std::to_string(double(err)) + ", allowed " +
             std::to_string(double(tol)) + ")";
  }
  return "";
}

template <int ID, class T>
void register_competitor(const std::string& name) {
  case_info c = cpu_case("competitors", "brdf_batch", type_name<T>(), ID);
  c.model = name;
  add_case(c, [](benchmark::State& st) {
    const material<T> m = bench_material<ID, T>();
    const std::string wrong = check_competitor<ID, T>(inputs<T>(), m);
    if (!wrong.empty()) {
      st.SkipWithError(wrong.c_str());
      return;
    }
    bm_cos<ID, T>(st, simd_pow_brdf<ID, T>);
  });
}

// Every model whose lobe is the cosine power (phong, blinn_phong), as <name>_simd_pow.
template <class T>
void register_type() {
  for_each_model([](auto tag) {
    constexpr model M = decltype(tag)::value;
    if constexpr (info(M).lobe == lobe_kind::cosine_power) register_competitor<static_cast<int>(M), T>(simd_pow_name(info(M)));
  });
}

#endif  // SBRDF_BENCH_COMPETITORS

}  // namespace

bool competitors_available() {
#ifdef SBRDF_BENCH_COMPETITORS
  return true;
#else
  return false;
#endif
}

void register_competitors() {
#ifdef SBRDF_BENCH_COMPETITORS
  register_type<float>();
  register_type<double>();
#endif
}

}  // namespace schlickbrdf::bench
