#pragma once
// Shared helpers of the schlickbrdf core: constants, the selects every lobe uses, and the two
// lobe-cosine parametrizations. The function qualifier SBRDF_FUNC and the NaN/infinity guard
// mode SBRDF_BIT_GUARDS are configured in config.hpp.
// GLSL twin: shaders/schlickbrdf/common.glsl
//
// The guards (saturate, nonnegative, lobe_specularity, clamp_specularity, floor_denominator,
// acos_poly's clamp, half_cosine, above_horizon) read NaN and infinity through IEEE comparisons;
// under -ffast-math they test the bit pattern instead (detail::greater_than, detail::guarded_nan,
// detail/float_bits.hpp), because a finite-math compiler may fold or reorder those comparisons.

#include <cmath>
#include <limits>
#include <type_traits>

#include "config.hpp"
#include "detail/float_bits.hpp"

#include "detail/fp_push.hpp"

namespace schlickbrdf {

namespace detail {
// std::numeric_limits values as constants. A CUDA or HIP device function may read a constexpr
// variable but not call a constexpr host function like numeric_limits<T>::max() (nvcc warns and
// wants --expt-relaxed-constexpr), so the core reads these instead (tests/cuda).
template <class T>
inline constexpr T max_v = std::numeric_limits<T>::max();  // largest finite value
template <class T>
inline constexpr T min_v = std::numeric_limits<T>::min();  // smallest normal value
template <class T>
inline constexpr T epsilon_v = std::numeric_limits<T>::epsilon();
template <class T>
inline constexpr T infinity_v = std::numeric_limits<T>::infinity();
template <class T>
inline constexpr T quiet_nan_v = std::numeric_limits<T>::quiet_NaN();
}  // namespace detail

// pi to 21 significant digits; T(...) rounds decimal -> double -> T exactly as glslang does
// for a GLSL literal, so both twins see the same constant (no f-suffixed literals here).
template <class T>
inline constexpr T pi_v = T(3.14159265358979323846);

// The scalar types the core accepts: the floating-point types, plus test types that
// specialize this trait (the GLSL parity suite instantiates the core on an interval type that
// models the Vulkan precision rules).
template <class T>
struct is_scalar : std::is_floating_point<T> {};

// True when T evaluates like the GLSL float twin (so it takes the float-only code paths, e.g.
// acos_poly instead of std::acos). Test types that model a GPU float specialize it.
template <class T>
struct is_float_twin : std::is_same<T, float> {};

template <class T>
SBRDF_FUNC void check_floating() {
  static_assert(is_scalar<T>::value, "schlickbrdf: T must be a floating-point type");
}

// Clamp to [0, 1] written as selects (not std::fmax/std::fmin): compilers turn these into
// blend instructions, so loops over the lobes vectorize. The lower select comes first so that
// NaN (every comparison false) maps to 0, i.e. "below the horizon", never to the lobe peak.
template <class T>
SBRDF_FUNC T saturate(T x) {
  check_floating<T>();
  T y = detail::greater_than(x, T(0)) ? x : T(0);
  return y < T(1) ? y : T(1);
}

// max(x, 0) as a select; NaN maps to 0. Used for the specularity n inside evaluation, so a
// negative or NaN n behaves like n = 0 (documented per lobe) instead of producing NaN.
template <class T>
SBRDF_FUNC T nonnegative(T x) {
  check_floating<T>();
  return detail::greater_than(x, T(0)) ? x : T(0);
}

// The specularity as a lobe uses it: max(n, 0) capped at the largest finite value, as selects.
// NaN and n < 0 behave like n = 0; n = +infinity behaves like the largest finite n, so the lobe
// tends to its n -> infinity limit (a peak of lobe(1, n) at u = 1, 0 elsewhere) instead of
// forming infinity * 0 = NaN at u = 1 (the fuzzer found lobe(1, inf) = NaN for the Gaussian and
// 1.7e38 instead of 1.024 for the modified Schlick lobe).
template <class T>
SBRDF_FUNC T lobe_specularity(T n) {
  check_floating<T>();
  const T max = detail::max_v<T>;
  T m = detail::greater_than(n, T(0)) ? n : T(0);
  if constexpr (detail::bit_guards && detail::ieee_binary32_or_64<T>) {
    // Under the guards m is in [0, inf] here, and non-negative floats order like their bit
    // patterns: an integer min with max's bits maps inf to max as a value, not a select. GCC 12
    // distributed the select `guarded_inf(m) ? max : m` into the lobe's arithmetic and then could
    // not vectorize the half-vector models' batch loops (a select on a loop-invariant condition;
    // docs/performance.md).
    using U = decltype(detail::ieee_infinity_bits<T>());
    const U b = detail::bits_of<U>(m), bmax = detail::bits_of<U>(max);
    return detail::bits_of<T>(b < bmax ? b : bmax);
  } else {
    m = m < max ? m : max;
    return detail::guarded_inf(m) ? max : m;
  }
}

// Domain of the specularity n in which every normalization is accurate and finite in float
// and double. The closed forms are stated and tested on [1e-3, 1e8]; the wider domain keeps
// their intermediate powers finite in float (x^3 with x = w / (C - n), b^2 with b ~ n).
// Validation (validate.hpp) rejects n outside it; evaluation clamps into it.
template <class T>
inline constexpr T specularity_min = T(1e-6);
template <class T>
inline constexpr T specularity_max = T(1e10);

namespace detail {
// x clamped into [lo, hi] with selects; NaN maps to lo (through greater_than, so also under
// -ffast-math): the clamp of every parameter range (clamp_specularity, ggx_clamp_alpha).
template <class T>
SBRDF_FUNC T clamp_to(T x, T lo, T hi) {
  T m = greater_than(x, lo) ? x : lo;
  return m < hi ? m : hi;
}
}  // namespace detail

// Clamps n into [specularity_min, specularity_max] with selects; NaN maps to the minimum.
template <class T>
SBRDF_FUNC T clamp_specularity(T n) {
  check_floating<T>();
  return detail::clamp_to(n, specularity_min<T>, specularity_max<T>);
}

// 1/sqrt(2): the lower end of u = N.H at normal incidence (theta_v = pi/2 gives H at pi/4).
template <class T>
inline constexpr T inv_sqrt2_v = T(0.707106781186547524401);

// Floors a positive denominator at the smallest normal number: lobes divide by it, and the
// floor keeps every quotient of a numerator in [0, 2] finite (2 / FLT_MIN = 1.7e38 < FLT_MAX)
// where the true value would overflow (n -> 0 with u -> 0). Values above the floor are untouched.
template <class T>
SBRDF_FUNC T floor_denominator(T x) {
  check_floating<T>();
  T lo = detail::min_v<T>;
  return detail::greater_than(x, lo) ? x : lo;
}

// Inverse cosine on [-1, 1] from + - * / sqrt only, Abramowitz & Stegun 1964, "Handbook of
// Mathematical Functions", eq. 4.4.46: acos(x) = sqrt(1-x) * (a0 + a1 x + ... + a7 x^7) on
// [0, 1], |error| <= 2.2e-8 absolute (A&S quote 2e-8;
// 2.18e-8 measured at x = 0 with these 10-digit coefficients; 1.5e-8 relative near x = 1), and acos(-x) = pi - acos(x).
// Why: lavapipe's GLSL acos is off by 1.56e-4 (docs/gpu-precision.md), so the float twins both use this;
// double and wider use std::acos, which is the accuracy reference. Input is clamped to [-1, 1].
template <class T>
SBRDF_FUNC T acos_poly(T x) {
  check_floating<T>();
  T xc = x < T(1) ? x : T(1);
  xc = detail::guarded_nan(x) ? T(1) : xc;
  xc = xc > T(-1) ? xc : T(-1);
  T ax = xc < T(0) ? -xc : xc;
  T p = T(-0.0012624911);
  p = p * ax + T(0.0066700901);
  p = p * ax + T(-0.0170881256);
  p = p * ax + T(0.0308918810);
  p = p * ax + T(-0.0501743046);
  p = p * ax + T(0.0889789874);
  p = p * ax + T(-0.2145988016);
  p = p * ax + T(1.5707963050);
  T r = std::sqrt(T(1) - ax) * p;
  return xc < T(0) ? pi_v<T> - r : r;
}

// The inverse cosine the core uses for type T: acos_poly for float (the GLSL twin's precision),
// std::acos for double and long double (the reference).
template <class T>
SBRDF_FUNC T lobe_acos(T x) {
  check_floating<T>();
  if constexpr (is_float_twin<T>::value) {
    return acos_poly(x);
  } else {
    T xc = x < T(1) ? x : T(1);
    xc = detail::guarded_nan(x) ? T(1) : xc;
    xc = xc > T(-1) ? xc : T(-1);
    return std::acos(xc);
  }
}

// Lobe cosine of the reflection parametrization: u = R.V with R = 2(N.L)N - L the mirror of L
// about N; expanded, R.V = 2 (N.L)(N.V) - L.V, so it needs only the three cosines.
// Phong 1975 and the paper use this one.
template <class T>
SBRDF_FUNC T reflect_cosine(T NoL, T NoV, T LoV) {
  check_floating<T>();
  // 2 * (NoL * NoV), not (2 * NoL) * NoV: the product first keeps the expression symmetric in
  // L and V even where 2 * NoL overflows (the fuzzer found NoL = 3e38, NoV = 1e-45); for other
  // inputs both orders are bitwise equal, since scaling by 2 is exact.
  return T(2) * (NoL * NoV) - LoV;
}

// Lobe cosine of the half-vector parametrization: u = N.H with H = (L+V)/|L+V|;
// |L+V| = sqrt(2 + 2 L.V) for unit L and V. Blinn 1977 uses this one.
// The squared length is floored at the smallest normal number: L = -V gives |L+V| = 0, and then
// N.L + N.V = 0 too, so the floor turns 0/0 into 0 instead of NaN. The floor is written
// `len2 < min ? min : len2`, not floor_denominator, so that a NaN L.V stays NaN and the lobe
// reads it as 0 like every other NaN cosine (floor_denominator maps NaN to the floor, which made
// u huge and the half models return their peak for L.V = NaN; found by the edge experiments).
// half_cosine is written as its two halves, half_length2 and half_cosine_given, so that the batch
// API can take the square roots of a whole chunk between them (batch.hpp); the composition is the
// same operations, so the same bits.
namespace detail {
template <class T>
SBRDF_FUNC T half_length2(T LoV) {
  check_floating<T>();
  const T lo = min_v<T>;
  T len2 = T(2) + T(2) * LoV;
  return len2 < lo ? lo : len2;
}

// u = N.H from N.L, N.V, L.V and len = sqrt(half_length2(L.V)).
template <class T>
SBRDF_FUNC T half_cosine_given(T NoL, T NoV, T LoV, T len) {
  check_floating<T>();
  T u = (NoL + NoV) / len;
  // Under the bit guards (-ffast-math) NaN is mapped to 0 explicitly: there GCC 12 rewrites the
  // floor's test 2 + 2 LoV < min into LoV < (min - 2) / 2 = -1, which skips the floor at L = -V
  // (0/0 = NaN), and its unordered compare takes the floor for NaN LoV (u huge, the peak).
  u = detail::guarded_nan(LoV) ? T(0) : u;
  return detail::guarded_nan(u) ? T(0) : u;
}
}  // namespace detail

template <class T>
SBRDF_FUNC T half_cosine(T NoL, T NoV, T LoV) {
  return detail::half_cosine_given(NoL, NoV, LoV, std::sqrt(detail::half_length2(LoV)));
}

// True when both directions are strictly above the horizon; a BRDF is 0 otherwise.
template <class T>
SBRDF_FUNC bool above_horizon(T NoL, T NoV) {
  check_floating<T>();
  return detail::greater_than(NoL, T(0)) && detail::greater_than(NoV, T(0));
}

namespace detail {
// a * b above the horizon, 0 below: the last step of every BRDF (<model>_brdf: coef * lobe,
// ggx_brdf: D * V), and of the batch API's chunked loops, which compute the factors first
// (batch.hpp).
template <class T>
SBRDF_FUNC T product_above_horizon(T NoL, T NoV, T a, T b) {
  T f = a * b;
  return above_horizon(NoL, NoV) ? f : T(0);
}
}  // namespace detail

}  // namespace schlickbrdf

#include "detail/fp_pop.hpp"
