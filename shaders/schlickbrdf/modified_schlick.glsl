// Modified Schlick specular lobe: the paper's model.
//
//     lobe(u, n) = 2u / (c (n (1 - u) + c u)^2),   c = 1.25 (written 1 + 1/4 in the paper)
//     BRDF       = coef(n) lobe(u, n),   coef(n) E(n) = 1 at normal incidence
//
// Citation: the paper on "the development of physically correct light reflectance model which is
// based on the modified Schlick model" (Ukrainian journal article; title and authors lost in the
// OCR, see docs/paper.md), built on Schlick 1994, "A Fast Alternative to Phong's Specular Model".
// GLSL twin of include/schlickbrdf/modified_schlick.hpp
//
// Parameters: u = lobe cosine (R.V for `modified_schlick`, N.H for `modified_schlick_half`),
// meaningful in [0, 1]; n = specularity, n > 0, stated accuracy on [1e-3, 1e8].
// Edges: u <= 0 (or NaN) gives 0; u > 1 is treated as 1 (rounding of unit vectors); n <= 0 or
// NaN behaves like n = 0 in the lobe, which then is 2/(c^3 u), finite for every u > 0 thanks to
// floor_denominator. Peak lobe(1, n) = 2/c^3 = 1.024 for every n. n -> infinity: a delta at u = 1
// with coef ~ (n - 3.75 + 2.5 ln(0.8 n)) / (2.56 pi).
// Normalizations: exact (closed form with a series around the removable singularity n = c),
// paper (the paper's fitted formula, kept to reproduce it; it does not conserve energy), fast
// (a branch-free fit for shaders, relative error <= 3.3e-5 / 2.2e-5 on [1, 1e4], end of file).

#ifndef SBRDF_MODIFIED_SCHLICK_GLSL
#define SBRDF_MODIFIED_SCHLICK_GLSL

#include "common.glsl"
#include "fast_norm.glsl"
#include "sampling_math.glsl"

// c = 1 + 1/4: the paper's constant; makes lobe(1) = 2/c^3 and puts the removable singularity
// of the closed form at n = c.
SBRDF_CONST SBRDF_HIGHP float sbrdf_modified_schlick_c = 1.25;

SBRDF_HIGHP float sbrdf_modified_schlick_lobe(SBRDF_HIGHP float u, SBRDF_HIGHP float n) {
  const SBRDF_HIGHP float c = sbrdf_modified_schlick_c;
  SBRDF_HIGHP float uc = sbrdf_saturate(u);
  SBRDF_HIGHP float nc = sbrdf_lobe_specularity(n);
  // n (1 - u) + c u, not n - n u + c u: the latter loses 1e-8 relative at n = 1e8 near u = 1.
  SBRDF_PRECISE SBRDF_HIGHP float d = nc * (1.0 - uc) + c * uc;
  SBRDF_PRECISE SBRDF_HIGHP float value = 2.0 * uc / sbrdf_floor_denominator(c * d * d);
  // u, not uc (as in the C++ twin, where it vectorizes better): uc > 0 exactly when u > 0.
  return u > 0.0 ? value : 0.0;
}

// Int(n) = integral_0^1 lobe(u, n) u du  (normal incidence, reflection parametrization).
// Closed form (docs/normalization.md): with b = c - n,
//     Int(n) = (2/c) [b (1 + n/c) - 2 n ln(c/n)] / b^3,   Int(c) = 1.024 / 3,
// evaluated through sbrdf_rational_moment (degree 2) with P(u) = 2u^2/c, k = 2.
SBRDF_HIGHP float sbrdf_modified_schlick_moment(SBRDF_HIGHP float n) {
  const SBRDF_HIGHP float c = sbrdf_modified_schlick_c;
  const SBRDF_HIGHP float p[5] = SBRDF_ARRAY_BEGIN(float, 5) 0.0, 0.0, 2.0 / c, 0.0, 0.0 SBRDF_ARRAY_END;
  return sbrdf_rational_moment(p, 2, sbrdf_clamp_specularity(n), c, 2, 0.0);
}

// Exact normalization of `modified_schlick`: coef(n) = 1 / (2 pi Int(n)).
// Relative error <= 1.3e-15 in double on [1e-3, 1e8] (the float twin: float rounding).
SBRDF_HIGHP float sbrdf_modified_schlick_norm(SBRDF_HIGHP float n) {
  SBRDF_PRECISE SBRDF_HIGHP float coef = 1.0 / (2.0 * sbrdf_pi_v * sbrdf_modified_schlick_moment(n));
  return coef;
}

// The paper's fitted normalization (its Fig. 5, size-12 candidate, rounded):
//     coef(n) ~ 0.125 n - 45.76 / (n + 46.578) + 1.317
// Energy error up to 4.2e-2 on [2, 1000] (at n = 2), 0.147 at n = 1; it overshoots where the
// error is positive, so it does not conserve energy. Kept only to reproduce the paper.
SBRDF_HIGHP float sbrdf_modified_schlick_norm_paper(SBRDF_HIGHP float n) {
  SBRDF_HIGHP float nc = sbrdf_clamp_specularity(n);
  SBRDF_PRECISE SBRDF_HIGHP float coef = 0.125 * nc - 45.76 / (nc + 46.578) + 1.317;
  return coef;
}

// Normal-incidence energy of the half-vector variant (u = N.H, L = N, so u = cos(theta_v / 2)):
//     E(n) = 8 pi integral_{1/sqrt2}^1 lobe(s) s (2 s^2 - 1) ds,
// i.e. sbrdf_rational_moment (degree 4) with P(s) = (4 s^4 - 2 s^2) / c, k = 2, s0 = 1/sqrt(2).
SBRDF_HIGHP float sbrdf_modified_schlick_half_moment(SBRDF_HIGHP float n) {
  const SBRDF_HIGHP float c = sbrdf_modified_schlick_c;
  const SBRDF_HIGHP float p[5] = SBRDF_ARRAY_BEGIN(float, 5) 0.0, 0.0, -2.0 / c, 0.0, 4.0 / c SBRDF_ARRAY_END;
  return sbrdf_rational_moment(p, 4, sbrdf_clamp_specularity(n), c, 2, sbrdf_inv_sqrt2_v);
}

// Exact normalization of `modified_schlick_half`: coef(n) = 1 / (8 pi moment(n)).
SBRDF_HIGHP float sbrdf_modified_schlick_half_norm(SBRDF_HIGHP float n) {
  SBRDF_PRECISE SBRDF_HIGHP float coef = 1.0 / (8.0 * sbrdf_pi_v * sbrdf_modified_schlick_half_moment(n));
  return coef;
}

SBRDF_HIGHP float sbrdf_modified_schlick_warp_lambda(SBRDF_HIGHP float n) {
  const SBRDF_HIGHP float c = sbrdf_modified_schlick_c;
  SBRDF_PRECISE SBRDF_HIGHP float hi = (n - c) / (n + 4.0 * c);
  if (n >= c) return hi;
  SBRDF_PRECISE SBRDF_HIGHP float z = (c - n) / (c + n);
  SBRDF_PRECISE SBRDF_HIGHP float l = 2.0 * z * sqrt(z);
  return l < 1.0 ? l : 1.0;
}

// Importance sampling of the lobe cosine (C++: the same functions in the lobe's header).
sbrdf_lobe_sample sbrdf_modified_schlick_sample_lobe(SBRDF_HIGHP float xi, SBRDF_HIGHP float n) {
  const SBRDF_HIGHP float c = sbrdf_modified_schlick_c;
  SBRDF_HIGHP float x = sbrdf_saturate(xi);
  SBRDF_HIGHP float nc = sbrdf_clamp_specularity(n);
  SBRDF_HIGHP float lambda = sbrdf_modified_schlick_warp_lambda(nc);
  sbrdf_unit_draw dv = sbrdf_linear_warp(x, lambda);
  SBRDF_HIGHP float pv = sbrdf_linear_warp_density(dv.v, lambda);
  if (nc >= c) {
    sbrdf_proposal_draw d = sbrdf_inverse_square_draw(dv.v, dv.omv, nc, c);
    SBRDF_PRECISE SBRDF_HIGHP float density = pv * d.k / (d.w * d.w);
    SBRDF_PRECISE SBRDF_HIGHP float ratio = 2.0 * d.u / (c * d.k * pv);
    return sbrdf_finish_lobe_sample(d.u, d.omu, density, pv > 0.0 ? ratio : 0.0);  // 0/0 at n = c, v = 0
  }
  SBRDF_PRECISE SBRDF_HIGHP float w = nc * dv.omv + c * dv.v;
  SBRDF_PRECISE SBRDF_HIGHP float ratio = 2.0 * dv.v / (c * w * w * pv);
  return sbrdf_finish_lobe_sample(dv.v, dv.omv, pv, pv > 0.0 ? ratio : 0.0);
}

SBRDF_HIGHP float sbrdf_modified_schlick_lobe_pdf(SBRDF_HIGHP float u, SBRDF_HIGHP float n) {
  const SBRDF_HIGHP float c = sbrdf_modified_schlick_c;
  SBRDF_HIGHP float uc = sbrdf_saturate(u);
  SBRDF_HIGHP float nc = sbrdf_clamp_specularity(n);
  SBRDF_HIGHP float lambda = sbrdf_modified_schlick_warp_lambda(nc);
  SBRDF_HIGHP float density;
  if (nc >= c) {
    SBRDF_PRECISE SBRDF_HIGHP float w = nc * (1.0 - uc) + c * uc;
    SBRDF_PRECISE SBRDF_HIGHP float v = c * uc / w;
    SBRDF_PRECISE SBRDF_HIGHP float d = sbrdf_linear_warp_density(v, lambda) * (nc * c) / (w * w);
    density = d;
  } else {
    density = sbrdf_linear_warp_density(uc, lambda);
  }
  return uc > 0.0 ? density : 0.0;
}

// Fast normalizations (fast_norm.glsl has the forms and how they were fitted).

// Fast sbrdf_modified_schlick_norm: m / (P(x) + log(m) Q(x)), m = n + 1.5.
// P(0) = 2.56 pi = 4 pi / c^2 and Q(0) = 0: 1/coef ~ 2 pi * 1.28 / n with no ln(n)/n term.
// Relative error <= 3.3e-5 on [1, 1e4] (measured 3.08e-5; extrema at n = 1 and 5.8).
SBRDF_HIGHP float sbrdf_modified_schlick_norm_fast(SBRDF_HIGHP float n) {
  const SBRDF_HIGHP float p[4] = SBRDF_ARRAY_BEGIN(float, 4) -122.64457811885626, 87.617432973844032, 44.718725959581690,
                              8.0424771931898711 SBRDF_ARRAY_END;
  const SBRDF_HIGHP float q[4] = SBRDF_ARRAY_BEGIN(float, 4) -83.536495183713669, -95.287746348876226, -19.804150264787680, 0.0 SBRDF_ARRAY_END;
  return sbrdf_fast_norm_log_form(n, 1.5, p, 4, q, 4);
}

// Fast sbrdf_modified_schlick_half_norm: m / (P(x) + log(m) Q(x)), m = n + 8.
// P(0) = 10.24 pi = 16 pi / c^2 and Q(0) = 0: 1/coef ~ 8 pi (2 / c) / (c n).
// Relative error <= 2.2e-5 on [1, 1e4] (measured 2.02e-5 in float, 1.84e-5 in double).
SBRDF_HIGHP float sbrdf_modified_schlick_half_norm_fast(SBRDF_HIGHP float n) {
  const SBRDF_HIGHP float p[4] = SBRDF_ARRAY_BEGIN(float, 4) -664.87324149723281, 9431.1665323223951, 848.24607619130416,
                              32.169908772759484 SBRDF_ARRAY_END;
  const SBRDF_HIGHP float q[4] = SBRDF_ARRAY_BEGIN(float, 4) -14429.588622441530, -4160.3081877112227, -238.82750424594943, 0.0 SBRDF_ARRAY_END;
  return sbrdf_fast_norm_log_form(n, 8.0, p, 4, q, 4);
}

#endif  // SBRDF_MODIFIED_SCHLICK_GLSL
