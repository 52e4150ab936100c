#pragma once
// Modified Schlick specular lobe: the paper's model.
//
//     lobe(u, n) = 2u / (c (n (1 - u) + c u)^2),   c = 1.25 (written 1 + 1/4 in the paper)
//     BRDF       = coef(n) lobe(u, n),   coef(n) E(n) = 1 at normal incidence
//
// Citation: the paper on "the development of physically correct light reflectance model which is
// based on the modified Schlick model" (Ukrainian journal article; title and authors lost in the
// OCR, see docs/paper.md), built on Schlick 1994, "A Fast Alternative to Phong's Specular Model".
// GLSL twin: shaders/schlickbrdf/modified_schlick.glsl
//
// Parameters: u = lobe cosine (R.V for `modified_schlick`, N.H for `modified_schlick_half`),
// meaningful in [0, 1]; n = specularity, n > 0, stated accuracy on [1e-3, 1e8].
// Edges: u <= 0 (or NaN) gives 0; u > 1 is treated as 1 (rounding of unit vectors); n <= 0 or
// NaN behaves like n = 0 in the lobe, which then is 2/(c^3 u), finite for every u > 0 thanks to
// floor_denominator. Peak lobe(1, n) = 2/c^3 = 1.024 for every n; n = +infinity behaves like
// the largest finite n (lobe_specularity): 1.024 at u = 1, 0 below. n -> infinity: a delta at u = 1
// with coef ~ (n - 3.75 + 2.5 ln(0.8 n)) / (2.56 pi).
// Normalizations: exact (closed form with a series around the removable singularity n = c),
// paper (the paper's fitted formula, kept to reproduce it; it does not conserve energy), fast
// (a branch-free fit for shaders, relative error <= 3.3e-5 / 2.2e-5 on [1, 1e4], end of file).

#include "common.hpp"
#include "fast_norm.hpp"
#include "detail/sampling_math.hpp"
#include "detail/rational_moment.hpp"

#include "detail/fp_push.hpp"

namespace schlickbrdf {

// c = 1 + 1/4: the paper's constant; makes lobe(1) = 2/c^3 and puts the removable singularity
// of the closed form at n = c.
template <class T>
inline constexpr T modified_schlick_c = T(1.25);

template <class T>
SBRDF_FUNC T modified_schlick_lobe(T u, T n) {
  check_floating<T>();
  const T c = modified_schlick_c<T>;
  T uc = saturate(u);
  T nc = lobe_specularity(n);
  // n (1 - u) + c u, not n - n u + c u: the latter loses 1e-8 relative at n = 1e8 near u = 1.
  T d = nc * (T(1) - uc) + c * uc;
  T value = T(2) * uc / floor_denominator(c * d * d);
  // The select tests u, not uc: the same outcome (uc > 0 exactly when u > 0; NaN fails both), but
  // GCC 12 no longer threads it through saturate's selects, which made it vectorize three masked
  // copies of the loop body (docs/performance.md: batch 0.49 -> 0.35 ns).
  return u > T(0) ? value : T(0);
}

// Int(n) = integral_0^1 lobe(u, n) u du  (normal incidence, reflection parametrization).
// Closed form (docs/normalization.md): with b = c - n,
//     Int(n) = (2/c) [b (1 + n/c) - 2 n ln(c/n)] / b^3,   Int(c) = 1.024 / 3,
// evaluated through detail::rational_moment with P(u) = 2u^2/c, k = 2.
template <class T>
SBRDF_FUNC T modified_schlick_moment(T n) {
  check_floating<T>();
  const T c = modified_schlick_c<T>;
  const T p[3] = {T(0), T(0), T(2) / c};
  return detail::rational_moment<T, 2>(p, clamp_specularity(n), c, 2, T(0));
}

// Exact normalization of `modified_schlick`: coef(n) = 1 / (2 pi Int(n)).
// Relative error <= 1.3e-15 in double on [1e-3, 1e8] (tests/test_known_values.cpp).
template <class T>
SBRDF_FUNC T modified_schlick_norm(T n) {
  check_floating<T>();
  return T(1) / (T(2) * pi_v<T> * modified_schlick_moment(n));
}

// The paper's fitted normalization (its Fig. 5, size-12 candidate, rounded):
//     coef(n) ~ 0.125 n - 45.76 / (n + 46.578) + 1.317
// Energy error up to 4.2e-2 on [2, 1000] (at n = 2), 0.147 at n = 1; it overshoots where the
// error is positive, so it does not conserve energy. Kept only to reproduce the paper.
template <class T>
SBRDF_FUNC T modified_schlick_norm_paper(T n) {
  check_floating<T>();
  T nc = clamp_specularity(n);
  return T(0.125) * nc - T(45.76) / (nc + T(46.578)) + T(1.317);
}

// Normal-incidence energy of the half-vector variant (u = N.H, L = N, so u = cos(theta_v / 2)):
//     E(n) = 8 pi integral_{1/sqrt2}^1 lobe(s) s (2 s^2 - 1) ds,
// i.e. rational_moment with P(s) = (4 s^4 - 2 s^2) / c, k = 2, s0 = 1/sqrt(2).
template <class T>
SBRDF_FUNC T modified_schlick_half_moment(T n) {
  check_floating<T>();
  const T c = modified_schlick_c<T>;
  const T p[5] = {T(0), T(0), T(-2) / c, T(0), T(4) / c};
  return detail::rational_moment<T, 4>(p, clamp_specularity(n), c, 2, inv_sqrt2_v<T>);
}

// Exact normalization of `modified_schlick_half`: coef(n) = 1 / (8 pi moment(n)).
template <class T>
SBRDF_FUNC T modified_schlick_half_norm(T n) {
  check_floating<T>();
  return T(1) / (T(8) * pi_v<T> * modified_schlick_half_moment(n));
}

namespace detail {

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

}  // namespace detail

// Importance sampling of the lobe cosine (sampling.hpp says how a sample is made): draw u from xi
// and the density of u per du on [0, 1] (0 for u <= 0, u > 1 read as 1). The rational lobes (this
// and schlick.hpp) draw in two stages: v from linear_warp, then u = Q^-1(v) for a proposal q with a
// closed-form CDF Q (uniform where the lobe is broad), so p(u) = (lambda + 2 (1 - lambda) Q(u)) q(u).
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

// Fast normalizations (fast_norm.hpp has the forms and how they were fitted).

// Fast `modified_schlick_norm`: m / (P(x) + log(m) Q(x)), m = n + 1.5.
// P(0) = 2.56 pi = 4 pi / c^2 and Q(0) = 0: 1/coef ~ 2 pi * 1.28 / n with no ln(n)/n term.
// Relative error <= 3.3e-5 on [1, 1e4] (measured 3.08e-5; extrema at n = 1 and 5.8).
// Accuracy: modified_schlick_norm_fast_accuracy, below (form, fit and table: fast_norm.hpp, docs/fast_norm.md).
template <class T>
SBRDF_FUNC T modified_schlick_norm_fast(T n) {
  check_floating<T>();
  const T p[4] = {-T(122.64457811885626), T(87.617432973844032), T(44.718725959581690),
                  T(8.0424771931898711)};
  const T q[4] = {-T(83.536495183713669), -T(95.287746348876226), -T(19.804150264787680), T(0)};
  return detail::fast_norm_log_form(n, T(1.5), p, 4, q, 4);
}
inline constexpr fast_norm_accuracy modified_schlick_norm_fast_accuracy{3.3e-5, 0.23, 1.1e-5, 19};

// Fast `modified_schlick_half_norm`: m / (P(x) + log(m) Q(x)), m = n + 8.
// P(0) = 10.24 pi = 16 pi / c^2 and Q(0) = 0: 1/coef ~ 8 pi (2 / c) / (c n).
// Relative error <= 2.2e-5 on [1, 1e4] (measured 2.02e-5 in float, 1.84e-5 in double).
// Accuracy: modified_schlick_half_norm_fast_accuracy, below (form, fit and table: fast_norm.hpp, docs/fast_norm.md).
template <class T>
SBRDF_FUNC T modified_schlick_half_norm_fast(T n) {
  check_floating<T>();
  const T p[4] = {-T(664.87324149723281), T(9431.1665323223951), T(848.24607619130416),
                  T(32.169908772759484)};
  const T q[4] = {-T(14429.588622441530), -T(4160.3081877112227), -T(238.82750424594943), T(0)};
  return detail::fast_norm_log_form(n, T(8), p, 4, q, 4);
}
inline constexpr fast_norm_accuracy modified_schlick_half_norm_fast_accuracy{2.2e-5, 7.3e-4, 1.1e-5, 20};

}  // namespace schlickbrdf

#include "detail/fp_pop.hpp"
