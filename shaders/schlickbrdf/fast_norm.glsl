// Fast normalizations: branch-free fitted approximations of the exact normalizations, for shaders
// in which n varies per pixel (the exact ones switch between a series and a closed form and loop).
// This file has the two forms, evaluated once (sbrdf_fast_norm_log_form, _poly_form); each
// sbrdf_<model>_norm_fast(n), with its coefficients, lives beside the model's lobe, which includes
// this file.
//
//     rational lobes:  coef(n) ~ m / (P(x) + log(m) Q(x))     m = n + K, x = 1/m
//     Gaussian lobes:  coef(n) ~ m P(x)
//
// Citation: fits (tools/fit_fast_norm.py) of the exact normalizations of the modified Schlick paper
// (see docs/paper.md), Schlick 1994, "A Fast Alternative to Phong's Specular Model" and Ward 1992,
// "Measuring and Modeling Anisotropic Reflection" (docs/normalization.md, docs/fast_norm.md).
// GLSL twin of include/schlickbrdf/fast_norm.hpp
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
// Parameters: n = specularity; clamped with sbrdf_clamp_specularity into [1e-6, 1e10] like the
// exact normalizations (NaN -> 1e-6), so every input gives a finite, positive value.
// Accuracy: max relative error vs the exact normalization below 5e-5 on [1, 1e4] (each function
// states its bound; docs/fast_norm.md has the table) for the C++ float twin; a GPU adds its
// division and log error, Vulkan allows 2.5 and 3 ULP, amplified by at most the condition number
// sum|terms| / |P + log(m) Q| <= 20; lavapipe: <= 19 ULP = 1.24e-6 from the C++ float, the
// Gaussians bit-identical. Larger for n < 1 (reflect lobes: their exact 1/coef has an n ln n
// (modified Schlick) or n^2 ln n (Schlick) term near n = 0 that log(n + K) cannot follow), smaller
// for n > 1e4 (P(0), Q(0) are the exact n -> infinity limits, so the error tends to 0 there).
// Constants: K puts the pole of x = 1/(n + K) at n = -K, outside the domain, and was chosen on a
// grid of 0.5 as the most accurate shift for the degree; P(0) and Q(0) are the exact limits named
// at each function; the other coefficients are the minimax fit of the relative error over a
// 12001-point log grid of [1, 1e4] (an LP), printed with 17 significant digits by
// `python3 tools/fit_fast_norm.py`.
// Same operation order and decimal constants as the C++ (built with -ffp-contract=off), every
// intermediate SBRDF_PRECISE, so the driver neither fuses nor re-associates.

#ifndef SBRDF_FAST_NORM_GLSL
#define SBRDF_FAST_NORM_GLSL

#include "common.glsl"

// P(x) by Horner from the highest coefficient c[0] through c[count - 1] (C++
// detail::fast_norm_horner, templated on the array size; here one per size used).
SBRDF_HIGHP float sbrdf_fast_norm_horner_4(SBRDF_HIGHP float c[4], SBRDF_HIGHP int count, SBRDF_HIGHP float x) {
  SBRDF_PRECISE SBRDF_HIGHP float v = c[0];
  for (SBRDF_HIGHP int i = 1; i < count; ++i) v = v * x + c[i];
  return v;
}

SBRDF_HIGHP float sbrdf_fast_norm_horner_7(SBRDF_HIGHP float c[7], SBRDF_HIGHP int count, SBRDF_HIGHP float x) {
  SBRDF_PRECISE SBRDF_HIGHP float v = c[0];
  for (SBRDF_HIGHP int i = 1; i < count; ++i) v = v * x + c[i];
  return v;
}

// m / (P(x) + log(m) Q(x)), m = n + K with n clamped like the exact normalizations, x = 1/m:
// the rational lobes' form. Degrees up to 3 (4 coefficients each).
SBRDF_HIGHP float sbrdf_fast_norm_log_form(SBRDF_HIGHP float n, SBRDF_HIGHP float K, SBRDF_HIGHP float p[4], SBRDF_HIGHP int np, SBRDF_HIGHP float q[4], SBRDF_HIGHP int nq) {
  SBRDF_PRECISE SBRDF_HIGHP float m = sbrdf_clamp_specularity(n) + K;
  SBRDF_PRECISE SBRDF_HIGHP float x = 1.0 / m;
  SBRDF_PRECISE SBRDF_HIGHP float log_m = log(m);
  SBRDF_PRECISE SBRDF_HIGHP float pv = sbrdf_fast_norm_horner_4(p, np, x);
  SBRDF_PRECISE SBRDF_HIGHP float qv = sbrdf_fast_norm_horner_4(q, nq, x);
  SBRDF_PRECISE SBRDF_HIGHP float coef = m / (pv + log_m * qv);
  return coef;
}

// m P(x), m = n + K, x = 1/m: the Gaussian lobes' form. Degree up to 6 (7 coefficients).
SBRDF_HIGHP float sbrdf_fast_norm_poly_form(SBRDF_HIGHP float n, SBRDF_HIGHP float K, SBRDF_HIGHP float p[7], SBRDF_HIGHP int np) {
  SBRDF_PRECISE SBRDF_HIGHP float m = sbrdf_clamp_specularity(n) + K;
  SBRDF_PRECISE SBRDF_HIGHP float x = 1.0 / m;
  SBRDF_PRECISE SBRDF_HIGHP float coef = m * sbrdf_fast_norm_horner_7(p, np, x);
  return coef;
}

#endif  // SBRDF_FAST_NORM_GLSL
