#pragma once
// Importance sampling of every model: draw the direction L for a given V, its solid-angle pdf and
// the weight f * (N.L) / pdf that a path tracer multiplies the incident radiance by.
// GLSL twin: shaders/schlickbrdf/sampling.glsl. Choices and measurements: docs/sampling.md.
//
// How a sample is made (V given, L drawn; every BRDF here is symmetric in L and V)
//  1. The lobe cosine u in [0, 1] is drawn from xi1 with a density p(u) (per du) close to
//     lobe(u, n): `<lobe>_sample_lobe(xi1, n)` returns u, sqrt(1 - u^2), p(u) and lobe / p.
//     With the azimuth phi = pi (2 xi2 - 1) uniform, the direction around the lobe axis has the
//     solid-angle density p(u) / (2 pi), since d(omega) = du d(phi).
//  2. reflect models (u = R.V): the axis is R = 2 (N.V) N - V, the mirror of V, because
//     R_L.V = R_V.L; L is the drawn direction itself, pdf(L) = p(u) / (2 pi).
//     half models (u = N.H): H is drawn around N and L = 2 (V.H) H - V, the mirror of V about H;
//     d(omega_L) = 4 |V.H| d(omega_H) (Walter et al. 2007, "Microfacet Models for Refraction
//     through Rough Surfaces", eq. 14), so pdf(L) = p(u) / (8 pi |V.H|).
//  3. The weight is computed from the drawn u, with lobe / p cancelled analytically:
//        reflect: coef * 2 pi * (lobe/p) * N.L,   half: coef * 8 pi * (lobe/p) * N.L * V.H.
//
// Densities p(u) (lobe(u, n) / p(u) is bounded for each; docs/sampling.md has the variances)
//  modified_schlick, lobe 2u / (c w^2), w = n (1 - u) + c u, c = 1.25:
//     n >= c: p = n c / w^2            (MATH.md section 6; CDF c u / w, u = xi n / (c (1 - xi) + xi n))
//     n <  c: p = k / w, k = (c - n) / ln(c / n)   (CDF ln(w / n) / ln(c / n))
//  schlick, lobe u / w, w = n (1 - u) + u:
//     n >  1: p = k / w, k = (1 - n) / ln(1 / n)
//     n <= 1: p = 1 (uniform in u)
//  cosine_power (phong, blinn_phong), lobe u^n: p = (n + 1) u^n, u = xi^(1/(n+1)) exactly
//     (Lafortune and Willems 1994, "Using the Modified Phong Reflectance Model for Physically Based
//     Rendering").
//  gaussian, lobe exp(-n alpha^2), u = cos(alpha): alpha is drawn from 2 n alpha exp(-n alpha^2) / K
//     on [0, pi/2], K = 1 - exp(-n pi^2 / 4), i.e. alpha^2 = -ln(1 - xi K) / n; in u that is
//     p = 2 (alpha / sin alpha) exp(-n alpha^2) / (K / n), and lobe / p = (K / n) sin(alpha) / (2 alpha)
//     lies in [(K/n) / pi, (K/n) / 2].
//
// Edges and guarantees
//  - N and V are unit vectors pointing away from the surface (unnormalized input gives finite but
//    meaningless results, as for brdf()). xi1, xi2 are in [0, 1); values outside are clamped into
//    [0, 1] and NaN is read as 0.
//  - n is clamped into [specularity_min, specularity_max] = [1e-6, 1e10] like the normalizations;
//    there pdf and weight agree with brdf() (docs/sampling.md); below 1e-6 the rational lobes are
//    not normalizable (n = 0 gives lobe ~ 1/u).
//  - A sample is valid when N.L > 0, N.V > 0, u >= sampling_min_cosine (and V.H > 0 for half
//    models) and p(u) > 0. An invalid sample (typically L below the horizon: the lobe cone around R
//    crosses it, or the mirror about H does) has weight exactly 0 and valid == false; its L and pdf
//    are still the drawn direction and its density. The pdf integrates to 1 over the whole sphere,
//    the part below the horizon included, so that an estimator that counts invalid samples as 0 is
//    unbiased, except for the band u < sampling_min_cosine (next point).
//  - u below sampling_min_cosine = sqrt(eps) (2^-12 in float, 2^-26 in double) is invalid: L's
//    cosines carry an absolute rounding of a few eps, so from L such a u is known only to a relative
//    few eps / u, and a density that vanishes at u = 0 (u^n; the rational draws near n = c) read
//    back at the recomputed u differs from the drawn one by n eps / u: at xi1 = 0, where the cosine
//    power draw floors xi1 at the smallest normal number, pdf(N, V, L) was 0.1 (n = 20) to 1e94
//    (n = 0.5) off in double before this rule. The lost band carries at most sampling_min_cosine^(n+1)
//    of a cosine power's samples and a fraction measured in docs/sampling.md for the others.
//  - pdf(N, V, L) is the density of exactly this procedure: for half models it uses |N.h| with
//    h = (L + V) / |L + V| (the map H -> L is one-to-one from the hemisphere N.H >= 0 onto the
//    sphere), so it is > 0 for directions with a valid BRDF value 0, as the sampler produces them.
//  - Every result is finite for finite input: denominators are floored (V.H at half_pdf_vh_floor),
//    the series below replace the cancelling exp(x) - 1 and ln(1 + x), and 0/0 is selected away.
//    Unnormalized input gives finite but meaningless results: where finite N, V are so long that
//    the products overflow (above about 5e12 in float: 2 (N.V) N grows like the cube), a sample
//    whose L, pdf or weight would not be finite is returned invalid with weight 0, pdf 0 and
//    L = N, and pdf(N, V, L) returns 0 where it would not be finite (selects after the
//    arithmetic, in both twins).
//  - The lobe cosine u of sample_lobe is in [0, 1] and sin_theta in [0, 1] (held where each draw
//    forms u, which could leave [0, 1] by one rounding in float).
//  - Double accuracy at very high n: sample().pdf and .weight equal pdf(N, V, L) and
//    f (N.L) / pdf(N, V, L) recomputed at the returned L to about 1e-12 for n <= 1e4, but the
//    recomputation goes through L's rounded components, and a 1-ulp change of u moves the lobe by
//    about n eps relative (u within 1/n of 1): the difference grows like n (docs/sampling.md has
//    the measured numbers). The sampler's own pdf and weight are the consistent pair.
//  - Near L = -V (half models) the pdf from the cosines is only as accurate as 1 + L.V (relative
//    error about eps / (1 + L.V)); pdf(N, V, L) from the directions reaches eps / |L + V| and is
//    the one to use there. Both hold V.H at half_pdf_vh_floor = sqrt(eps); such L lie below the
//    horizon unless V is grazing.
//
// Float accuracy and the GLSL twin: every transcendental the twin calls (exp, log, sqrt, cos, sin)
// appears here in the same place; exp(x) - 1 and ln(p / q) near their zeros are series in + - * /
// only (the driver's exp/log are least accurate there, GPU.md). Build the C++ with
// -ffp-contract=off to compare with the GLSL `precise` code.

#include <cmath>
#include <cstddef>
#include <cstdint>
#include <limits>

#include <glm/vec3.hpp>

#include "common.hpp"
#include "cosine_power.hpp"
#include "gaussian.hpp"
#include "models.hpp"
#include "modified_schlick.hpp"
#include "schlick.hpp"

#include "detail/fp_push.hpp"

namespace schlickbrdf {

// ---------------------------------------------------------------------------------------------
// Helpers

namespace detail {

// The series below are used for |argument| < 1/2: there exp(x) - 1 and ln(1 + x) lose up to all
// their digits to cancellation, while the series converge at least like 2^-k (exprel) and 4^-k
// (atanh). Each sums a fixed number of terms, the first whose remainder at |argument| = 1/2 is
// below eps/8 of the sum: exprel 0.5^k / (k+1)! < eps/8 needs k < 9 in float, 16 in double, 18 in
// long double; atanh 0.25^k / (2k+1) < eps/8 needs k < 12, 26, 32. A fixed count (no early exit)
// gives the GPU a loop without divergence and both twins the same operations for every input.
// Outside, exp(x) - 1 loses at most a factor 1 / (1 - e^-1/2) = 2.5 of relative accuracy and
// log(p/q) has |result| >= ln 3.
template <class T>
inline constexpr T sampling_series_limit = T(0.5);
SBRDF_FUNC constexpr int exprel_terms(int digits) { return digits <= 24 ? 9 : digits <= 53 ? 16 : 18; }
SBRDF_FUNC constexpr int atanh_series_terms(int digits) { return digits <= 24 ? 12 : digits <= 53 ? 26 : 32; }

// exprel(x) = (exp(x) - 1) / x, 1 at x = 0: the Taylor series sum_k x^k / (k+1)! for |x| < 1/2,
// (exp(x) - 1) / x elsewhere. Finite for every x below ln(FLT_MAX) = 88.7.
template <class T>
SBRDF_FUNC T exprel(T x) {
  check_floating<T>();
  T ax = x < T(0) ? -x : x;
  if (ax < sampling_series_limit<T>) {
    T term = T(1);
    T sum = T(1);
    for (int k = 1; k < exprel_terms(std::numeric_limits<T>::digits); ++k) {
      term = term * x / T(k + 1);
      sum = sum + term;
    }
    return sum;
  }
  return (std::exp(x) - T(1)) / x;
}

// atanh(z) / z = sum_k z^(2k) / (2k + 1) for |z| < 1/2 (the series only; log_ratio() switches).
template <class T>
SBRDF_FUNC T atanh_series(T z) {
  check_floating<T>();
  T z2 = z * z;
  T power = T(1);
  T sum = T(1);
  for (int k = 1; k < atanh_series_terms(std::numeric_limits<T>::digits); ++k) {
    power = power * z2;
    T term = power / T(2 * k + 1);
    sum = sum + term;
  }
  return sum;
}

// ln(p / q) for p, q > 0, accurate also when p / q is near 1: with z = (p - q) / (p + q),
// ln(p / q) = 2 atanh(z) = 2 z atanh_series(z) for |z| < 1/2 (p / q in (1/3, 3)), else log(p / q).
template <class T>
SBRDF_FUNC T log_ratio(T p, T q) {
  check_floating<T>();
  T z = (p - q) / (p + q);
  T az = z < T(0) ? -z : z;
  if (az < sampling_series_limit<T>) return T(2) * z * atanh_series(z);
  return std::log(p / q);
}

// a.b summed as (a.x b.x + a.y b.y) + a.z b.z, written out so both twins round alike (glm::dot
// does the same; GLSL's built-in dot() rounds as the driver likes).
template <class T, glm::qualifier Q>
SBRDF_FUNC T dot3(const glm::vec<3, T, Q>& a, const glm::vec<3, T, Q>& b) {
  return a.x * b.x + a.y * b.y + a.z * b.z;
}

// pi^2 / 4 to 21 digits: the Gaussian lobe's alpha_max^2 (alpha_max = pi / 2, the horizon of u).
template <class T>
inline constexpr T quarter_pi_squared_v = T(2.46740110027233965471);

}  // namespace detail

// Orthonormal basis (b1, b2) completing the unit vector n to a right-handed frame (b1 x b2 = n).
// Duff, Burgess, Christensen, Hery, Kensler, Liani, Villemin 2017, "Building an Orthonormal Basis,
// Revisited" (JCGT 6(1)), listing 3: branch-free apart from the sign select, no normalization,
// error about 1e-7 in float for every n (no singularity at n.z = -1, unlike Frisvad 2012).
// |sign + n.z| >= 1, so the division is always finite, also for unnormalized or zero n.
template <class T, glm::qualifier Q>
SBRDF_FUNC void orthonormal_basis(const glm::vec<3, T, Q>& n, glm::vec<3, T, Q>& b1, glm::vec<3, T, Q>& b2) {
  check_floating<T>();
  T sign = n.z >= T(0) ? T(1) : T(-1);
  T a = T(-1) / (sign + n.z);
  T b = n.x * n.y * a;
  b1 = glm::vec<3, T, Q>(T(1) + sign * n.x * n.x * a, sign * b, -sign * n.x);
  b2 = glm::vec<3, T, Q>(b, sign + n.y * n.y * a, -n.y);
}

// One draw of the lobe cosine.
template <class T>
struct lobe_sample {
  T cos_theta;  // u, the lobe cosine (R.L or N.H), in [0, 1]
  T sin_theta;  // sqrt(1 - u^2), from an accurate 1 - u
  T density;    // p(u), the density of u per du on [0, 1]
  T ratio;      // lobe(u, n) / p(u)
};

// One sampled direction.
template <class T, glm::qualifier Q = glm::defaultp>
struct sample_result {
  glm::vec<3, T, Q> L;  // the drawn direction (unit for unit N, V)
  T pdf;                // its solid-angle density, = pdf(N, V, L, n)
  T weight;             // f(L, V) (N.L) / pdf; exactly 0 when !valid
  bool valid;           // N.L > 0, N.V > 0, u >= sampling_min_cosine (V.H > 0), pdf > 0
};

namespace detail {
// 2^-(digits / 2), the largest power of two whose square is <= epsilon = 2^(1 - digits): 2^-12 for
// float, 2^-26 for double. Computed in double from numeric_limits<T>::digits, so it is a constant
// expression also for the parity suite's interval types (whose digits are float's).
constexpr double sqrt_epsilon_power_of_two(int digits) {
  double x = 1;
  for (int k = 0; k < digits / 2; ++k) x *= 0.5;
  return x;
}
}  // namespace detail

// V.H floor in the half-vector pdf p(u) / (8 pi V.H). V.H -> 0 only for L -> -V, where the density
// of L has an integrable 1/|L + V| singularity. pdf() gets V.H from the cosines as
// sqrt((1 + L.V) / 2), and 1 + L.V carries an absolute rounding error of a few eps, so V.H is
// meaningless below about sqrt(eps): there the pdf from the cosines would be any value up to
// p / (8 pi sqrt(FLT_MIN)), and a quadrature of it over the sphere gives nonsense (measured: the
// integral came out 10^4 at n = 1000 with a floor of 1e-18). Below the floor both the sampler and
// pdf() hold V.H at sqrt(eps) (2^-12 in float, 2^-26 in double), which changes the pdf only within
// |L + V| < 2 sqrt(eps) of -V: the mass there is below 2 sqrt(eps) max p(u) / 4, under 1e-5 in
// double for n <= 1e3, and such L are below the horizon unless V is within 2 sqrt(eps) of it, so
// no valid sample's weight changes. The float pdf stays <= 2e10 / (8 pi 2^-12) < 4e12.
template <class T>
inline constexpr T half_pdf_vh_floor = T(detail::sqrt_epsilon_power_of_two(std::numeric_limits<T>::digits));

// Smallest lobe cosine u of a valid sample: sqrt(eps) as a power of two, 2^-12 in float, 2^-26 in
// double (the edges list in the file comment says why). Below it the sample is invalid (weight 0).
template <class T>
inline constexpr T sampling_min_cosine = T(detail::sqrt_epsilon_power_of_two(std::numeric_limits<T>::digits));

namespace detail {

// A draw of a variable on [0, 1] with its complement kept separately (no cancellation near 1).
template <class T>
struct unit_draw {
  T v;
  T omv;  // 1 - v
};

// The second stage of the rational lobes: v on [0, 1] with the linear density
// lambda + 2 (1 - lambda) v (lambda in [0, 1]: 1 uniform, 0 the density 2v). Its CDF
// (1 - lambda) v^2 + lambda v = x gives v = 2x / (lambda + sqrt(lambda^2 + 4 (1 - lambda) x)) (the
// root without cancellation) and 1 - v = (1 - x) / ((1 - lambda)(1 + v) + lambda), whose
// denominator is >= 1. The 0/0 at lambda = x = 0 is selected to v = 0; v is held at 1, which the
// quotient exceeded by one rounding at x = 1 (float, 1 + 2^-23 for modified Schlick at n < c,
// where v is the lobe cosine itself; the fuzzer).
template <class T>
SBRDF_FUNC unit_draw<T> linear_warp(T x, T lambda) {
  T oml = T(1) - lambda;
  T den = lambda + std::sqrt(lambda * lambda + T(4) * oml * x);
  T v = den > T(0) ? T(2) * x / den : T(0);
  v = v < T(1) ? v : T(1);
  T omv = (T(1) - x) / (oml * (T(1) + v) + lambda);
  return {v, omv};
}

// Density of linear_warp's v.
template <class T>
SBRDF_FUNC T linear_warp_density(T v, T lambda) {
  return lambda + T(2) * (T(1) - lambda) * v;
}

// A draw of u from q(u) = k / w (inverse_linear) or k / w^2 (inverse_square) on [0, 1],
// w = n (1 - u) + C u, with 1 - u kept separately.
template <class T>
struct proposal_draw {
  T u;
  T omu;  // 1 - u
  T w;    // n (1 - u) + C u
  T k;    // the density's constant: q(u) = k / w or k / w^2
};

// q(u) = n C / w^2 on [0, 1]: CDF Q(u) = C u / w, so for v = Q(u): u = v n / (C (1 - v) + v n) and
// 1 - u = C (1 - v) / (C (1 - v) + v n); both terms of the denominator are >= 0 (no cancellation,
// never 0 for n > 0, C > 0). MATH.md section 6; Schlick 1994's sampling formula.
template <class T>
SBRDF_FUNC proposal_draw<T> inverse_square_draw(T v, T omv, T n, T C) {
  T d = C * omv + v * n;
  T u = v * n / d;
  T omu = C * omv / d;
  T w = n * omu + C * u;
  return {u, omu, w, n * C};
}

// q(u) = k / w on [0, 1], k = (C - n) / l, l = ln(C / n) (given, != 0): CDF Q(u) = ln(w / n) / l,
// so for v = Q(u): u = (exp(v l) - 1) / (exp(l) - 1) = v exprel(v l) / exprel(l) and
// 1 - u = (1 - v) exp(v l) exprel((1 - v) l) / exprel(l), exp(v l) = 1 + v l exprel(v l).
// Where 1 - u < 1/2, u is taken as 1 - (1 - u) (as accurate, and <= 1 exactly): the quotient
// came out one rounding above 1 (u = 1 + 2^-23 for schlick in float at n ~ 1e9, the fuzzer).
template <class T>
SBRDF_FUNC proposal_draw<T> inverse_linear_draw(T v, T omv, T n, T C, T l) {
  T e1 = exprel(l);
  T vl = v * l;
  T ev = exprel(vl);
  T eo = exprel(omv * l);
  T omu = omv * (T(1) + vl * ev) * eo / e1;
  T u = omu < T(0.5) ? T(1) - omu : v * ev / e1;
  T w = n * omu + C * u;
  T k = (C - n) / l;
  return {u, omu, w, k};
}

// lambda of the second stage for the modified Schlick lobe. The target density of v is
// proportional to lobe / q (u for q = n c / w^2; the lobe itself for n < c, where q is uniform);
// lambda was fitted to the value that minimizes the second moment of lobe / p over n (docs/sampling.md):
//     n >= c: (n - c) / (n + 4c);   n < c: min(1, 2 z^1.5), z = (c - n) / (c + n),
// within 0.04% of the optimum's second moment for every n, and within 1-4% of exact inversion.
template <class T>
SBRDF_FUNC T modified_schlick_warp_lambda(T n) {
  const T c = modified_schlick_c<T>;
  if (n >= c) return (n - c) / (n + T(4) * c);
  T z = (c - n) / (c + n);
  T l = T(2) * z * std::sqrt(z);
  return l < T(1) ? l : T(1);
}

// lambda of the second stage for the Schlick lobe (fitted like the above, within 0.07%):
//     n > 1: L^2 / (L^2 + 3L + 6), L = ln n;   n <= 1: (1 - n) / (1 + 5n).
template <class T>
SBRDF_FUNC T schlick_warp_lambda(T n, T L) {
  if (n > T(1)) return L * L / (L * L + T(3) * L + T(6));
  return (T(1) - n) / (T(1) + T(5) * n);
}

// The draws that end here give u in [0, 1] by construction: linear_warp's v held at 1,
// inverse_square_draw's v n / d with d >= v n, inverse_linear_draw's 1 - (1 - u) for u > 1/2,
// cosine_power's exp(t) <= 1 and 1 - (1 - u). (A clamp here instead costs the parity suite's interval model a decision at u = 1
// for every narrow lobe, more than its path limit allows.)
template <class T>
SBRDF_FUNC lobe_sample<T> finish_lobe_sample(T u, T omu, T density, T ratio) {
  T s = std::sqrt(omu * (T(1) + u));
  // A -ffast-math build may form omu (1 + u) in another order and exceed 1 by a rounding (GCC and
  // Clang did, at u ~ 1e-5 in float): held at 1 there. Only under the bit guards, so the IEEE
  // build keeps the twins' operations.
  if constexpr (bit_guards) s = s < T(1) ? s : T(1);
  return {u, s, density, ratio};
}

// -max <= x <= max (the largest finite value): false for +-inf and NaN, as comparisons (no
// isfinite, so it is the same in the GLSL twin and works for the parity suite's interval type);
// under -ffast-math the bit test decides first (detail/float_bits.hpp).
// Not |x| <= max: the select forming |x| is a decision at x = 0, which the parity suite's
// interval model cannot decide for the many results near 0.
template <class T>
SBRDF_FUNC bool finite_value(T x) {
  const T m = detail::max_v<T>;
  const bool within = x >= -m && x <= m;
  return guarded_nonfinite(x) ? false : within;
}

// The last step of every sample: the weight is 0 unless valid, and a sample whose L, pdf or
// weight is not finite (finite but unnormalized N, V longer than about 5e12 in float overflow in
// the dot products) is invalid with weight 0, pdf 0 and L = N. Selects only, after the arithmetic.
template <class T, glm::qualifier Q>
SBRDF_FUNC sample_result<T, Q> finish_sample(const glm::vec<3, T, Q>& N, const glm::vec<3, T, Q>& L, T pdf,
                                             T weight, bool valid) {
  T w = valid ? weight : T(0);
  // One test of the sum: an inf or NaN term makes it inf or NaN; finite terms overflow it only
  // near the largest finite value, where the sample means nothing anyway (one decision, not
  // five, for the parity suite's interval model).
  bool finite = finite_value(pdf + w + L.x + L.y + L.z);
  bool ok = valid && finite;
  return {finite ? L : N, finite ? pdf : T(0), ok ? w : T(0), ok};
}

}  // namespace detail

// ---------------------------------------------------------------------------------------------
// Per lobe: draw u from xi and the density of u (per du, on [0, 1]; 0 for u <= 0, u > 1 read as 1).
// The rational lobes draw in two stages: v from linear_warp, then u = Q^-1(v) for a proposal q with
// a closed-form CDF Q (uniform where the lobe is broad), so p(u) = (lambda + 2 (1 - lambda) Q(u)) q(u).

// modified_schlick lobe 2u / (c w^2), w = n (1 - u) + c u:
//   n >= c: q = n c / w^2 (lobe / q = 2u / (n c^2)),  n < c: q = 1;  lambda: modified_schlick_warp_lambda.
template <class T>
SBRDF_FUNC lobe_sample<T> modified_schlick_sample_lobe(T xi, T n) {
  check_floating<T>();
  const T c = modified_schlick_c<T>;
  T x = saturate(xi);
  T nc = clamp_specularity(n);
  T lambda = detail::modified_schlick_warp_lambda(nc);
  detail::unit_draw<T> dv = detail::linear_warp(x, lambda);
  T pv = detail::linear_warp_density(dv.v, lambda);
  if (nc >= c) {
    detail::proposal_draw<T> d = detail::inverse_square_draw(dv.v, dv.omv, nc, c);
    T density = pv * d.k / (d.w * d.w);
    T ratio = T(2) * d.u / (c * d.k * pv);
    ratio = pv > T(0) ? ratio : T(0);  // pv = 0 only at v = u = 0 for lambda = 0 (n = c): 0/0
    return detail::finish_lobe_sample(d.u, d.omu, density, ratio);
  }
  T w = nc * dv.omv + c * dv.v;  // >= n > 0
  T ratio = T(2) * dv.v / (c * w * w * pv);
  ratio = pv > T(0) ? ratio : T(0);
  return detail::finish_lobe_sample(dv.v, dv.omv, pv, ratio);
}

template <class T>
SBRDF_FUNC T modified_schlick_lobe_pdf(T u, T n) {
  check_floating<T>();
  const T c = modified_schlick_c<T>;
  T uc = saturate(u);
  T nc = clamp_specularity(n);
  T lambda = detail::modified_schlick_warp_lambda(nc);
  T density;
  if (nc >= c) {
    T w = nc * (T(1) - uc) + c * uc;  // >= c > 0
    T v = c * uc / w;
    density = detail::linear_warp_density(v, lambda) * (nc * c) / (w * w);
  } else {
    density = detail::linear_warp_density(uc, lambda);
  }
  return uc > T(0) ? density : T(0);
}

// schlick lobe u / w, w = n (1 - u) + u:
//   n > 1: q = k / w, k = (1 - n) / ln(1 / n) (lobe / q = u / k),  n <= 1: q = 1;  lambda: schlick_warp_lambda.
template <class T>
SBRDF_FUNC lobe_sample<T> schlick_sample_lobe(T xi, T n) {
  check_floating<T>();
  T x = saturate(xi);
  T nc = clamp_specularity(n);
  if (nc > T(1)) {
    T l = detail::log_ratio(T(1), nc);  // ln(1/n) < 0
    T lambda = detail::schlick_warp_lambda(nc, -l);
    detail::unit_draw<T> dv = detail::linear_warp(x, lambda);
    T pv = detail::linear_warp_density(dv.v, lambda);
    detail::proposal_draw<T> d = detail::inverse_linear_draw(dv.v, dv.omv, nc, T(1), l);
    T density = pv * d.k / d.w;
    T ratio = d.u / (d.k * pv);
    ratio = pv > T(0) ? ratio : T(0);
    return detail::finish_lobe_sample(d.u, d.omu, density, ratio);
  }
  T lambda = detail::schlick_warp_lambda(nc, T(0));
  detail::unit_draw<T> dv = detail::linear_warp(x, lambda);
  T pv = detail::linear_warp_density(dv.v, lambda);
  T w = nc * dv.omv + dv.v;  // >= n > 0
  T ratio = dv.v / (w * pv);
  ratio = pv > T(0) ? ratio : T(0);  // pv = 0 only at v = u = 0 for lambda = 0 (n = 1): 0/0
  return detail::finish_lobe_sample(dv.v, dv.omv, pv, ratio);
}

template <class T>
SBRDF_FUNC T schlick_lobe_pdf(T u, T n) {
  check_floating<T>();
  T uc = saturate(u);
  T nc = clamp_specularity(n);
  T density;
  if (nc > T(1)) {
    T l = detail::log_ratio(T(1), nc);
    T lambda = detail::schlick_warp_lambda(nc, -l);
    T w = nc * (T(1) - uc) + uc;  // in [1, n]
    T v = detail::log_ratio(w, nc) / l;
    T k = (T(1) - nc) / l;
    density = detail::linear_warp_density(v, lambda) * k / w;
  } else {
    density = detail::linear_warp_density(uc, detail::schlick_warp_lambda(nc, T(0)));
  }
  return uc > T(0) ? density : T(0);
}

// cosine_power lobe u^n: u = x^(1/(n+1)), p = (n + 1) u^n = (n + 1) x / u, lobe / p = 1 / (n + 1).
// With t = ln(x) / (n + 1) <= 0: 1 - u = -t exprel(t), u = 1 - (1 - u) for t >= -1/2 and exp(t)
// below (where u <= 0.61 and 1 - u would cancel). x is floored at the smallest normal number so
// that ln(x) is finite (x = 0 would give u = 0, a point of zero lobe).
template <class T>
SBRDF_FUNC lobe_sample<T> cosine_power_sample_lobe(T xi, T n) {
  check_floating<T>();
  T x = saturate(xi);
  const T lo = detail::min_v<T>;
  x = x > lo ? x : lo;
  T np1 = clamp_specularity(n) + T(1);
  T t = detail::log_ratio(x, T(1)) / np1;
  T omu = -t * detail::exprel(t);
  T u = t < -detail::sampling_series_limit<T> ? std::exp(t) : T(1) - omu;
  T density = np1 * x / u;
  T ratio = T(1) / np1;
  return detail::finish_lobe_sample(u, omu, density, ratio);
}

template <class T>
SBRDF_FUNC T cosine_power_lobe_pdf(T u, T n) {
  check_floating<T>();
  T nc = clamp_specularity(n);
  return (nc + T(1)) * cosine_power_lobe(u, nc);
}

// gaussian lobe exp(-n alpha^2): alpha^2 = -ln(e) / n with e = exp(-n alpha^2) = 1 - x K,
// K = 1 - exp(-n pi^2/4) = n G, G = (pi^2/4) exprel(-n pi^2/4). e is formed as
// (1 - x) + x exp(-n pi^2/4) (no cancellation), and ln(e) = 2 z atanh_series(z) with
// z = (e - 1) / (e + 1) = -x K / (2 - x K) while |z| < 1/2, log(e) below. alpha is held at pi/2.
// p = 2 (alpha / sin alpha) e / G, lobe / p = G / (2 alpha / sin alpha); alpha / sin alpha -> 1.
template <class T>
SBRDF_FUNC lobe_sample<T> gaussian_sample_lobe(T xi, T n) {
  check_floating<T>();
  const T q = detail::quarter_pi_squared_v<T>;
  T x = saturate(xi);
  T omx = T(1) - x;
  T nc = clamp_specularity(n);
  T x0 = nc * q;
  T G = q * detail::exprel(-x0);
  T K = nc * G;
  T y = x * K;
  T e = omx + x * std::exp(-x0);
  T z = -y / (T(2) - y);
  T az = z < T(0) ? -z : z;
  T lne = az < detail::sampling_series_limit<T> ? T(2) * z * detail::atanh_series(z) : std::log(e);
  T a2 = -lne / nc;
  T alpha = std::sqrt(nonnegative(a2));
  const T half_pi = T(0.5) * pi_v<T>;
  alpha = alpha < half_pi ? alpha : half_pi;
  T s = std::sin(alpha);
  T r = s > T(0) ? alpha / s : T(1);
  T density = T(2) * r * e / G;
  T ratio = G / (T(2) * r);
  T u = saturate(std::cos(alpha));  // cos(float(pi/2)) = -4.4e-8 (float, xi -> 1): held at 0
  return {u, s, density, ratio};
}

template <class T>
SBRDF_FUNC T gaussian_lobe_pdf(T u, T n) {
  check_floating<T>();
  const T q = detail::quarter_pi_squared_v<T>;
  T uc = saturate(u);
  T nc = clamp_specularity(n);
  T alpha = lobe_acos(uc);
  T s = std::sqrt((T(1) - uc) * (T(1) + uc));
  T r = s > T(0) ? alpha / s : T(1);
  T G = q * detail::exprel(-nc * q);
  T density = T(2) * r * gaussian_lobe(uc, nc) / G;
  return uc > T(0) ? density : T(0);
}

// ---------------------------------------------------------------------------------------------
// Directions from a lobe sample, and solid-angle pdfs from the three cosines.

namespace detail {

// reflect models: L around R = 2 (N.V) N - V.
template <class T, glm::qualifier Q>
SBRDF_FUNC sample_result<T, Q> sample_reflect(const glm::vec<3, T, Q>& N, const glm::vec<3, T, Q>& V,
                                              const lobe_sample<T>& ls, T coef, T xi2) {
  T NoV = dot3(N, V);
  T k = T(2) * NoV;
  glm::vec<3, T, Q> R = k * N - V;
  glm::vec<3, T, Q> b1(T(0), T(0), T(0)), b2(T(0), T(0), T(0));  // initialized: glm::vec has no default constructor for some T
  orthonormal_basis(R, b1, b2);
  T phi = pi_v<T> * (T(2) * saturate(xi2) - T(1));
  T cp = std::cos(phi);
  T sp = std::sin(phi);
  glm::vec<3, T, Q> L = ls.cos_theta * R + ls.sin_theta * (cp * b1 + sp * b2);
  T NoL = dot3(N, L);
  T pdf = ls.density / (T(2) * pi_v<T>);
  T weight = coef * (T(2) * pi_v<T>) * ls.ratio * NoL;
  bool valid = NoL > T(0) && NoV > T(0) && ls.cos_theta >= sampling_min_cosine<T> && pdf > T(0);
  return finish_sample(N, L, pdf, weight, valid);
}

// half models: H around N, L = 2 (V.H) H - V.
template <class T, glm::qualifier Q>
SBRDF_FUNC sample_result<T, Q> sample_half(const glm::vec<3, T, Q>& N, const glm::vec<3, T, Q>& V,
                                           const lobe_sample<T>& ls, T coef, T xi2) {
  T NoV = dot3(N, V);
  glm::vec<3, T, Q> b1(T(0), T(0), T(0)), b2(T(0), T(0), T(0));  // initialized: glm::vec has no default constructor for some T
  orthonormal_basis(N, b1, b2);
  T phi = pi_v<T> * (T(2) * saturate(xi2) - T(1));
  T cp = std::cos(phi);
  T sp = std::sin(phi);
  glm::vec<3, T, Q> H = ls.cos_theta * N + ls.sin_theta * (cp * b1 + sp * b2);
  T VoH = dot3(V, H);
  T k = T(2) * VoH;
  glm::vec<3, T, Q> L = k * H - V;
  T NoL = dot3(N, L);
  T aVoH = VoH < T(0) ? -VoH : VoH;
  aVoH = aVoH > half_pdf_vh_floor<T> ? aVoH : half_pdf_vh_floor<T>;
  T pdf = ls.density / (T(8) * pi_v<T> * aVoH);
  T weight = coef * (T(8) * pi_v<T>) * ls.ratio * NoL * VoH;
  bool valid = NoL > T(0) && NoV > T(0) && VoH > T(0) && ls.cos_theta >= sampling_min_cosine<T> && pdf > T(0);
  return finish_sample(N, L, pdf, weight, valid);
}

// Solid-angle pdf of a reflect model from its density of u: p(R.V) / (2 pi).
template <class T>
SBRDF_FUNC T reflect_pdf(T density) {
  return density / (T(2) * pi_v<T>);
}

// V.H = sqrt((1 + L.V) / 2) for unit L, V (V.(L + V) / |L + V|), >= 0.
template <class T>
SBRDF_FUNC T half_vh(T LoV) {
  return T(0.5) * std::sqrt(nonnegative(T(2) + T(2) * LoV));
}

// |N.h| for h = (L + V) / |L + V|: the lobe cosine of the half-vector sampler's preimage of L.
template <class T>
SBRDF_FUNC T half_abs_cosine(T NoL, T NoV, T LoV) {
  T u = half_cosine(NoL, NoV, LoV);
  return u < T(0) ? -u : u;
}

// Solid-angle pdf of a half model from its density of u at |N.h|: p / (8 pi V.H).
template <class T>
SBRDF_FUNC T half_pdf(T density, T LoV) {
  T vh = half_vh(LoV);
  vh = vh > half_pdf_vh_floor<T> ? vh : half_pdf_vh_floor<T>;
  return density / (T(8) * pi_v<T> * vh);
}

}  // namespace detail

// ---------------------------------------------------------------------------------------------
// Per model: sample from (N, V, n, coef, xi1, xi2), pdf from the cosines N.L, N.V, L.V.

template <class T, glm::qualifier Q>
SBRDF_FUNC sample_result<T, Q> modified_schlick_sample(const glm::vec<3, T, Q>& N, const glm::vec<3, T, Q>& V, T n,
                                                       T coef, T xi1, T xi2) {
  return detail::sample_reflect(N, V, modified_schlick_sample_lobe(xi1, n), coef, xi2);
}
template <class T, glm::qualifier Q>
SBRDF_FUNC sample_result<T, Q> modified_schlick_half_sample(const glm::vec<3, T, Q>& N, const glm::vec<3, T, Q>& V,
                                                            T n, T coef, T xi1, T xi2) {
  return detail::sample_half(N, V, modified_schlick_sample_lobe(xi1, n), coef, xi2);
}
template <class T, glm::qualifier Q>
SBRDF_FUNC sample_result<T, Q> schlick_sample(const glm::vec<3, T, Q>& N, const glm::vec<3, T, Q>& V, T n, T coef,
                                              T xi1, T xi2) {
  return detail::sample_reflect(N, V, schlick_sample_lobe(xi1, n), coef, xi2);
}
template <class T, glm::qualifier Q>
SBRDF_FUNC sample_result<T, Q> schlick_half_sample(const glm::vec<3, T, Q>& N, const glm::vec<3, T, Q>& V, T n,
                                                   T coef, T xi1, T xi2) {
  return detail::sample_half(N, V, schlick_sample_lobe(xi1, n), coef, xi2);
}
template <class T, glm::qualifier Q>
SBRDF_FUNC sample_result<T, Q> phong_sample(const glm::vec<3, T, Q>& N, const glm::vec<3, T, Q>& V, T n, T coef,
                                            T xi1, T xi2) {
  return detail::sample_reflect(N, V, cosine_power_sample_lobe(xi1, n), coef, xi2);
}
template <class T, glm::qualifier Q>
SBRDF_FUNC sample_result<T, Q> blinn_phong_sample(const glm::vec<3, T, Q>& N, const glm::vec<3, T, Q>& V, T n,
                                                  T coef, T xi1, T xi2) {
  return detail::sample_half(N, V, cosine_power_sample_lobe(xi1, n), coef, xi2);
}
template <class T, glm::qualifier Q>
SBRDF_FUNC sample_result<T, Q> gaussian_sample(const glm::vec<3, T, Q>& N, const glm::vec<3, T, Q>& V, T n, T coef,
                                               T xi1, T xi2) {
  return detail::sample_reflect(N, V, gaussian_sample_lobe(xi1, n), coef, xi2);
}
template <class T, glm::qualifier Q>
SBRDF_FUNC sample_result<T, Q> gaussian_half_sample(const glm::vec<3, T, Q>& N, const glm::vec<3, T, Q>& V, T n,
                                                    T coef, T xi1, T xi2) {
  return detail::sample_half(N, V, gaussian_sample_lobe(xi1, n), coef, xi2);
}

template <class T>
SBRDF_FUNC T modified_schlick_pdf(T NoL, T NoV, T LoV, T n) {
  check_floating<T>();
  return detail::reflect_pdf(modified_schlick_lobe_pdf(reflect_cosine(NoL, NoV, LoV), n));
}
template <class T>
SBRDF_FUNC T modified_schlick_half_pdf(T NoL, T NoV, T LoV, T n) {
  check_floating<T>();
  return detail::half_pdf(modified_schlick_lobe_pdf(detail::half_abs_cosine(NoL, NoV, LoV), n), LoV);
}
template <class T>
SBRDF_FUNC T schlick_pdf(T NoL, T NoV, T LoV, T n) {
  check_floating<T>();
  return detail::reflect_pdf(schlick_lobe_pdf(reflect_cosine(NoL, NoV, LoV), n));
}
template <class T>
SBRDF_FUNC T schlick_half_pdf(T NoL, T NoV, T LoV, T n) {
  check_floating<T>();
  return detail::half_pdf(schlick_lobe_pdf(detail::half_abs_cosine(NoL, NoV, LoV), n), LoV);
}
template <class T>
SBRDF_FUNC T phong_pdf(T NoL, T NoV, T LoV, T n) {
  check_floating<T>();
  return detail::reflect_pdf(cosine_power_lobe_pdf(reflect_cosine(NoL, NoV, LoV), n));
}
template <class T>
SBRDF_FUNC T blinn_phong_pdf(T NoL, T NoV, T LoV, T n) {
  check_floating<T>();
  return detail::half_pdf(cosine_power_lobe_pdf(detail::half_abs_cosine(NoL, NoV, LoV), n), LoV);
}
template <class T>
SBRDF_FUNC T gaussian_pdf(T NoL, T NoV, T LoV, T n) {
  check_floating<T>();
  return detail::reflect_pdf(gaussian_lobe_pdf(reflect_cosine(NoL, NoV, LoV), n));
}
template <class T>
SBRDF_FUNC T gaussian_half_pdf(T NoL, T NoV, T LoV, T n) {
  check_floating<T>();
  return detail::half_pdf(gaussian_lobe_pdf(detail::half_abs_cosine(NoL, NoV, LoV), n), LoV);
}

// ---------------------------------------------------------------------------------------------
// Compile-time and runtime model dispatch.

// Draw of the lobe cosine for model M's lobe kind.
template <model M, class T>
SBRDF_FUNC lobe_sample<T> sample_lobe(T xi, T n) {
  constexpr lobe_kind K = info(M).lobe;
  if constexpr (K == lobe_kind::modified_schlick) return modified_schlick_sample_lobe(xi, n);
  else if constexpr (K == lobe_kind::schlick) return schlick_sample_lobe(xi, n);
  else if constexpr (K == lobe_kind::cosine_power) return cosine_power_sample_lobe(xi, n);
  else return gaussian_sample_lobe(xi, n);
}

// Density of u for model M's lobe kind.
template <model M, class T>
SBRDF_FUNC T lobe_pdf(T u, T n) {
  constexpr lobe_kind K = info(M).lobe;
  if constexpr (K == lobe_kind::modified_schlick) return modified_schlick_lobe_pdf(u, n);
  else if constexpr (K == lobe_kind::schlick) return schlick_lobe_pdf(u, n);
  else if constexpr (K == lobe_kind::cosine_power) return cosine_power_lobe_pdf(u, n);
  else return gaussian_lobe_pdf(u, n);
}

// Sample of model M: no dispatch, for renderer inner loops.
template <model M, class T, glm::qualifier Q>
SBRDF_FUNC sample_result<T, Q> sample(const glm::vec<3, T, Q>& N, const glm::vec<3, T, Q>& V, T n, T coef, T xi1,
                                      T xi2) {
  if constexpr (info(M).param == parametrization::reflect)
    return detail::sample_reflect(N, V, sample_lobe<M>(xi1, n), coef, xi2);
  else
    return detail::sample_half(N, V, sample_lobe<M>(xi1, n), coef, xi2);
}

// Solid-angle pdf of model M from the cosines.
template <model M, class T>
SBRDF_FUNC T pdf(T NoL, T NoV, T LoV, T n) {
  check_floating<T>();
  if constexpr (info(M).param == parametrization::reflect)
    return detail::reflect_pdf(lobe_pdf<M>(reflect_cosine(NoL, NoV, LoV), n));
  else
    return detail::half_pdf(lobe_pdf<M>(detail::half_abs_cosine(NoL, NoV, LoV), n), LoV);
}

namespace detail {

// Half-model pdf from the directions: with h = L + V (|h| = 2 V.H for unit L, V), u = |N.h| / |h|
// and V.H = |h| / 2. Near L = -V this is accurate to eps / |L + V| relative, where the form from
// the cosines, sqrt((1 + L.V) / 2), only reaches eps / |L + V|^2 (its N.h can even exceed 1 there
// and take the lobe's peak density: the sphere integral of the pdf at n = 1000, theta_i = 80 deg
// came out 1 + 1.4e-6 from the cosines, 1 + 1e-12 from the vectors).
template <model M, class T, glm::qualifier Q>
SBRDF_FUNC T half_pdf_vec(const glm::vec<3, T, Q>& N, const glm::vec<3, T, Q>& V, const glm::vec<3, T, Q>& L, T n) {
  glm::vec<3, T, Q> h = L + V;
  T len = std::sqrt(dot3(h, h));
  T Noh = dot3(N, h);
  T aNoh = Noh < T(0) ? -Noh : Noh;
  T u = len > T(0) ? aNoh / len : T(0);
  T vh = T(0.5) * len;
  vh = vh > half_pdf_vh_floor<T> ? vh : half_pdf_vh_floor<T>;
  return lobe_pdf<M>(u, n) / (T(8) * pi_v<T> * vh);
}

}  // namespace detail

// Solid-angle pdf of model M from the directions (N, V given, L drawn). Half models use
// detail::half_pdf_vec (more accurate than the cosine form near L = -V).
template <model M, class T, glm::qualifier Q>
SBRDF_FUNC T pdf(const glm::vec<3, T, Q>& N, const glm::vec<3, T, Q>& V, const glm::vec<3, T, Q>& L, T n) {
  check_floating<T>();
  T p = T(0);
  if constexpr (info(M).param == parametrization::reflect)
    p = pdf<M>(detail::dot3(N, L), detail::dot3(N, V), detail::dot3(L, V), n);
  else
    p = detail::half_pdf_vec<M>(N, V, L, n);
  return detail::finite_value(p) ? p : T(0);  // overflowing dot products of huge vectors: 0
}

// Runtime model.
template <class T, glm::qualifier Q>
SBRDF_FUNC sample_result<T, Q> sample(model m, const glm::vec<3, T, Q>& N, const glm::vec<3, T, Q>& V, T n, T coef,
                                      T xi1, T xi2) {
  return visit_model(m, [&](auto tag) { return sample<decltype(tag)::value>(N, V, n, coef, xi1, xi2); });
}

template <class T>
SBRDF_FUNC T pdf(model m, T NoL, T NoV, T LoV, T n) {
  return visit_model(m, [&](auto tag) { return pdf<decltype(tag)::value>(NoL, NoV, LoV, n); });
}

template <class T, glm::qualifier Q>
SBRDF_FUNC T pdf(model m, const glm::vec<3, T, Q>& N, const glm::vec<3, T, Q>& V, const glm::vec<3, T, Q>& L, T n) {
  return visit_model(m, [&](auto tag) { return pdf<decltype(tag)::value>(N, V, L, n); });
}

// ---------------------------------------------------------------------------------------------
// Batch forms (C++ only), one material (n, coef) per call, like batch.hpp: out[i] is the sample
// for N[i], V[i], xi1[i], xi2[i]; pdf_batch takes the cosines as brdf_batch does.

template <model M, class T, glm::qualifier Q>
void sample_batch(const glm::vec<3, T, Q>* __restrict N, const glm::vec<3, T, Q>* __restrict V,
                  const T* __restrict xi1, const T* __restrict xi2, T n, T coef, sample_result<T, Q>* __restrict out,
                  std::size_t count) {
  for (std::size_t i = 0; i < count; ++i) out[i] = sample<M>(N[i], V[i], n, coef, xi1[i], xi2[i]);
}

template <class T, glm::qualifier Q>
void sample_batch(model m, const glm::vec<3, T, Q>* N, const glm::vec<3, T, Q>* V, const T* xi1, const T* xi2, T n,
                  T coef, sample_result<T, Q>* out, std::size_t count) {
  visit_model(m, [&](auto tag) { sample_batch<decltype(tag)::value>(N, V, xi1, xi2, n, coef, out, count); });
}

template <model M, class T>
void pdf_batch(const T* __restrict NoL, const T* __restrict NoV, const T* __restrict LoV, T n, T* __restrict out,
               std::size_t count) {
  for (std::size_t i = 0; i < count; ++i) out[i] = pdf<M>(NoL[i], NoV[i], LoV[i], n);
}

template <class T>
void pdf_batch(model m, const T* NoL, const T* NoV, const T* LoV, T n, T* out, std::size_t count) {
  visit_model(m, [&](auto tag) { pdf_batch<decltype(tag)::value>(NoL, NoV, LoV, n, out, count); });
}

// ---------------------------------------------------------------------------------------------
// Sampling efficiency (C++ only): the white-furnace estimator of the directional albedo,
// rho(theta_i) ~ mean of weight(L_k) over `samples` draws with coef = norm(m, n), N = (0, 0, 1),
// V = (sin theta_i, 0, cos theta_i).

namespace detail {

// SplitMix64 (Steele, Lea, Flood 2014, "Fast Splittable Pseudorandom Number Generators"): a
// fixed, portable sequence for a seed, so efficiency numbers reproduce on every platform.
struct splitmix64 {
  std::uint64_t state;
  std::uint64_t next() {
    std::uint64_t z = (state += 0x9e3779b97f4a7c15ull);
    z = (z ^ (z >> 30)) * 0xbf58476d1ce4e5b9ull;
    z = (z ^ (z >> 27)) * 0x94d049bb133111ebull;
    return z ^ (z >> 31);
  }
  // Uniform in [0, 1) with 53 random bits.
  double uniform() { return static_cast<double>(next() >> 11) * 0x1.0p-53; }
};

}  // namespace detail

template <class T>
struct sampling_efficiency_result {
  T relative_std;      // standard deviation of one sample's weight / mean: the report's number
  T mean;              // the estimate of rho(theta_i)
  T standard_error;    // of the mean: std / sqrt(samples)
  T invalid_fraction;  // share of samples with valid == false (weight 0)
  std::size_t samples;
};

// Relative standard deviation per sample of the white-furnace estimator of model m at specularity
// n and incidence theta_i (radians, [0, pi/2)); deterministic for a seed. samples >= 2.
// A relative_std of s means s^2 / samples relative variance of the mean: samples for a 1%
// estimate = (100 s)^2. Infinite when the estimate is 0 (theta_i at or past the horizon).
template <class T>
sampling_efficiency_result<T> sampling_efficiency(model m, T n, T theta_i, std::size_t samples, std::uint64_t seed) {
  check_floating<T>();
  const glm::vec<3, T> N(T(0), T(0), T(1));
  const glm::vec<3, T> V(std::sin(theta_i), T(0), std::cos(theta_i));
  const T coef = norm(m, n);
  detail::splitmix64 rng{seed};
  // Welford's running mean and sum of squared deviations, in double or wider.
  using acc = decltype(T(0) + 0.0);
  acc mean = 0, m2 = 0;
  std::size_t invalid = 0;
  visit_model(m, [&](auto tag) {
    constexpr model M = decltype(tag)::value;
    for (std::size_t i = 0; i < samples; ++i) {
      T xi1 = static_cast<T>(rng.uniform());
      T xi2 = static_cast<T>(rng.uniform());
      sample_result<T> s = sample<M>(N, V, n, coef, xi1, xi2);
      if (!s.valid) ++invalid;
      acc d = acc(s.weight) - mean;
      mean += d / acc(i + 1);
      m2 += d * (acc(s.weight) - mean);
    }
  });
  const acc count = acc(samples);
  const acc var = samples > 1 ? m2 / (count - 1) : acc(0);
  const acc sd = std::sqrt(var);
  const acc rel = mean > 0 ? sd / mean : detail::infinity_v<acc>;
  return {T(rel), T(mean), T(sd / std::sqrt(count)), T(acc(invalid) / count), samples};
}

}  // namespace schlickbrdf

#include "detail/fp_pop.hpp"
