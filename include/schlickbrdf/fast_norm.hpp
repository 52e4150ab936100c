#pragma once
// Fast normalizations: branch-free fitted approximations of the exact normalizations, for shaders
// in which n varies per pixel (the exact ones switch between a series and a closed form and loop).
// This header has the two forms, evaluated once (detail::fast_norm_log_form, _poly_form), and the
// type of a stated accuracy; each <model>_norm_fast(n), with its coefficients, and its accuracy
// <model>_norm_fast_accuracy live beside the model's lobe, which includes this header.
//
//     rational lobes:  coef(n) ~ m / (P(x) + log(m) Q(x))     m = n + K, x = 1/m
//     Gaussian lobes:  coef(n) ~ m P(x)
//
// Citation: fits (tools/fit_fast_norm.py) of the exact normalizations of the modified Schlick paper
// (see docs/paper.md), Schlick 1994, "A Fast Alternative to Phong's Specular Model" and Ward 1992,
// "Measuring and Modeling Anisotropic Reflection" (docs/normalization.md, docs/fast_norm.md).
// GLSL twin: shaders/schlickbrdf/fast_norm.glsl
//
// Why these forms: for every rational lobe 1/coef is exactly alpha(n) log(w0) + beta(n) with
// rational alpha, beta (the energy integral produces one logarithm), so one log and two short
// polynomials reproduce it; the closed form itself is 0/0 at n = C. The Gaussian normalizations
// have no logarithm in their asymptotics (coef ~ (n + 2/3)/pi, (n + 8/3)/(4 pi)), so m P(x) does.
// Polynomials are in x = 1/(n + K), which lies in (0, 1/K] for every n > 0: Horner never
// overflows in float (a rational in n itself would reach n^5 = 1e50 at n = 1e10).
// Accuracy per operation (docs/fast_norm.md has the survey): the best rational in n of type (5,4)
// (10 mul, 10 add, 2 div) reaches 3.4e-5 for modified_schlick but only 5e-4 for schlick, whose
// coef ~ n / (2 pi (ln n - 3/2)) needs the log; the fitted forms reach 2e-5..4e-5 with 6-7 mul,
// 7 add, 2 div and 1 log (rational lobes) or 5-7 mul+add and 1 div (Gaussians).
// Cost of the log: a native GPU instruction on the transcendental unit (log2 at 1/4 to 1/8 of the
// FMA rate, times ln 2), i.e. about the cost of the division 1/m. Vulkan allows
// it 3 ULP for m outside [0.5, 2], which holds here for n >= 1 (m >= 2.5).
//
// Parameters: n = specularity; clamped with clamp_specularity into [1e-6, 1e10] like the exact
// normalizations (NaN -> 1e-6), so every input gives a finite, positive value.
// Accuracy: max relative error vs the exact <model>_norm below 5e-5 on n in [1, 1e4] for every
// model that has one (docs/fast_norm.md has the table of K, degrees, operations and errors;
// tests/test_fast_norm.cpp checks each bound on 12001 points in double and float). Outside it the
// error is larger for n < 1 (reflect lobes: their exact 1/coef has an n ln n (modified Schlick) or
// n^2 ln n (Schlick) term near n = 0 that log(n + K) cannot follow) and smaller for n > 1e4
// (P(0), Q(0) are the exact n -> infinity limits, so the relative error tends to 0 there).
// In float the coefficients round to float and every operation rounds; the float result stays
// within one FLT_EPSILON times the condition number sum|terms| / |P + log(m) Q| (<= 20) of the
// double one (measured; the test allows 4).
// Constants: K puts the pole of x = 1/(n + K) at n = -K, outside the domain, and was chosen on a
// grid of 0.5 as the most accurate shift for the degree; P(0) and Q(0) are the exact limits named
// at each function; the other coefficients are the minimax fit of the relative error over a
// 12001-point log grid of [1, 1e4] (an LP), printed with 17 significant digits by
// `python3 tools/fit_fast_norm.py`.
// No f-suffixed literals: T(...) rounds decimal -> double -> T like glslang (common.hpp).

#include <cmath>
#include <cstddef>

#include "common.hpp"

#include "detail/fp_push.hpp"

namespace schlickbrdf {

// The stated accuracy of a fast normalization against the exact <model>_norm: relative-error
// bounds on three ranges of n (the larger of the double and the float maximum + 5%, rounded up to
// two digits; tests/test_fast_norm.cpp checks each), and the condition number of the final sum
// P + log(m) Q (or P), the maximum over [1e-6, 1e10] of sum |terms| / |result| rounded up, which
// bounds how far float may be from double. model_traits<M>::fast_accuracy reads it.
struct fast_norm_accuracy {
  double in_range;   // n in [1, 1e4]
  double below;      // n in [1e-3, 1)
  double above;      // n in (1e4, 1e8]
  double condition;
};

namespace detail {

// P(x) by Horner from the highest coefficient c[0] through c[count - 1], one multiply and one add
// per step (no fma: the C++ of the parity suite is built with -ffp-contract=off, the GLSL twin
// marks them precise). The arrays are sized for the largest form; count says how many are used.
template <class T, std::size_t N>
SBRDF_FUNC T fast_norm_horner(const T (&c)[N], int count, T x) {
  T v = c[0];
  for (int i = 1; i < count; ++i) v = v * x + c[std::size_t(i)];
  return v;
}

// m / (P(x) + log(m) Q(x)), m = n + K with n clamped like the exact normalizations, x = 1/m:
// the rational lobes' form. Degrees up to 3 (4 coefficients each).
template <class T>
SBRDF_FUNC T fast_norm_log_form(T n, T K, const T (&p)[4], int np, const T (&q)[4], int nq) {
  T m = clamp_specularity(n) + K;
  T x = T(1) / m;
  T log_m = std::log(m);
  T pv = fast_norm_horner(p, np, x);
  T qv = fast_norm_horner(q, nq, x);
  return m / (pv + log_m * qv);
}

// m P(x), m = n + K, x = 1/m: the Gaussian lobes' form. Degree up to 6 (7 coefficients).
template <class T>
SBRDF_FUNC T fast_norm_poly_form(T n, T K, const T (&p)[7], int np) {
  T m = clamp_specularity(n) + K;
  T x = T(1) / m;
  return m * fast_norm_horner(p, np, x);
}

}  // namespace detail
}  // namespace schlickbrdf

#include "detail/fp_pop.hpp"
