// Original Schlick rational lobe, the cheap stand-in for cos^n.
//
//     lobe(u, n) = u / (n (1 - u) + u)
//     BRDF       = coef(n) lobe(u, n),   coef(n) E(n) = 1 at normal incidence
//
// Citation: Schlick 1994, "A Fast Alternative to Phong's Specular Model" (Graphics Gems IV).
// GLSL twin of include/schlickbrdf/schlick.hpp
//
// Parameters: u = lobe cosine (R.V for `schlick`, N.H for `schlick_half`), meaningful in [0, 1];
// n = specularity, n > 0, stated accuracy on [1e-3, 1e8].
// Edges: u <= 0 (or NaN) gives 0; u > 1 is treated as 1; the lobe is in [0, 1] with lobe(1) = 1.
// n <= 0 or NaN behaves like n = 0 (lobe 1 for u > 0). Its tail is heavy, ~ 1/(n (1 - u)), so
// Phong's normalization over-brightens it by 1.6x at n = 10 and 7.7x at n = 1e4: it needs its own.
// n -> infinity: coef ~ n / (2 pi (ln n - 3/2)) grows more slowly than Phong's (n + 2) / (2 pi).
// Normalizations: exact (closed form with a series around the removable singularity n = 1), fast
// (a branch-free fit for shaders, relative error <= 4.1e-5 on [1, 1e4], end of file).

#ifndef SBRDF_SCHLICK_GLSL
#define SBRDF_SCHLICK_GLSL

#include "common.glsl"
#include "fast_norm.glsl"
#include "sampling_math.glsl"

SBRDF_HIGHP float sbrdf_schlick_lobe(SBRDF_HIGHP float u, SBRDF_HIGHP float n) {
  SBRDF_HIGHP float uc = sbrdf_saturate(u);
  SBRDF_HIGHP float nc = sbrdf_lobe_specularity(n);
  // Same stable form as the modified lobe; d >= u, so the quotient is at most 1.
  SBRDF_PRECISE SBRDF_HIGHP float d = nc * (1.0 - uc) + uc;
  SBRDF_PRECISE SBRDF_HIGHP float value = uc / sbrdf_floor_denominator(d);
  return uc > 0.0 ? value : 0.0;
}

// Int_s(n) = integral_0^1 lobe(u, n) u du. Closed form (docs/normalization.md):
//     Int_s(n) = [(1 - n)(1 - 3n)/2 - n^2 ln n] / (1 - n)^3,   Int_s(1) = 1/3,
// evaluated through sbrdf_rational_moment (degree 2) with P(u) = u^2, C = 1, k = 1.
SBRDF_HIGHP float sbrdf_schlick_moment(SBRDF_HIGHP float n) {
  const SBRDF_HIGHP float p[5] = SBRDF_ARRAY_BEGIN(float, 5) 0.0, 0.0, 1.0, 0.0, 0.0 SBRDF_ARRAY_END;
  return sbrdf_rational_moment(p, 2, sbrdf_clamp_specularity(n), 1.0, 1, 0.0);
}

// Exact normalization of `schlick`: coef(n) = 1 / (2 pi Int_s(n)).
SBRDF_HIGHP float sbrdf_schlick_norm(SBRDF_HIGHP float n) {
  SBRDF_PRECISE SBRDF_HIGHP float coef = 1.0 / (2.0 * sbrdf_pi_v * sbrdf_schlick_moment(n));
  return coef;
}

// Normal-incidence energy of the half-vector variant: E = 8 pi integral_{1/sqrt2}^1
// lobe(s) s (2 s^2 - 1) ds, i.e. sbrdf_rational_moment (degree 4) with P(s) = 2 s^4 - s^2, C = 1,
// k = 1.
SBRDF_HIGHP float sbrdf_schlick_half_moment(SBRDF_HIGHP float n) {
  const SBRDF_HIGHP float p[5] = SBRDF_ARRAY_BEGIN(float, 5) 0.0, 0.0, -1.0, 0.0, 2.0 SBRDF_ARRAY_END;
  return sbrdf_rational_moment(p, 4, sbrdf_clamp_specularity(n), 1.0, 1, sbrdf_inv_sqrt2_v);
}

// Exact normalization of `schlick_half`: coef(n) = 1 / (8 pi moment(n)).
SBRDF_HIGHP float sbrdf_schlick_half_norm(SBRDF_HIGHP float n) {
  SBRDF_PRECISE SBRDF_HIGHP float coef = 1.0 / (8.0 * sbrdf_pi_v * sbrdf_schlick_half_moment(n));
  return coef;
}

SBRDF_HIGHP float sbrdf_schlick_warp_lambda(SBRDF_HIGHP float n, SBRDF_HIGHP float L) {
  SBRDF_PRECISE SBRDF_HIGHP float hi = L * L / (L * L + 3.0 * L + 6.0);
  SBRDF_PRECISE SBRDF_HIGHP float lo = (1.0 - n) / (1.0 + 5.0 * n);
  return n > 1.0 ? hi : lo;
}

// Importance sampling of the lobe cosine (C++: the same functions in the lobe's header).
sbrdf_lobe_sample sbrdf_schlick_sample_lobe(SBRDF_HIGHP float xi, SBRDF_HIGHP float n) {
  SBRDF_HIGHP float x = sbrdf_saturate(xi);
  SBRDF_HIGHP float nc = sbrdf_clamp_specularity(n);
  if (nc > 1.0) {
    SBRDF_HIGHP float l = sbrdf_log_ratio(1.0, nc);
    SBRDF_HIGHP float lambda = sbrdf_schlick_warp_lambda(nc, -l);
    sbrdf_unit_draw dv = sbrdf_linear_warp(x, lambda);
    SBRDF_HIGHP float pv = sbrdf_linear_warp_density(dv.v, lambda);
    sbrdf_proposal_draw d = sbrdf_inverse_linear_draw(dv.v, dv.omv, nc, 1.0, l);
    SBRDF_PRECISE SBRDF_HIGHP float density = pv * d.k / d.w;
    SBRDF_PRECISE SBRDF_HIGHP float ratio = d.u / (d.k * pv);
    return sbrdf_finish_lobe_sample(d.u, d.omu, density, pv > 0.0 ? ratio : 0.0);
  }
  SBRDF_HIGHP float lambda = sbrdf_schlick_warp_lambda(nc, 0.0);
  sbrdf_unit_draw dv = sbrdf_linear_warp(x, lambda);
  SBRDF_HIGHP float pv = sbrdf_linear_warp_density(dv.v, lambda);
  SBRDF_PRECISE SBRDF_HIGHP float w = nc * dv.omv + dv.v;
  SBRDF_PRECISE SBRDF_HIGHP float ratio = dv.v / (w * pv);
  return sbrdf_finish_lobe_sample(dv.v, dv.omv, pv, pv > 0.0 ? ratio : 0.0);  // 0/0 at n = 1, v = 0
}

SBRDF_HIGHP float sbrdf_schlick_lobe_pdf(SBRDF_HIGHP float u, SBRDF_HIGHP float n) {
  SBRDF_HIGHP float uc = sbrdf_saturate(u);
  SBRDF_HIGHP float nc = sbrdf_clamp_specularity(n);
  SBRDF_HIGHP float density;
  if (nc > 1.0) {
    SBRDF_HIGHP float l = sbrdf_log_ratio(1.0, nc);
    SBRDF_HIGHP float lambda = sbrdf_schlick_warp_lambda(nc, -l);
    SBRDF_PRECISE SBRDF_HIGHP float w = nc * (1.0 - uc) + uc;
    SBRDF_PRECISE SBRDF_HIGHP float v = sbrdf_log_ratio(w, nc) / l;
    SBRDF_PRECISE SBRDF_HIGHP float k = (1.0 - nc) / l;
    SBRDF_PRECISE SBRDF_HIGHP float d = sbrdf_linear_warp_density(v, lambda) * k / w;
    density = d;
  } else {
    density = sbrdf_linear_warp_density(uc, sbrdf_schlick_warp_lambda(nc, 0.0));
  }
  return uc > 0.0 ? density : 0.0;
}

// Fast normalizations (fast_norm.glsl has the forms and how they were fitted).

// Fast sbrdf_schlick_norm: m / (P(x) + log(m) Q(x)), m = n + 2.5.
// P(0) = -3 pi and Q(0) = 2 pi: 1/coef ~ 2 pi (ln n - 3/2) / n.
// Relative error <= 4.1e-5 on [1, 1e4] (measured 3.82e-5, at n ~ 39).
SBRDF_HIGHP float sbrdf_schlick_norm_fast(SBRDF_HIGHP float n) {
  const SBRDF_HIGHP float p[4] = SBRDF_ARRAY_BEGIN(float, 4) 109.72133079511754, -11.226690519863270, -49.516859302116735,
                              -9.4247779607693793 SBRDF_ARRAY_END;
  const SBRDF_HIGHP float q[4] = SBRDF_ARRAY_BEGIN(float, 4) 91.295621986104251, 33.671740260967056, 6.2831853071795862, 0.0 SBRDF_ARRAY_END;
  return sbrdf_fast_norm_log_form(n, 2.5, p, 4, q, 3);
}

// Fast sbrdf_schlick_half_norm: m / (P(x) + log(m) Q(x)), m = n + 9.5.
// Q(0) = 8 pi and P(0) = 8 pi (ln(1 - 1/sqrt2) - 55/24 + 2 sqrt2 / 3): 1/coef ~ 8 pi (ln(n (1 - s0))
// + integral_{s0}^1 (P(s) - 1) / (1 - s) ds) / n with P(s) = 2 s^4 - s^2, s0 = 1/sqrt2.
// Relative error <= 4.1e-5 on [1, 1e4] (measured 3.87e-5, at n ~ 4.4).
SBRDF_HIGHP float sbrdf_schlick_half_norm_fast(SBRDF_HIGHP float n) {
  const SBRDF_HIGHP float p[4] = SBRDF_ARRAY_BEGIN(float, 4) 12019.537488997450, -4051.8488253513942, -1038.3463412531635,
                              -64.762168295238780 SBRDF_ARRAY_END;
  const SBRDF_HIGHP float q[4] = SBRDF_ARRAY_BEGIN(float, 4) 3304.8156278107208, 404.00357080976511, 25.132741228718345, 0.0 SBRDF_ARRAY_END;
  return sbrdf_fast_norm_log_form(n, 9.5, p, 4, q, 3);
}

#endif  // SBRDF_SCHLICK_GLSL
