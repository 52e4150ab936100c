// GGX specular term, the reference of the parameter conversions and of the benchmark. GLSL twin
// of include/schlickbrdf/ggx.hpp (formulas, citations and edges there):
//     D = alpha^2 / (pi ((N.H)^2 (alpha^2 - 1) + 1)^2)   (Walter et al. 2007, Filament's D_GGX)
//     V = 0.5 / (N.L sqrt((N.V)^2 (1 - alpha^2) + alpha^2) + N.V sqrt((N.L)^2 (1 - alpha^2) + alpha^2))
//         (Heitz 2014's height-correlated Smith term, Filament's V_SmithGGXCorrelated)
//     BRDF = D V, 0 unless N.L > 0 and N.V > 0; alpha clamped into [sbrdf_ggx_alpha_min, 1].
// Only + - * / sqrt and selects: bit-identical to the C++ float twin (docs/parity.md).

#ifndef SBRDF_GGX_GLSL
#define SBRDF_GGX_GLSL

#include "common.glsl"

// C++ ggx_alpha_min: alpha = sqrt(2 / (n + 2)) at n = specularity_max (1e10); ggx_alpha_max = 1.
SBRDF_CONST SBRDF_HIGHP float sbrdf_ggx_alpha_min = 1.4142135623730951e-5;
SBRDF_CONST SBRDF_HIGHP float sbrdf_ggx_alpha_max = 1.0;

// alpha clamped into [sbrdf_ggx_alpha_min, 1] as selects (NaN -> the minimum): D stays finite.
SBRDF_HIGHP float sbrdf_ggx_clamp_alpha(SBRDF_HIGHP float alpha) {
  SBRDF_HIGHP float a = alpha > sbrdf_ggx_alpha_min ? alpha : sbrdf_ggx_alpha_min;
  return a < sbrdf_ggx_alpha_max ? a : sbrdf_ggx_alpha_max;
}

// Filament's D_GGX: a = N.H alpha, k = alpha / (1 - (N.H)^2 + a^2), D = k^2 / pi.
SBRDF_HIGHP float sbrdf_ggx_distribution(SBRDF_HIGHP float NoH, SBRDF_HIGHP float alpha) {
  SBRDF_HIGHP float h = sbrdf_saturate(NoH);
  SBRDF_HIGHP float r = sbrdf_ggx_clamp_alpha(alpha);
  SBRDF_PRECISE SBRDF_HIGHP float a = h * r;
  SBRDF_PRECISE SBRDF_HIGHP float k = r / (1.0 - h * h + a * a);
  SBRDF_PRECISE SBRDF_HIGHP float d = k * k * (1.0 / sbrdf_pi_v);
  return d;
}

// Filament's V_SmithGGXCorrelated (V = G / (4 N.L N.V)).
SBRDF_HIGHP float sbrdf_ggx_visibility(SBRDF_HIGHP float NoL, SBRDF_HIGHP float NoV, SBRDF_HIGHP float alpha) {
  SBRDF_HIGHP float r = sbrdf_ggx_clamp_alpha(alpha);
  SBRDF_PRECISE SBRDF_HIGHP float a2 = r * r;
  SBRDF_PRECISE SBRDF_HIGHP float ggxv = NoL * sqrt(NoV * NoV * (1.0 - a2) + a2);
  SBRDF_PRECISE SBRDF_HIGHP float ggxl = NoV * sqrt(NoL * NoL * (1.0 - a2) + a2);
  SBRDF_PRECISE SBRDF_HIGHP float v = 0.5 / sbrdf_floor_denominator(ggxv + ggxl);
  return v;
}

// D V from the three cosines; 0 below the horizon.
SBRDF_HIGHP float sbrdf_ggx_brdf(SBRDF_HIGHP float NoL, SBRDF_HIGHP float NoV, SBRDF_HIGHP float LoV, SBRDF_HIGHP float alpha) {
  SBRDF_PRECISE SBRDF_HIGHP float f = sbrdf_ggx_distribution(sbrdf_half_cosine(NoL, NoV, LoV), alpha) *
                                      sbrdf_ggx_visibility(NoL, NoV, alpha);
  return sbrdf_above_horizon(NoL, NoV) ? f : 0.0;
}

#endif  // SBRDF_GGX_GLSL
