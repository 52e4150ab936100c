#pragma once
// Original Schlick rational lobe, the cheap stand-in for cos^n.
//
//     lobe(u, n) = u / (n (1 - u) + u)
//     BRDF       = coef(n) lobe(u, n),   coef(n) E(n) = 1 at normal incidence
//
// Citation: Schlick 1994, "A Fast Alternative to Phong's Specular Model" (Graphics Gems IV).
// GLSL twin: shaders/schlickbrdf/schlick.glsl
//
// Parameters: u = lobe cosine (R.V for `schlick`, N.H for `schlick_half`), meaningful in [0, 1];
// n = specularity, n > 0, stated accuracy on [1e-3, 1e8].
// Edges: u <= 0 (or NaN) gives 0; u > 1 is treated as 1; the lobe is in [0, 1] with lobe(1) = 1.
// n <= 0 or NaN behaves like n = 0 (lobe 1 for u > 0); n = +infinity like the largest finite n
// (1 at u = 1, 0 below). Its tail is heavy, ~ 1/(n (1 - u)), so
// Phong's normalization over-brightens it by 1.6x at n = 10 and 7.7x at n = 1e4: it needs its own.
// n -> infinity: coef ~ n / (2 pi (ln n - 3/2)) grows more slowly than Phong's (n + 2) / (2 pi).
// Normalizations: exact (closed form with a series around the removable singularity n = 1), fast
// (a branch-free fit for shaders, relative error <= 4.1e-5 on [1, 1e4], end of file).

#include "common.hpp"
#include "fast_norm.hpp"
#include "detail/sampling_math.hpp"
#include "detail/rational_moment.hpp"

#include "detail/fp_push.hpp"

namespace schlickbrdf {

template <class T>
SBRDF_FUNC T schlick_lobe(T u, T n) {
  check_floating<T>();
  T uc = saturate(u);
  T nc = lobe_specularity(n);
  // Same stable form as the modified lobe; d >= u, so the quotient is at most 1.
  T d = nc * (T(1) - uc) + uc;
  T value = uc / floor_denominator(d);
  return uc > T(0) ? value : T(0);
}

// Int_s(n) = integral_0^1 lobe(u, n) u du. Closed form (docs/normalization.md):
//     Int_s(n) = [(1 - n)(1 - 3n)/2 - n^2 ln n] / (1 - n)^3,   Int_s(1) = 1/3,
// evaluated through detail::rational_moment with P(u) = u^2, C = 1, k = 1.
template <class T>
SBRDF_FUNC T schlick_moment(T n) {
  check_floating<T>();
  const T p[3] = {T(0), T(0), T(1)};
  return detail::rational_moment<T, 2>(p, clamp_specularity(n), T(1), 1, T(0));
}

// Exact normalization of `schlick`: coef(n) = 1 / (2 pi Int_s(n)).
template <class T>
SBRDF_FUNC T schlick_norm(T n) {
  check_floating<T>();
  return T(1) / (T(2) * pi_v<T> * schlick_moment(n));
}

// Normal-incidence energy of the half-vector variant: E = 8 pi integral_{1/sqrt2}^1
// lobe(s) s (2 s^2 - 1) ds, i.e. rational_moment with P(s) = 2 s^4 - s^2, C = 1, k = 1.
template <class T>
SBRDF_FUNC T schlick_half_moment(T n) {
  check_floating<T>();
  const T p[5] = {T(0), T(0), T(-1), T(0), T(2)};
  return detail::rational_moment<T, 4>(p, clamp_specularity(n), T(1), 1, inv_sqrt2_v<T>);
}

// Exact normalization of `schlick_half`: coef(n) = 1 / (8 pi moment(n)).
template <class T>
SBRDF_FUNC T schlick_half_norm(T n) {
  check_floating<T>();
  return T(1) / (T(8) * pi_v<T> * schlick_half_moment(n));
}

namespace detail {

// lambda of the second stage for the Schlick lobe (fitted like the above, within 0.07%):
//     n > 1: L^2 / (L^2 + 3L + 6), L = ln n;   n <= 1: (1 - n) / (1 + 5n).
template <class T>
SBRDF_FUNC T schlick_warp_lambda(T n, T L) {
  if (n > T(1)) return L * L / (L * L + T(3) * L + T(6));
  return (T(1) - n) / (T(1) + T(5) * n);
}

}  // namespace detail

// Importance sampling of the lobe cosine (sampling.hpp says how a sample is made): draw u from xi
// and the density of u per du on [0, 1] (0 for u <= 0, u > 1 read as 1).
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

// Fast normalizations (fast_norm.hpp has the forms and how they were fitted).

// Fast `schlick_norm`: m / (P(x) + log(m) Q(x)), m = n + 2.5.
// P(0) = -3 pi and Q(0) = 2 pi: 1/coef ~ 2 pi (ln n - 3/2) / n.
// Relative error <= 4.1e-5 on [1, 1e4] (measured 3.82e-5, at n ~ 39).
// Accuracy: schlick_norm_fast_accuracy, below (form, fit and table: fast_norm.hpp, docs/fast_norm.md).
template <class T>
SBRDF_FUNC T schlick_norm_fast(T n) {
  check_floating<T>();
  const T p[4] = {T(109.72133079511754), -T(11.226690519863270), -T(49.516859302116735),
                  -T(9.4247779607693793)};
  const T q[4] = {T(91.295621986104251), T(33.671740260967056), T(6.2831853071795862), T(0)};
  return detail::fast_norm_log_form(n, T(2.5), p, 4, q, 3);
}
inline constexpr fast_norm_accuracy schlick_norm_fast_accuracy{4.1e-5, 5.3e-2, 6.0e-6, 10};

// Fast `schlick_half_norm`: m / (P(x) + log(m) Q(x)), m = n + 9.5.
// Q(0) = 8 pi and P(0) = 8 pi (ln(1 - 1/sqrt2) - 55/24 + 2 sqrt2 / 3): 1/coef ~ 8 pi (ln(n (1 - s0))
// + integral_{s0}^1 (P(s) - 1) / (1 - s) ds) / n with P(s) = 2 s^4 - s^2, s0 = 1/sqrt2.
// Relative error <= 4.1e-5 on [1, 1e4] (measured 3.87e-5, at n ~ 4.4).
// Accuracy: schlick_half_norm_fast_accuracy, below (form, fit and table: fast_norm.hpp, docs/fast_norm.md).
template <class T>
SBRDF_FUNC T schlick_half_norm_fast(T n) {
  check_floating<T>();
  const T p[4] = {T(12019.537488997450), -T(4051.8488253513942), -T(1038.3463412531635),
                  -T(64.762168295238780)};
  const T q[4] = {T(3304.8156278107208), T(404.00357080976511), T(25.132741228718345), T(0)};
  return detail::fast_norm_log_form(n, T(9.5), p, 4, q, 3);
}
inline constexpr fast_norm_accuracy schlick_half_norm_fast_accuracy{4.1e-5, 8.4e-4, 1.4e-5, 16};

}  // namespace schlickbrdf

#include "detail/fp_pop.hpp"
